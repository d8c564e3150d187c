// Fuzz target: a case file as TOML bytes -> load (io/parse_case) -> model -> evaluation at rest
// -> linear model and simulator derivative at rest -> for cheap cases, one short trim. The
// contract it checks:
//  - bad input is a CaseError (file, key, reason), never a crash, a hang or another exception
//    (a selection the linearizer or simulator refuses is std::invalid_argument, which the CLI
//    reports as CaseError);
//  - a case that builds evaluates to finite E and Y at rest (the loader's physical ranges, then
//    build_model's own check, catch the absurd values that would overflow), and so do its linear
//    model and simulator derivative;
//  - a trim reported converged has a finite residual within the tolerance.
// A breach aborts, which libFuzzer (fuzz_case, ROTORAD_FUZZ) and the corpus replay
// (fuzz_replay, a ctest of every build) report as a finding. Each execution stays cheap: the
// downwash tables are not built (no file is touched) and the trim takes two steps at most.
#include "core/helicopter.h"
#include "io/case_file.h"
#include "io/model_from_case.h"
#include "linear/linearizer.h"
#include "sim/integrator.h"
#include "trim/harmonic_balance.h"
#include "trim/hybrid_solver.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_case: FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

void check_evaluation_at_rest(const rotorad::Model& model) {
  using namespace rotorad;
  const Layout& L = model.layout();
  const Eigen::VectorXd X = rest_state(model);
  Eigen::VectorXd E(L.size_e()), Y(L.size_y());
  evaluate<double>(model, Representation{}, X, E, Y);
  if (E.allFinite() && Y.allFinite()) return;
  const auto names = layout_names(L, false, false, false);
  for (Eigen::Index i = 0; i < E.size(); ++i)
    if (!std::isfinite(E(i))) finding("a loaded case evaluates to a non-finite " + names.e[i] + " at rest");
  for (Eigen::Index i = 0; i < Y.size(); ++i)
    if (!std::isfinite(Y(i))) finding("a loaded case evaluates to a non-finite " + names.y[i] + " at rest");
}

// The linear model and the simulator's first derivative at rest: a selection they refuse is an
// std::invalid_argument (the CLI turns it into CaseError, exit 2); what they return is finite.
void linear_and_simulation_at_rest(const rotorad::Case& c, const rotorad::Model& model) {
  using namespace rotorad;
  const Eigen::VectorXd X = rest_state(model);
  try {
    const linear::Linearizer lin(model, c.linearization.selection, linear::Frame::kRotating);
    const linear::StateSpace ss = lin.linearize(X);
    if (!ss.A.allFinite() || !ss.B.allFinite() || !ss.C.allFinite() || !ss.D.allFinite())
      finding("the linear model at rest is not finite");
  } catch (const std::invalid_argument&) {
  }
  try {
    const sim::Simulator s(model, c.integration.selection, X);
    Eigen::VectorXd dz;
    s.derivative(0.0, s.initial_state(), Eigen::VectorXd::Zero(s.inputs()), dz);
    if (!dz.allFinite()) finding("the simulator's z' at rest is not finite");
  } catch (const std::invalid_argument&) {
  }
}

// Cheap enough to trim inside one fuzz execution (a few milliseconds).
bool cheap_trim(const rotorad::trim::HarmonicBalance& hb) {
  return hb.unknowns() <= 40 && hb.azimuth_points() <= 40 && hb.unknowns() == hb.equations();
}

void run_case(const std::string& text) {
  using namespace rotorad;
  Case c;
  try {
    c = parse_case(text, "fuzz.toml");
  } catch (const CaseError&) {
    return;  // rejected with file, key and reason: the expected outcome for most inputs
  }
  c.helicopter.tail_wake.enabled = false;  // no downwash tables: no file, no seconds of tabulation
  std::vector<std::string> warnings;
  std::optional<Model> built;
  try {
    built.emplace(build_model(c, ModelBuildOptions{DownwashCache::kOff}, &warnings));
  } catch (const CaseError&) {
    // build_model's net under the loader's ranges (a non-finite evaluation at rest, named by
    // equation): still an input error with exit 2, so not a finding
    return;
  }
  const Model& model = *built;
  check_evaluation_at_rest(model);
  linear_and_simulation_at_rest(c, model);
  const trim::HarmonicBalance hb(model, c.trim, trim::FlightCondition{});
  if (!cheap_trim(hb)) return;
  const trim::TrimResult r = trim::solve_hybrid(hb, true, {1e-9, 2});
  if (r.converged && !(r.residual_norm <= 1e-9))
    finding("a trim reported converged with max |F| = " + std::to_string(r.residual_norm));
  if (r.converged && !r.V.allFinite()) finding("a trim reported converged with non-finite unknowns");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;  // the built-in cases are under 12 kB
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    run_case(text);
  } catch (const std::exception& e) {
    finding(std::string("exception other than CaseError: ") + e.what());
  }
  return 0;
}
