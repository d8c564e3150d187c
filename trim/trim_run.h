// One trim with a chosen solver, timed and summarised (trim/trim_summary.h): what
// analysis::trim runs for `rotorad trim`, every sweep point and every operation that starts
// from a trim.
#pragma once

#include "trim/harmonic_balance.h"
#include "trim/ipopt_trim.h"
#include "trim/trim_summary.h"

#include <string>

namespace rotorad::trim {

enum class TrimSolver { kHybridAd, kHybridFd, kIpopt };
// hybrid-ad, hybrid-fd, ipopt; std::invalid_argument otherwise
TrimSolver solver_from_name(const std::string& name);
const char* to_string(TrimSolver s);

struct TrimRunOptions {
  TrimSolver solver = TrimSolver::kHybridAd;
  double tolerance = 1e-9;  // max |F| (scaled) for convergence
  int max_iterations = 400; // Ipopt iterations; hybrid: residual evaluations (MINPACK's maxfev)
  IpoptTrimOptions ipopt;   // objective, bounds (its tolerance and iteration limit are set from these)
};

struct TrimRun {
  TrimResult result;
  TrimSummary summary;
  double wall_seconds = 0.0;
  bool converged = false;  // summary.converged: the solver, every tail-rotor solve and max |F|
};

TrimRun run_trim(const HarmonicBalance& hb, const TrimRunOptions& options, const Eigen::VectorXd* V0 = nullptr);

}  // namespace rotorad::trim
