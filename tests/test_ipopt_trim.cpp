// Trim posed for Ipopt (trim/ipopt_trim.h): the sparse AD Jacobian of the harmonic-balance
// residual against the dense one, Ipopt and the Powell-hybrid baseline reaching the same trim,
// the objectives when the selection has more unknowns than equations (each must do at least as
// well as a known feasible point), bounds on unknowns and stick travel, and honest failure.
#include "trim/hybrid_solver.h"
#include "ad/jacobian.h"
#include "io/model_from_case.h"
#include "trim/ipopt_trim.h"
#include "trim/trim_jacobian.h"
#include "trim/trim_run.h"
#include "tests/support.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace rotorad;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

trim::FlightCondition airspeed_kt(double kt) {
  trim::FlightCondition f;
  f.speed = kt * 1.6878098571;
  return f;
}

int unknown_index(const trim::HarmonicBalance& hb, const std::string& name) {
  const auto& n = hb.unknown_names();
  const auto it = std::find(n.begin(), n.end(), name);
  REQUIRE(it != n.end());
  return static_cast<int>(it - n.begin());
}

double main_rotor_power(const trim::HarmonicBalance& hb, const Eigen::VectorXd& V) {
  Eigen::VectorXd F;
  double torque = 0.0;
  hb.residual<double>(V, F, &torque);
  return torque * hb.model().parameters().rotor.omega;
}

}  // namespace

TEST_CASE("sparse trim Jacobian equals the dense AD Jacobian", "[trim][ipopt]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, airspeed_kt(80.0));
  const Eigen::VectorXd V0 = hb.initial_guess();
  const trim::TrimSparseJacobian J(hb, V0);
  // The UH-60A trim Jacobian is nearly dense (the rotor couples everything); a few structural
  // zeros remain (e.g. the inflow equations do not depend on the rotor-speed-free attitudes).
  CHECK(J.nonzeros() < hb.unknowns() * hb.equations());
  CHECK(J.colour_count() <= hb.unknowns());
  CHECK(J.chunks() == ad::chunk_passes(J.colour_count()));
  CHECK(J.chunks() == (ad::widest_chunk() == 16 ? 2 : 3));  // 23 colours: 16 + 8 wide, or 3 x 8
  // at a different point than the one the structure was found at
  Eigen::VectorXd V = V0;
  for (int j = 0; j < V.size(); ++j) V(j) += 0.01 * std::sin(1.7 * j + 0.3);
  std::vector<double> values;
  Eigen::VectorXd F;
  J.evaluate(V, values, &F);
  const Eigen::MatrixXd D = hb.jacobian(V);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(D.rows(), D.cols());
  for (int k = 0; k < J.nonzeros(); ++k) S(J.row_index()[k], J.col_index()[k]) = values[k];
  CHECK((S - D).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + D.cwiseAbs().maxCoeff()));
  Eigen::VectorXd Fd;
  hb.residual<double>(V, Fd);
  CHECK((F - Fd).cwiseAbs().maxCoeff() <= 1e-13);
  // column-major, 0-based, in range
  for (int k = 1; k < J.nonzeros(); ++k) CHECK(J.col_index()[k] >= J.col_index()[k - 1]);
}

