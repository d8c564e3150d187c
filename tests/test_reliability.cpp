// Reliability at library level: an empty trim selection refused at
// load and by the harmonic balance (it crashed), physical ranges at load naming the key, the
// hybrid solver's iteration limit, NaN propagation through safe_sqrt, every DOF without inertia
// named whatever the pivot order, the linear model of a selection without inputs (full, reduced
// and body-axis; the body-axis one crashed), Ipopt leaving
// the caller's OpenMP setting alone, and the downwash cache as a policy the caller chooses.
#include "analysis/linearize.h"
#include "core/scalar.h"
#include "io/case_file.h"
#include "io/downwash_tables.h"
#include "io/model_from_case.h"
#include "linear/linearizer.h"
#include "linear/state_selection.h"
#include "sim/integrator.h"
#include "trim/harmonic_balance.h"
#include "trim/hybrid_solver.h"
#include "trim/ipopt_trim.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

#ifdef ROTORAD_TEST_HAVE_OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

using namespace rotorad;
using Catch::Matchers::Contains;

namespace {

std::string uh60a_text() { return test::read_source_file("cases/uh60a.toml"); }

CaseError load_error(const std::string& text, const std::vector<std::string>& overrides) {
  try {
    parse_case(text, "test.toml", overrides);
  } catch (const CaseError& e) {
    return e;
  }
  FAIL("the case loaded");
  throw std::logic_error("unreachable");
}

trim::FlightCondition airspeed_kt(double kt) {
  trim::FlightCondition f;
  f.speed = kt * 1.6878098571;
  return f;
}

const std::vector<std::string> kEmptyTrim{"trim.rotor_dofs=[]",     "trim.augmented=[]",
                                          "trim.fixed_dofs=[]",     "trim.fixed_equations=[]",
                                          "trim.fixed_controls=[]", "trim.blade_control_types=[]"};

}  // namespace

TEST_CASE("an empty trim selection is an input error at load", "[reliability][case_file]") {
  for (const std::string name : {"uh60a", "bousman", "flt-rotor"}) {
    INFO(name);
    const std::string text = test::read_source_file("cases/" + name + ".toml");
    const CaseError e = load_error(text, kEmptyTrim);
    CHECK(e.key() == "trim");
    CHECK_THAT(e.reason(), Contains("empty"));
    // a file cut right after its [trim] header (what the fuzzer found), and one without [trim]
    const auto at = text.find("[trim]");
    REQUIRE(at != std::string::npos);
    const CaseError cut = load_error(text.substr(0, at + 7), {});
    CHECK(cut.key() == "trim");
    CHECK_THAT(cut.reason(), Contains("empty"));
    const auto next = text.find("\n[", at + 1);
    const CaseError none = load_error(text.substr(0, at) + (next == std::string::npos ? "" : text.substr(next)), {});
    CHECK(none.key() == "trim");
    CHECK_THAT(none.reason(), Contains("missing required table"));
  }
}

TEST_CASE("the harmonic balance refuses an empty selection instead of crashing", "[reliability][trim]") {
  const Model model = build_model(load_case("bousman"));
  const TrimSettings empty;  // nothing selected
  CHECK_THROWS_AS(trim::HarmonicBalance(model, empty, trim::FlightCondition{}), std::invalid_argument);
  CHECK_THROWS_WITH(trim::HarmonicBalance(model, empty, trim::FlightCondition{}), Contains("empty"));
}

