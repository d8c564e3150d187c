// The operations as a library (analysis/): typed results with their status, option errors that
// name the option, one rule for operations that start from a trim, and the review's defects in
// that path (the Ipopt iteration cap, held inputs missing from the flight record, tail-rotor
// non-convergence reaching every operation).
#include "analysis/linearize.h"
#include "analysis/periodic.h"
#include "analysis/simulate.h"
#include "analysis/trim.h"
#include "io/model_from_case.h"
#include "io/trim_json.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace rotorad;

namespace {

analysis::TrimOptions level(double kt) {
  analysis::TrimOptions o;
  o.flight.speed_kt = kt;
  return o;
}

template <class F>
std::string option_of(F&& f) {
  try {
    f();
  } catch (const OptionError& e) {
    return e.key();
  }
  return "(no OptionError)";
}

}  // namespace

TEST_CASE("a library trim: status, typed summary and its JSON agree", "[analysis][trim]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  const analysis::TrimSolution t = analysis::trim(c, model, level(100.0));
  REQUIRE(t.status == analysis::TrimStatus::kConverged);
  CHECK(t.converged());
  CHECK(t.summary.tail_rotor_converged);
  CHECK(t.result.residual_norm <= 1e-9);
  REQUIRE(t.balance);
  const nlohmann::json j = trim_json(t);
  CHECK(j["status"] == "converged");
  CHECK(j["converged"] == true);
  CHECK(j["solver"] == "hybrid-ad");
  CHECK(j["attitude"]["pitch_deg"].get<double>() == t.summary.attitude.pitch_deg);
  REQUIRE(j["pilot_controls"].size() == t.summary.pilot_controls.size());
  CHECK(j["unknowns"].size() == static_cast<size_t>(t.balance->unknowns()));
  // the same point again from its own unknowns converges at once
  analysis::TrimOptions again = level(100.0);
  again.initial_unknowns = unknowns_from_json(*t.balance, j);
  REQUIRE(again.initial_unknowns);
  const analysis::TrimSolution t2 = analysis::trim(c, model, again);
  CHECK(t2.converged());
  CHECK(t2.result.iterations <= 2);
}

TEST_CASE("held inputs are part of the trim's flight record", "[analysis][trim][defect]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  analysis::TrimOptions o = level(80.0);
  o.flight.holds.push_back({"i_TS1", -2.5});
  const analysis::TrimSolution t = analysis::trim(c, model, o);
  REQUIRE(t.converged());
  const nlohmann::json flight = trim_json(t)["flight"];
  REQUIRE(flight.contains("hold"));
  CHECK(flight["hold"]["i_TS1"].get<double>() == -2.5);
  // and through the command line
  const auto r = test::run_cli("trim uh60a --speed 80 --hold i_TS1=-2.5 --json");
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("\"hold\"") != std::string::npos);
}

TEST_CASE("options that do not fit name the option", "[analysis][errors]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  analysis::TrimOptions hold = level(50.0);
  hold.flight.holds.push_back({"no_such_input", 1.0});
  CHECK(option_of([&] { analysis::trim(c, model, hold); }) == "hold");
  analysis::TrimOptions bound = level(50.0);
  bound.bounds.push_back({"pitch_0", 0.0, 20.0});
  CHECK(option_of([&] { analysis::trim(c, model, bound); }) == "objective/bound");
  analysis::TrimOptions reference = level(50.0);
  reference.solver = analysis::TrimSolver::kIpopt;
  reference.references.push_back({"theta_q", 0.0});
  CHECK(option_of([&] { analysis::trim(c, model, reference); }) == "reference");
  analysis::TrimOptions tolerance = level(50.0);
  tolerance.tolerance = std::nan("");
  CHECK(option_of([&] { analysis::trim(c, model, tolerance); }) == "tolerance");
  analysis::LinearizeOptions azimuth;
  azimuth.trim = level(50.0);
  azimuth.azimuth_deg = std::nan("");
  CHECK(option_of([&] { analysis::linearize(c, model, azimuth); }) == "azimuth");
  analysis::SimulateOptions tf;
  tf.trim = level(50.0);
  tf.final_time = INFINITY;
  CHECK(option_of([&] { analysis::simulate(c, model, tf); }) == "tf");
}