TEST_CASE("the structure cache probes once per selection and changes no trim", "[trim][ipopt]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  // two flight conditions of one selection, then another selection (more harmonics)
  const trim::HarmonicBalance hb80(model, c.trim, airspeed_kt(80.0));
  const trim::HarmonicBalance hb100(model, c.trim, airspeed_kt(100.0));
  TrimSettings more = c.trim;
  more.harmonics = 4;
  const trim::HarmonicBalance hb4(model, more, airspeed_kt(100.0));
  CHECK(trim::TrimStructureCache::key(hb80) == trim::TrimStructureCache::key(hb100));
  CHECK(trim::TrimStructureCache::key(hb80) != trim::TrimStructureCache::key(hb4));

  auto cache = std::make_shared<trim::TrimStructureCache>();
  trim::IpoptTrimOptions cached;
  cached.structure_cache = cache;
  const trim::TrimResult fresh = trim::solve_ipopt(hb100, trim::IpoptTrimOptions{});  // probes itself
  const trim::TrimResult first = trim::solve_ipopt(hb80, cached);
  CHECK(cache->size() == 1);
  const trim::TrimResult second = trim::solve_ipopt(hb100, cached);  // the structure from 80 kt
  CHECK(cache->size() == 1);
  REQUIRE(first.converged);
  REQUIRE(second.converged);
  REQUIRE(fresh.converged);
  // the probe is one dense AD Jacobian: 2 passes (16 + 8 wide; 3 x 8 in a sanitizer build) for
  // 23 unknowns, at every azimuth
  const int probe = ad::chunk_passes(hb100.unknowns()) * hb100.azimuth_points();
  CHECK(second.model_evaluations == fresh.model_evaluations - probe);
  CHECK(second.iterations == fresh.iterations);
  CHECK((second.V - fresh.V).cwiseAbs().maxCoeff() <= 1e-12);
  // another selection probes its own structure
  const trim::TrimResult other = trim::solve_ipopt(hb4, cached);
  CHECK(other.converged);
  CHECK(cache->size() == 2);
}

TEST_CASE("a structure cached in hover serves forward flight exactly", "[trim][ipopt]") {
  // In hover the forward speed is exactly zero and some derivatives vanish identically: the
  // hover structure must not be used at 5 kt (the Jacobian would miss entries and Newton's
  // quadratic convergence would become linear), as happened in a sweep from 0 kt.
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  const trim::HarmonicBalance hover(model, c.trim, airspeed_kt(0.0));
  const trim::HarmonicBalance slow(model, c.trim, airspeed_kt(5.0));
  CHECK(trim::TrimStructureCache::key(hover) != trim::TrimStructureCache::key(slow));
  auto cache = std::make_shared<trim::TrimStructureCache>();
  trim::IpoptTrimOptions cached;
  cached.structure_cache = cache;
  cached.stick_travel_bounds = false;
  const trim::TrimResult h = trim::solve_ipopt(hover, cached);
  REQUIRE(h.converged);
  trim::IpoptTrimOptions plain = cached;
  plain.structure_cache.reset();
  const trim::TrimResult a = trim::solve_ipopt(slow, cached, &h.V);  // continuation from hover
  const trim::TrimResult b = trim::solve_ipopt(slow, plain, &h.V);
  REQUIRE(a.converged);
  REQUIRE(b.converged);
  CHECK(a.iterations == b.iterations);
  CHECK((a.V - b.V).cwiseAbs().maxCoeff() <= 1e-9);
  // the dense UH-60A pattern: the colouring saves no chunk, so the cache keeps every entry
  const auto s = cache->get(slow, h.V);
  CHECK(static_cast<int>(s->row.size()) == slow.unknowns() * slow.equations());
}

TEST_CASE("the feasibility problem without a Hessian reaches the L-BFGS trim", "[trim][ipopt]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, airspeed_kt(100.0));
  trim::IpoptTrimOptions lbfgs;
  lbfgs.limited_memory_hessian = true;
  const trim::TrimResult a = trim::solve_ipopt(hb, trim::IpoptTrimOptions{});
  const trim::TrimResult b = trim::solve_ipopt(hb, lbfgs);
  REQUIRE(a.converged);
  REQUIRE(b.converged);
  // both solve F(V) = 0 to 1e-9 (scaled); the unknowns agree to the conditioning of that
  CHECK((a.V - b.V).cwiseAbs().maxCoeff() <= 1e-6);
}

TEST_CASE("reusing the Jacobian at an iterate that is already a trim changes no solution", "[trim][ipopt]") {
  // Ipopt asks for J at its last iterate only for the dual-infeasibility test; at a point that
  // meets the tolerance the previous J is handed over. Same iterates, same solution, one AD
  // Jacobian fewer; with the reuse off every request gets a fresh one.
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  for (double kt : {0.0, 100.0}) {
    INFO(kt << " kt");
    const trim::HarmonicBalance hb(model, c.trim, airspeed_kt(kt));
    trim::IpoptTrimOptions fresh;
    fresh.reuse_jacobian_at_trim = false;
    const trim::TrimResult a = trim::solve_ipopt(hb, trim::IpoptTrimOptions{});
    const trim::TrimResult b = trim::solve_ipopt(hb, fresh);
    REQUIRE(a.converged);
    REQUIRE(b.converged);
    CHECK(a.iterations == b.iterations);
    CHECK((a.V - b.V).cwiseAbs().maxCoeff() == 0.0);
    CHECK(a.residual_norm <= 1e-9);
    CHECK(a.jacobian_evaluations == b.jacobian_evaluations - 1);
  }
}