TEST_CASE("finite but absurd values are refused at load, by key", "[reliability][case_file]") {
  const std::string text = uh60a_text();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"fuselage.cg.station=1e308", "fuselage.cg.station"},
      {"fuselage.reference.buttline=1e308", "fuselage.reference.buttline"},
      {"rotor.aero.twist_slope=1e308", "rotor.aero.twist_slope"},
      {"rotor.aero.drag=[1e308, 0.0, 1.2]", "rotor.aero.drag[0]"},
      {"rotor.aero.camber_moment=[1e308]", "rotor.aero.camber_moment[0]"},
      {"tail.rotor.tan_delta3=-1e308", "tail.rotor.tan_delta3"},
      {"tail.rotor.flap_spring=1e308", "tail.rotor.flap_spring"},
      {"tail.rotor.station=-1e300", "tail.rotor.station"},
      {"rotor.aero.lift_slope=1e308", "rotor.aero.lift_slope"},
      // beyond the keys of the issue: what else overflowed in a probe of every float key at 1e308
      {"environment.gravity=1e308", "environment.gravity"},
      {"environment.air_density=1e308", "environment.air_density"},
      {"rotor.blade.mass=1e308", "rotor.blade"},
      {"tail.rotor.blade_mass=1e150", "tail.rotor.blade_mass"},
      {"fuselage.mass=1e308", "fuselage.mass"},
      {"rotor.omega=1e150", "rotor.omega"},
      {"tail.rotor.omega=1e308", "tail.rotor.omega"},
      {"tail.rotor.semichord=1e150", "tail.rotor.semichord"},
      {"tail.rotor.blade_flap_inertia=1e308", "tail.rotor.blade_flap_inertia"},
      {"rotor.springs.lag_damper.arm=1e308", "rotor.springs.lag_damper.arm"},
      {"rotor.springs.lag_damper.zero_angle=-1e308", "rotor.springs.lag_damper.zero_angle"},
  };
  for (const auto& [override, key] : cases) {
    INFO(override);
    const CaseError e = load_error(text, {override});
    CHECK(e.file() == "test.toml");
    CHECK(e.key() == key);
    CHECK_THAT(e.reason(), Contains("must"));
  }
  // [integration] and [linearization] settings that would run for hours or fail inside the solver
  for (const auto& [override, key] : std::vector<std::pair<std::string, std::string>>{
           {"integration.tolerance=1e-300", "integration.tolerance"},
           {"integration.tolerance=2.0", "integration.tolerance"},
           {"integration.final_time=1e300", "integration.final_time"},
           {"integration.output_points=100000000", "integration.output_points"},
           {"linearization.perturbation=1e308", "linearization.perturbation"}}) {
    INFO(override);
    CHECK(load_error(text, {override}).key() == key);
  }
  // the net under the ranges: parameters set past the loader (as a library caller may) that make
  // the model overflow are refused when the model is built, naming the first non-finite equation
  Case c = load_case("uh60a");
  c.helicopter.fuselage.mass = 1e308;
  c.helicopter.tail_wake.enabled = false;  // no tables to tabulate
  try {
    build_model(c, ModelBuildOptions{DownwashCache::kOff});
    FAIL("built");
  } catch (const CaseError& e) {
    CHECK(e.file() == "builtin:uh60a");
    CHECK_THAT(e.reason(), Contains("non-finite equation") && Contains("at rest"));
  }
  // the built-in cases lie well inside every range
  for (const std::string name : {"uh60a", "bousman", "flt-rotor"}) CHECK_NOTHROW(load_case(name));
}

TEST_CASE("the hybrid solver honours max_iterations", "[reliability][trim]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, airspeed_kt(100.0));
  const trim::TrimResult one = trim::solve_hybrid(hb, true, {1e-9, 1});
  INFO(one.message);
  CHECK_FALSE(one.converged);
  CHECK(one.iterations <= 1);
  CHECK_THAT(one.message, Contains("iteration limit 1"));
  const trim::TrimResult full = trim::solve_hybrid(hb, true, {1e-9, 200});
  CHECK(full.converged);
  CHECK(full.iterations > 1);
  CHECK(full.iterations <= 200);
}

TEST_CASE("safe_sqrt propagates NaN", "[reliability][scalar]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(safe_sqrt(nan)));
  CHECK(safe_sqrt(-1.0) == 0.0);  // its purpose: sqrt(max(x, 0)) with a finite derivative at 0
  CHECK(safe_sqrt(4.0) == 2.0);
  const AutoDiffN<8> x(nan, 8, 0);
  CHECK(std::isnan(safe_sqrt(x).value()));
  const AutoDiffN<8> neg(-1.0, 8, 0);
  CHECK(safe_sqrt(neg).value() == 0.0);
  CHECK(safe_sqrt(neg).derivatives().isZero());
}

