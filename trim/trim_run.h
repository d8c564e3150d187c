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

// The verdict on a trim: converged only when the solver says so, every tail-rotor solve over the
// revolution converged and max |F| <= tolerance; otherwise the first cause of these.
enum class TrimStatus {
  kConverged,
  kIterationLimit,         // the solver stopped at its limit (Ipopt: iterations; hybrid: evaluations)
  kNotConverged,           // the solver stopped elsewhere (no progress, Ipopt's other statuses)
  kTailRotorNotConverged,  // a tail-rotor solve over the revolution did not converge (loads not valid)
  kNonFinite,              // the residual, or a reported number, is not finite at the solver's point
  kNoPoint,                // the solver could not start (summary.message says why)
};

// The outcome of a trim, the one place its verdict is kept: the solver's point and counts
// (result), what the point means (summary: controls, attitude, power, residual norms) and the
// status. analysis::TrimSolution is this with the operation's context.
struct TrimRun {
  TrimStatus status = TrimStatus::kNoPoint;
  bool converged() const { return status == TrimStatus::kConverged; }
  TrimResult result;
  TrimSummary summary;
  double wall_seconds = 0.0;
};

TrimRun run_trim(const HarmonicBalance& hb, const TrimRunOptions& options, const Eigen::VectorXd* V0 = nullptr);

// A solver's point judged: its summary at `tolerance` and its status (what run_trim does after the
// solve; for a point from elsewhere, such as the initial guess).
TrimRun judge_point(const HarmonicBalance& hb, TrimResult result, double tolerance);

}  // namespace rotorad::trim

namespace rotorad {

template <>
struct EnumNames<trim::TrimSolver> {
  static constexpr const char* option = "solver";
  static constexpr std::array<EnumName<trim::TrimSolver>, 3> names{{{trim::TrimSolver::kHybridAd, "hybrid-ad"},
                                                                    {trim::TrimSolver::kHybridFd, "hybrid-fd"},
                                                                    {trim::TrimSolver::kIpopt, "ipopt"}}};
};

// The status as reports print it (never read back as an option).
template <>
struct EnumNames<trim::TrimStatus> {
  static constexpr const char* option = "status";
  static constexpr std::array<EnumName<trim::TrimStatus>, 6> names{
      {{trim::TrimStatus::kConverged, "converged"},
       {trim::TrimStatus::kIterationLimit, "iteration limit"},
       {trim::TrimStatus::kNotConverged, "not converged"},
       {trim::TrimStatus::kTailRotorNotConverged, "tail rotor not converged"},
       {trim::TrimStatus::kNonFinite, "not finite"},
       {trim::TrimStatus::kNoPoint, "no point"}}};
};

}  // namespace rotorad