TEST_CASE("Ipopt and the hybrid baseline reach the same trim", "[trim][ipopt]") {
  struct Point {
    const char* name;
    double speed;
  };
  for (const Point p : {Point{"uh60a", 1.0}, Point{"uh60a", 100.0}, Point{"flt-rotor", 0.2}}) {
    DYNAMIC_SECTION(p.name << " at " << p.speed) {
      const Case c = load_case(p.name);
      const Model model = build_model(c);
      trim::FlightCondition f = std::string(p.name) == "uh60a" ? airspeed_kt(p.speed) : trim::FlightCondition{};
      if (std::string(p.name) != "uh60a") f.speed = p.speed;
      const trim::HarmonicBalance hb(model, c.trim, f);
      const trim::TrimResult h = trim::solve_hybrid(hb, true, {1e-10, 400});
      trim::IpoptTrimOptions o;
      o.limits.tolerance = 1e-10;
      const trim::TrimResult i = trim::solve_ipopt(hb, o);
      INFO(h.message << " / " << i.message);
      REQUIRE(h.converged);
      REQUIRE(i.converged);
      CHECK(i.residual_norm <= 1e-10);
      CHECK((i.V - h.V).cwiseAbs().maxCoeff() <= 1e-7);
      CHECK(i.model_evaluations > 0);
      CHECK(i.jacobian_evaluations > 0);
    }
  }
}

TEST_CASE("minimum power and minimum control deviation with a free stabilator", "[trim][ipopt][physics]") {
  // Freeing both stabilator halves gives two more unknowns than equations.
  const Case c = load_case("uh60a", {"trim.fixed_controls=[\"theta_0TR\", \"i_TS1\", \"i_TS2\"]"});
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, airspeed_kt(100.0));
  REQUIRE(hb.unknowns() == hb.equations() + 2);
  const int s1 = unknown_index(hb, "i_TS1"), s2 = unknown_index(hb, "i_TS2");
  // a known feasible point: the square trim with the stabilator at 0 deg
  const Case square_case = load_case("uh60a");
  const Model square_model = build_model(square_case);
  const trim::HarmonicBalance square(square_model, square_case.trim, airspeed_kt(100.0));
  const trim::TrimResult sq = trim::solve_hybrid(square, true, {1e-10, 400});
  REQUIRE(sq.converged);
  Eigen::VectorXd feasible(hb.unknowns());
  for (int i = 0; i < hb.unknowns(); ++i) {
    const auto& n = square.unknown_names();
    const auto it = std::find(n.begin(), n.end(), hb.unknown_names()[i]);
    feasible(i) = it == n.end() ? 0.0 : sq.V(it - n.begin());
  }
  Eigen::VectorXd F;
  hb.residual<double>(feasible, F);
  REQUIRE(F.cwiseAbs().maxCoeff() <= 1e-9);

  trim::IpoptTrimOptions o;
  o.limits.tolerance = 1e-9;
  o.bounds = {{"i_TS1", -10 * kDeg, 40 * kDeg}, {"i_TS2", -10 * kDeg, 40 * kDeg}};
  SECTION("minimum power") {
    o.objective = trim::TrimObjective::kMinimumPower;
    const trim::TrimResult r = trim::solve_ipopt(hb, o, &feasible);
    INFO(r.message);
    REQUIRE(r.converged);
    CHECK(main_rotor_power(hb, r.V) <= main_rotor_power(hb, feasible) * (1.0 + 1e-9));
    CHECK(r.V(s1) >= -10 * kDeg - 1e-7);
    CHECK(r.V(s1) <= 40 * kDeg + 1e-7);
    CHECK(r.V(s2) <= 40 * kDeg + 1e-7);
  }
  SECTION("minimum control deviation from a reference with the longitudinal cyclic at -4 deg") {
    o.objective = trim::TrimObjective::kMinimumControlDeviation;
    o.reference = {{"pitch_1s", -4 * kDeg}, {"i_TS1", 0.0}, {"i_TS2", 0.0}};
    const trim::TrimResult r = trim::solve_ipopt(hb, o, &feasible);
    INFO(r.message);
    REQUIRE(r.converged);
    auto deviation = [&](const Eigen::VectorXd& V) {
      double d = 0.0;
      for (int i = 0; i < hb.unknowns(); ++i) {
        if (hb.unknown_x_index(i) < model.layout().theta()) continue;
        double ref = feasible(i);
        for (const auto& [name, value] : o.reference)
          if (name == hb.unknown_names()[i]) ref = value;
        d += (V(i) - ref) * (V(i) - ref);
      }
      return d;
    };
    CHECK(deviation(r.V) < deviation(feasible));
    // the stabilator moved to bring the cyclic toward -4 deg
    CHECK(r.V(unknown_index(hb, "pitch_1s")) > feasible(unknown_index(hb, "pitch_1s")));
  }
}