TEST_CASE("a singular mass matrix names every DOF without inertia, whatever the pivots", "[reliability][linear]") {
  // columns 1 and 3 have no inertia; the others are coupled
  Eigen::MatrixXd M(4, 4);
  M << 2, 0, 1, 0,  //
      1, 0, 3, 0,   //
      0, 0, 0, 0,   //
      0, 0, 0, 0;
  const std::vector<std::string> names{"a_ddot", "b_ddot", "c_ddot", "d_ddot"};
  std::string first;
  try {
    linear::check_mass_matrix(M, names, "test");
    FAIL("not singular");
  } catch (const linear::SingularMassMatrix& e) {
    first = e.what();
  }
  CHECK_THAT(first, Contains("b_ddot, d_ddot have no inertia"));
  // the same matrix with its columns in the other order (a different pivot sequence)
  Eigen::MatrixXd P(4, 4);
  P << M.col(3), M.col(2), M.col(1), M.col(0);
  try {
    linear::check_mass_matrix(P, {"d_ddot", "c_ddot", "b_ddot", "a_ddot"}, "test");
    FAIL("not singular");
  } catch (const linear::SingularMassMatrix& e) {
    CHECK_THAT(std::string(e.what()), Contains("d_ddot, b_ddot have no inertia"));
  }
  // a singular coupling without a zero column: both DOF of the null direction are named
  Eigen::MatrixXd C(2, 2);
  C << 1, 1, 1, 1;
  CHECK_THROWS_WITH(linear::check_mass_matrix(C, {"x_ddot", "y_ddot"}, "test"),
                    Contains("x_ddot, y_ddot have no inertia"));
}

TEST_CASE("a linear model without inputs has an empty B (no solve on an empty block)", "[reliability][linear]") {
  const Case c = load_case("bousman");
  const Model model = build_model(c);
  Selection s = c.linearization.selection;
  s.blade_control_types.clear();
  s.blade_control_components.clear();
  s.fixed_controls.clear();
  const linear::Linearizer lin(model, s, linear::Frame::kNonrotating);
  const linear::StateSpace ss = lin.linearize(rest_state(model));
  CHECK(ss.B.cols() == 0);
  CHECK(ss.D.cols() == 0);
  CHECK(ss.A.allFinite());
  CHECK(ss.A.rows() > 0);
}

TEST_CASE("the body-axis model of a linearization without inputs has an empty B (it crashed)",
          "[reliability][linear]") {
  // linearize uh60a --speed 100 --reduce body8 --inputs controls without blade or fixed controls:
  // body8 took the maximum of an empty row of D through a null pointer (SIGSEGV, exit 139)
  Case c = load_case("uh60a");
  c.linearization.selection.blade_control_types.clear();
  c.linearization.selection.blade_control_components.clear();
  c.linearization.selection.fixed_controls.clear();
  const Model model = build_model(c);
  analysis::LinearizeOptions o;
  o.trim.flight.speed_kt = 100.0;
  o.reduce = analysis::Reduction::kBody8;
  o.inputs = analysis::LinearInputs::kControls;
  const analysis::LinearModel m = analysis::linearize(c, model, o);
  CHECK(m.model.A.rows() == 8);
  CHECK(m.model.A.allFinite());
  CHECK(m.model.B.rows() == 8);
  CHECK(m.model.B.cols() == 0);
  CHECK(m.model.D.cols() == 0);
  // the same selection with the mixer's stick inputs: the mixer drives controls the model does
  // not have, an input error of the case naming [linearization] (it was an internal error, exit 1)
  o.inputs = analysis::LinearInputs::kAuto;
  try {
    analysis::linearize(c, model, o);
    FAIL("pilot inputs without the mixer's controls were accepted");
  } catch (const CaseError& e) {
    CHECK_THAT(e.what(), Contains("linearization") && Contains("pitch_1s"));
  }
}

TEST_CASE("Ipopt leaves the caller's OpenMP thread setting alone", "[reliability][trim]") {
#ifdef ROTORAD_TEST_HAVE_OPENMP
  unsetenv("OMP_NUM_THREADS");
  omp_set_num_threads(3);
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, airspeed_kt(80.0));
  trim::IpoptTrimOptions o;
  o.limits.max_iterations = 3;
  (void)trim::solve_ipopt(hb, o);
  CHECK(omp_get_max_threads() == 3);
#else
  WARN("skipped: built without OpenMP");
#endif
}

