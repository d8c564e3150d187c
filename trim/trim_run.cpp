#include "trim/trim_run.h"

#include <chrono>
#include <stdexcept>

namespace rotorad::trim {

TrimSolver solver_from_name(const std::string& name) {
  if (name == "hybrid-ad") return TrimSolver::kHybridAd;
  if (name == "hybrid-fd") return TrimSolver::kHybridFd;
  if (name == "ipopt") return TrimSolver::kIpopt;
  throw std::invalid_argument("unknown solver " + name + "; expected hybrid-ad, hybrid-fd or ipopt");
}

const char* to_string(TrimSolver s) {
  switch (s) {
    case TrimSolver::kHybridAd: return "hybrid-ad";
    case TrimSolver::kHybridFd: return "hybrid-fd";
    case TrimSolver::kIpopt: return "ipopt";
  }
  return "hybrid-ad";
}

TrimRun run_trim(const HarmonicBalance& hb, const TrimRunOptions& o, const Eigen::VectorXd* V0) {
  TrimRun run;
  const auto t0 = std::chrono::steady_clock::now();
  if (o.solver == TrimSolver::kIpopt) {
    IpoptTrimOptions io = o.ipopt;
    io.tolerance = o.tolerance;
    io.max_iterations = o.max_iterations;  // what was asked, not capped by IpoptTrimOptions' default
    run.result = solve_ipopt(hb, io, V0);
  } else {
    if (o.ipopt.objective != TrimObjective::kNone || !o.ipopt.bounds.empty())
      throw std::invalid_argument("objectives and bounds need --solver ipopt (the hybrid method solves square systems)");
    run.result = solve_hybrid(hb, o.solver == TrimSolver::kHybridAd, o.tolerance, o.max_iterations, V0);
    // the hybrid method's limit counts residual evaluations (MINPACK's maxfev)
    run.result.iteration_limit = !run.result.converged && run.result.residual_evaluations >= o.max_iterations;
  }
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.summary = summarize(hb, run.result, o.tolerance);
  run.converged = run.summary.converged;
  return run;
}

}  // namespace rotorad::trim