TEST_CASE("bounds on controls and stick travel are respected or reported", "[trim][ipopt]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  SECTION("an infeasible bound on a square trim is not converged") {
    const trim::HarmonicBalance hb(model, c.trim, airspeed_kt(100.0));
    trim::IpoptTrimOptions o;
    o.bounds = {{"pitch_0", 0.0, 10 * kDeg}};  // the trim needs about 18 deg
    o.limits.max_iterations = 60;
    const trim::TrimResult r = trim::solve_ipopt(hb, o);
    CHECK_FALSE(r.converged);
    CHECK(r.residual_norm > 1e-6);
  }
  SECTION("stick travel: 150 kt needs more than full forward stick") {
    const trim::HarmonicBalance hb(model, c.trim, airspeed_kt(150.0));
    trim::IpoptTrimOptions o;
    o.limits.max_iterations = 60;
    const trim::TrimResult bounded = trim::solve_ipopt(hb, o);
    CHECK_FALSE(bounded.converged);
    o.stick_travel_bounds = false;
    const trim::TrimResult free = trim::solve_ipopt(hb, o);
    CHECK(free.converged);
  }
  SECTION("options naming unknowns that do not exist") {
    const trim::HarmonicBalance hb(model, c.trim, airspeed_kt(100.0));
    trim::IpoptTrimOptions o;
    o.bounds = {{"pitch_2s", 0.0, 1.0}};
    CHECK_THROWS_AS(trim::solve_ipopt(hb, o), std::invalid_argument);
  }
}

TEST_CASE("rotorad trim --solver ipopt on the command line", "[cli][trim][ipopt]") {
  const auto r = test::run_cli("trim uh60a --speed 100 --solver ipopt --json");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.output);
  CHECK(j["converged"] == true);
  CHECK(j["solver"] == "ipopt");
  CHECK(j["residual_norms"].contains("flap"));
  CHECK(j["residual_norms"].contains("forces"));
  CHECK(j["pilot_controls"].size() == 4);
  const auto sq = test::run_cli("trim uh60a --speed 100 --solver hybrid-ad --objective power");
  CHECK(sq.exit_code == 2);
  CHECK(sq.output.find("ipopt") != std::string::npos);
  const auto over =
      test::run_cli("trim uh60a --speed 100 --solver ipopt --set 'trim.fixed_controls=[\"theta_0TR\",\"i_TS1\"]'");
  CHECK(over.exit_code == 2);
  CHECK(over.output.find("--objective") != std::string::npos);
  const auto pw = test::run_cli(
      "trim uh60a --speed 100 --solver ipopt --objective power --bound i_TS1=-10:40 --json "
      "--set 'trim.fixed_controls=[\"theta_0TR\",\"i_TS1\"]'");
  INFO(pw.output);
  CHECK(pw.exit_code == 0);
  const auto bad = test::run_cli("trim uh60a --speed 100 --solver ipopt --bound nothing=0:1");
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("not a trim unknown") != std::string::npos);
}