TEST_CASE("Ipopt runs to the iteration limit asked, not to a cap of 200", "[analysis][trim][ipopt][defect]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  // No trim exists at these speeds. How many iterations Ipopt needs to call a point infeasible
  // depends on rounding (measured 332 at 500 kt with one build, 88 with another, 847 at 600 kt), so
  // several points are tried: every one stops at or before 250, one that stops at the limit stops
  // exactly there, and at least one reaches it (before the fix Ipopt stopped at 200 whatever was
  // asked).
  int at_limit = 0;
  for (const double kt : {500.0, 600.0, 900.0, 350.0}) {
    analysis::TrimOptions o = level(kt);
    o.solver = analysis::TrimSolver::kIpopt;
    o.stick_travel_bounds = false;
    o.max_iterations = 250;
    const analysis::TrimSolution t = analysis::trim(c, model, o);
    INFO(kt << " kt: " << t.summary.message);
    CHECK_FALSE(t.converged());
    CHECK(t.result.iterations <= 250);
    if (t.status == analysis::TrimStatus::kIterationLimit) {
      CHECK(t.result.iterations == 250);
      ++at_limit;
    }
  }
  CHECK(at_limit >= 1);
}

TEST_CASE("operations that start from a trim refuse one that did not converge", "[analysis][errors]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  analysis::TrimOptions failing = level(100.0);
  failing.tolerance = 1e-300;
  failing.max_iterations = 30;
  analysis::LinearizeOptions lo;
  lo.trim = failing;
  CHECK_THROWS_AS(analysis::linearize(c, model, lo), analysis::TrimNotConverged);
  analysis::PeriodicOptions po;
  po.trim = failing;
  CHECK_THROWS_AS(analysis::periodic_model(c, model, po), analysis::TrimNotConverged);
  analysis::SimulateOptions so;
  so.trim = failing;
  CHECK_THROWS_AS(analysis::simulate(c, model, so), analysis::TrimNotConverged);
  // a trim whose solver could not start is an input error, the same in every operation
  analysis::TrimSolution no_point;
  no_point.summary.message = "could not start";
  CHECK_THROWS_AS(analysis::require_converged(no_point, c.source, "no linear model"), CaseError);
}

TEST_CASE("one exit status for options that do not fit, in every command that trims", "[cli][errors][defect]") {
  for (const std::string cmd : {"trim", "linearize", "periodic", "simulate"}) {
    const auto r =
        test::run_cli(cmd + " uh60a --speed 60 --bound pitch_0=0:20" + (cmd == "simulate" ? " --tf 0.1" : ""));
    INFO(cmd << ": " << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("--objective/bound") != std::string::npos);
  }
}

TEST_CASE("a tail rotor that does not converge stops every operation", "[analysis][tail_rotor][defect]") {
  // one Newton iteration to an unreachable tolerance: no tail-rotor solve converges
  const Case c = load_case("uh60a", {"tail.rotor.max_iterations=1", "tail.rotor.tolerance=1e-14"});
  const Model model = build_model(c);
  const analysis::TrimSolution t = analysis::trim(c, model, level(60.0));
  CHECK_FALSE(t.converged());
  CHECK_FALSE(t.summary.tail_rotor_converged);
  CHECK(t.status == analysis::TrimStatus::kTailRotorNotConverged);
  analysis::LinearizeOptions lo;
  lo.trim = level(60.0);
  CHECK_THROWS_AS(analysis::linearize(c, model, lo), analysis::TrimNotConverged);
  for (const std::string cmd : {"linearize", "periodic", "simulate"}) {
    const auto r =
        test::run_cli(cmd + " uh60a --speed 60 --set tail.rotor.max_iterations=1 --set tail.rotor.tolerance=1e-14" +
                      (cmd == "simulate" ? " --tf 0.1" : ""));
    INFO(cmd << ": " << r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("tail") != std::string::npos);
  }
}

TEST_CASE("any finite azimuth is an azimuth: 1e308 deg is the angle it is modulo 360", "[analysis][linearize]") {
  // it made the harmonics' n psi overflow and the model NaN ("internal error" or "not finite")
  const Case c = load_case("bousman");
  const Model model = build_model(c);
  analysis::LinearizeOptions huge;
  huge.trim = level(0.0);
  huge.azimuth_deg = 1e308;
  analysis::LinearizeOptions reduced = huge;
  reduced.azimuth_deg = std::remainder(1e308, 360.0);
  CHECK(huge.azimuth_rad() == reduced.azimuth_rad());
  CHECK(std::abs(huge.azimuth_rad()) <= 3.14159265358979323846);
  const auto a = analysis::linearize(c, model, huge), b = analysis::linearize(c, model, reduced);
  REQUIRE(a.model.A.allFinite());
  CHECK(a.model.A == b.model.A);
  CHECK(*a.azimuth_deg == 1e308);  // reported as given
}
