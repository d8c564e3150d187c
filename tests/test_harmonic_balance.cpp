// Harmonic-balance trim (seed eq. 210-216) with Powell's hybrid method: the exact AD Jacobian
// of the trim residual against central differences, converged trims of the seed's cases, and
// the physics of the result (axisymmetric hover, thrust balancing the weight).
#include "io/model_from_case.h"
#include "trim/harmonic_balance.h"
#include "trim/hybrid_solver.h"
#include "trim/trim_run.h"

#include <limits>

#include <catch2/catch.hpp>

using namespace rotorad;

namespace {
trim::FlightCondition airspeed(double v) {
  trim::FlightCondition f;
  f.speed = v;
  return f;
}
}  // namespace

TEST_CASE("trim residual Jacobian: AD against central differences", "[trim]") {
  // bousman has few unknowns (one pass); the UH-60A's 23 take a 16-wide and an 8-wide pass
  // (ad::chunk_split), so both paths of the chunked Jacobian are checked.
  for (const std::string name : {"bousman", "uh60a"}) {
    INFO(name);
    const Case c = load_case(name);
    const Model model = build_model(c);
    const trim::HarmonicBalance hb(model, c.trim, trim::FlightCondition{});
    REQUIRE(hb.unknowns() == hb.equations());
    Eigen::VectorXd V = hb.initial_guess();
    for (int i = 0; i < V.size(); ++i) V(i) += 0.01 * std::sin(1.3 * i + 0.2);
    const Eigen::MatrixXd J = hb.jacobian(V);
    Eigen::MatrixXd F(J.rows(), J.cols());
    Eigen::VectorXd fp, fm;
    for (int j = 0; j < V.size(); ++j) {
      Eigen::VectorXd vp = V, vm = V;
      const double h = 1e-6 * (1.0 + std::abs(V(j)));
      vp(j) += h;
      vm(j) -= h;
      hb.residual<double>(vp, fp);
      hb.residual<double>(vm, fm);
      F.col(j) = (fp - fm) / (2.0 * h);
    }
    CHECK((J - F).cwiseAbs().maxCoeff() <= 1e-6 * (1.0 + J.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("Bousman rotor trims in hover, axisymmetric", "[trim][physics]") {
  const Case c = load_case("bousman");
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, trim::FlightCondition{});
  for (const bool ad : {true, false}) {
    const trim::TrimResult r = trim::solve_hybrid(hb, ad, {1e-10, 200});
    INFO(r.message);
    REQUIRE(r.converged);
    // blade harmonics: cyclic flap and lag vanish in hover (columns after the fixed unknowns)
    const auto& names = hb.unknown_names();
    for (int i = 0; i < hb.unknowns(); ++i)
      if (names[i].find("_1c") != std::string::npos || names[i].find("_1s") != std::string::npos ||
          names[i].find("_2") != std::string::npos)
        CHECK(std::abs(r.V(i)) < 1e-8);
  }
}

TEST_CASE("UH-60A trims in hover with thrust balancing the weight", "[trim][physics]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, airspeed(0.5));  // 0.5 ft/s: near hover
  const trim::TrimResult r = trim::solve_hybrid(hb, true, {1e-9, 400});
  INFO(r.message);
  REQUIRE(r.converged);
  // the vertical force balance: mean main-rotor thrust close to the weight plus the download
  Eigen::VectorXd E, Y;
  double thrust = 0.0;
  const int M = 24;
  for (int m = 0; m < M; ++m) {
    RotorSummary<double> s;
    const Eigen::VectorXd X = hb.state_at(r.V, 2 * 3.14159265358979323846 * m / M);
    E.resize(model.layout().size_e());
    Y.resize(model.layout().size_y());
    evaluate<double>(model, trim::HarmonicBalance::representation(), X, E, Y, &s);
    thrust += s.thrust_coefficient / M;
  }
  const auto& p = c.helicopter;
  const double OR = p.rotor.omega * p.rotor.radius;
  const double weight = (p.fuselage.mass + 4 * p.rotor.blade_mass) * p.environment.gravity;
  const double ct_weight =
      weight / (p.environment.air_density * 3.14159265358979323846 * p.rotor.radius * p.rotor.radius * OR * OR);
  CHECK(thrust == Approx(ct_weight).epsilon(0.05));
}

TEST_CASE("a trim's verdict: the solver's claim, the residual at the tolerance and a point", "[trim]") {
  const Case c = load_case("bousman");
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, trim::FlightCondition{});
  const trim::TrimRun run = trim::run_trim(hb, {});
  REQUIRE(run.status == trim::TrimStatus::kConverged);
  REQUIRE(run.converged());
  CHECK(run.summary.unsatisfied_equations.empty());
  // the same point at a tolerance it does not meet: not converged, whatever the solver claimed
  const trim::TrimRun strict = trim::judge_point(hb, run.result, 0.0);
  CHECK(strict.status == trim::TrimStatus::kNotConverged);
  CHECK(!strict.summary.unsatisfied_equations.empty());
  // a point the solver did not claim (the initial guess) is not converged even where F is small
  trim::TrimResult guess;
  guess.V = hb.initial_guess();
  CHECK(trim::judge_point(hb, guess, 1e300).status == trim::TrimStatus::kNotConverged);
  guess.iteration_limit = true;
  CHECK(trim::judge_point(hb, guess, 1e300).status == trim::TrimStatus::kIterationLimit);
  // a residual that is not finite, and no point at all
  trim::TrimResult bad = run.result;
  bad.V(0) = std::numeric_limits<double>::quiet_NaN();
  CHECK(trim::judge_point(hb, bad, 1e-9).status == trim::TrimStatus::kNonFinite);
  CHECK(trim::judge_point(hb, trim::TrimResult{}, 1e-9).status == trim::TrimStatus::kNoPoint);
}

TEST_CASE("a trim whose reported numbers are not finite is never converged", "[trim]") {
  // a mixer bias of 1e308 set in code (the loader refuses it): the residual is fine, the stick
  // positions are not
  Case c = load_case("uh60a");
  c.helicopter.mixer.bias(3) = 1e308;
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, airspeed(100.0 * 1.6878));
  const trim::TrimRun run = trim::run_trim(hb, {});
  INFO(run.summary.message);
  CHECK(run.result.converged);  // the solver's own claim
  CHECK(!run.summary.numbers_finite);
  CHECK(run.status == trim::TrimStatus::kNonFinite);
  CHECK(run.summary.message.find("stick position is not finite") != std::string::npos);
}
