#include "trim/trim_run.h"

#include "core/case_error.h"

#include <chrono>
#include <stdexcept>

namespace rotorad::trim {

TrimRun run_trim(const HarmonicBalance& hb, const TrimRunOptions& o, const Eigen::VectorXd* V0) {
  TrimRun run;
  const auto t0 = std::chrono::steady_clock::now();
  if (o.solver == TrimSolver::kIpopt) {
    IpoptTrimOptions io = o.ipopt;
    io.limits = o.limits;
    run.result = solve_ipopt(hb, io, V0);
  } else {
    if (o.ipopt.objective != TrimObjective::kNone || !o.ipopt.bounds.empty())
      throw OptionError("objective/bound",
                        "objectives and bounds need the solver ipopt (the hybrid method solves square systems)");
    run.result = solve_hybrid(hb, o.solver == TrimSolver::kHybridAd, o.limits, V0);
    // the hybrid method's limit counts residual evaluations (MINPACK's maxfev)
    run.result.iteration_limit = !run.result.converged && run.result.residual_evaluations >= o.limits.max_iterations;
  }
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run = judge_point(hb, std::move(run.result), o.limits.tolerance);
  run.wall_seconds = wall_seconds;
  return run;
}

TrimRun judge_point(const HarmonicBalance& hb, TrimResult result, double tolerance) {
  TrimRun run;
  run.result = std::move(result);
  run.summary = summarize(hb, run.result, tolerance);
  const TrimSummary& s = run.summary;
  if (run.result.V.size() != hb.unknowns())
    run.status = TrimStatus::kNoPoint;
  else if (run.result.converged && s.tail_rotor_converged && s.residual_finite && s.numbers_finite &&
           s.unsatisfied_equations.empty())
    run.status = TrimStatus::kConverged;
  else if (!s.tail_rotor_converged)
    run.status = TrimStatus::kTailRotorNotConverged;  // the cause, first
  else if (!s.residual_finite || !s.numbers_finite)
    run.status = TrimStatus::kNonFinite;
  else if (run.result.iteration_limit)
    run.status = TrimStatus::kIterationLimit;
  else
    run.status = TrimStatus::kNotConverged;
  return run;
}

}  // namespace rotorad::trim
