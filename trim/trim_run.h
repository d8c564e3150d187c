// One trim with a chosen solver, timed and summarised (trim/trim_summary.h): what
// analysis::trim runs for `rotorad trim`, every sweep point and every operation that starts
// from a trim.
#pragma once

#include "core/enum_names.h"
#include "trim/harmonic_balance.h"
#include "trim/hybrid_solver.h"
#include "trim/ipopt_trim.h"
#include "trim/trim_summary.h"

#include <string>

namespace rotorad::trim {

enum class TrimSolver { kHybridAd, kHybridFd, kIpopt };

struct TrimRunOptions {
  TrimSolver solver = TrimSolver::kHybridAd;
  TrimLimits limits;       // Ipopt: iterations; hybrid: residual evaluations (MINPACK's maxfev) as well
  IpoptTrimOptions ipopt;  // objective, bounds (its limits are set from `limits`)
};

struct TrimRun {
  TrimResult result;
  TrimSummary summary;
  double wall_seconds = 0.0;
  bool converged = false;  // summary.converged: the solver, every tail-rotor solve and max |F|
};

TrimRun run_trim(const HarmonicBalance& hb, const TrimRunOptions& options, const Eigen::VectorXd* V0 = nullptr);

}  // namespace rotorad::trim

namespace rotorad {

template <>
struct EnumNames<trim::TrimSolver> {
  static constexpr const char* option = "solver";
  static constexpr std::array<EnumName<trim::TrimSolver>, 3> names{{{trim::TrimSolver::kHybridAd, "hybrid-ad"},
                                                                    {trim::TrimSolver::kHybridFd, "hybrid-fd"},
                                                                    {trim::TrimSolver::kIpopt, "ipopt"}}};
};

}  // namespace rotorad