TEST_CASE("the downwash cache is a policy of the caller; a failed write is a warning", "[reliability][downwash]") {
  namespace fs = std::filesystem;
  const std::string path = test::write_temp_file("cache-policy.toml", uh60a_text());
  const fs::path cache = fs::path(path).parent_path() / "cache-policy.downwash.cbor";
  fs::remove(cache);
  const Case c = load_case(path);
  std::vector<std::string> warnings;
  // off and read-only: nothing written
  build_model(c, ModelBuildOptions{DownwashCache::kOff}, &warnings);
  CHECK_FALSE(fs::exists(cache));
  build_model(c, ModelBuildOptions{DownwashCache::kReadOnly}, &warnings);
  CHECK_FALSE(fs::exists(cache));
  CHECK(warnings.empty());
  // read-write: the cache beside the case
  build_model(c, ModelBuildOptions{DownwashCache::kReadWrite}, &warnings);
  CHECK(fs::exists(cache));
  CHECK(warnings.empty());
  // nowhere to write (an absolute table_file and a temporary directory that are not writable):
  // the model is still built and the failure comes back as a warning naming the targets
  const Case unwritable = load_case(path, {"tail.wake.table_file=\"/proc/rotorad-no/x.downwash.json\""});
  // first a temporary directory that does not exist: no fallback at all, still no exception
  const char* old_tmp = std::getenv("TMPDIR");
  const std::string saved = old_tmp ? old_tmp : "";
  setenv("TMPDIR", "/nonexistent/rotorad-no", 1);
  std::vector<std::string> w1;
  CHECK_NOTHROW(build_model(unwritable, ModelBuildOptions{DownwashCache::kReadWrite}, &w1));
  CHECK(w1.size() == 1);
  setenv("TMPDIR", "/proc", 1);  // exists, but no directory can be made in it
  std::vector<std::string> w2;
  const Model m = build_model(unwritable, ModelBuildOptions{DownwashCache::kReadWrite}, &w2);
  if (old_tmp)
    setenv("TMPDIR", saved.c_str(), 1);
  else
    unsetenv("TMPDIR");
  REQUIRE(w2.size() == 1);
  CHECK_THAT(w2[0], Contains("could not be cached") && Contains("/proc/rotorad-no/x.downwash.json"));
  CHECK(m.has_downwash());
  fs::remove(cache);
}

TEST_CASE("the simulator refuses an infinite horizon and an unresolvable tolerance", "[reliability][sim]") {
  const Case c = load_case("bousman");
  const Model model = build_model(c);
  const sim::Simulator s(model, c.integration.selection, rest_state(model));
  CHECK_THROWS_AS(s.simulate(std::numeric_limits<double>::infinity(), 1e-3, 3), std::invalid_argument);
  CHECK_THROWS_AS(s.simulate(0.1, 1e-300, 3), std::invalid_argument);
  CHECK_THROWS_AS(s.simulate(0.1, std::numeric_limits<double>::quiet_NaN(), 3), std::invalid_argument);
}

TEST_CASE("faults are typed where they are found: user data, failed results and broken preconditions",
          "[reliability]") {
  // core/case_error.h: InvalidInput for data a layer cannot use (analysis/ names its file and key),
  // OperationFailed for a result that cannot be had, std::invalid_argument alone for a caller's
  // broken precondition, which must not be reported as a bad case file
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  Selection s = c.linearization.selection;
  s.fixed_rate_dofs = {kThetaY};  // displacements without their rates
  CHECK_THROWS_AS(linear::Linearizer(model, s, linear::Frame::kNonrotating), InvalidInput);
  const linear::Linearizer lin(model, c.linearization.selection, linear::Frame::kNonrotating);
  const Eigen::VectorXd wrong_size = Eigen::VectorXd::Zero(3);
  try {
    (void)lin.linearize(wrong_size);
    FAIL("a state of the wrong size was linearized");
  } catch (const InvalidInput&) {
    FAIL("a broken precondition was typed as the user's data");
  } catch (const std::invalid_argument&) {
  }
  // an integration whose solution blows up is a failed operation, not an internal error
  const sim::OdeRhs blow_up = [](double, const Eigen::VectorXd& z, Eigen::VectorXd& dz) { dz = z.cwiseProduct(z); };
  sim::RkOptions o;
  CHECK_THROWS_AS(sim::integrate(blow_up, 0.0, Eigen::VectorXd::Constant(1, 1.0), {2.0}, o), OperationFailed);
  // a trim hold on the azimuth is the user's option, named as such
  analysis::TrimOptions to;
  to.flight.speed_kt = 100.0;
  to.flight.holds = {{"psi", 0.0}};
  try {
    (void)analysis::trim(c, model, to);
    FAIL("a hold on the azimuth was accepted");
  } catch (const OptionError& e) {
    CHECK(e.key() == "hold");
  }
}
