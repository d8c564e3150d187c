// One trim with a chosen solver, timed and summarised: what `rotorad trim` and every point of
// `rotorad sweep` run.
#pragma once

#include "trim/harmonic_balance.h"
#include "trim/ipopt_trim.h"

#include <nlohmann/json.hpp>

namespace rotorad::trim {

enum class TrimSolver { kHybridAd, kHybridFd, kIpopt };
TrimSolver solver_from_name(const std::string& name);  // hybrid-ad, hybrid-fd, ipopt
const char* to_string(TrimSolver s);

struct TrimRunOptions {
  TrimSolver solver = TrimSolver::kHybridAd;
  double tolerance = 1e-9;  // max |F| (scaled) for convergence
  int max_iterations = 400;
  IpoptTrimOptions ipopt;   // objective, bounds (its tolerance is set from `tolerance`)
};

struct TrimRun {
  TrimResult result;
  nlohmann::json report;  // trim_report() plus solver and wall_seconds
  double wall_seconds = 0.0;
  bool converged = false;
};

TrimRun run_trim(const HarmonicBalance& hb, const TrimRunOptions& options, const Eigen::VectorXd* V0 = nullptr);

}  // namespace rotorad::trim
