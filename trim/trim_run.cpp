#include "trim/trim_run.h"

#include "trim/trim_report.h"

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
    io.max_iterations = std::min(o.max_iterations, io.max_iterations);
    run.result = solve_ipopt(hb, io, V0);
  } else {
    if (o.ipopt.objective != TrimObjective::kNone || !o.ipopt.bounds.empty())
      throw std::invalid_argument("objectives and bounds need --solver ipopt (the hybrid method solves square systems)");
    run.result = solve_hybrid(hb, o.solver == TrimSolver::kHybridAd, o.tolerance, o.max_iterations, V0);
  }
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.report = trim_report(hb, run.result, o.tolerance);
  run.report["solver"] = to_string(o.solver);
  run.report["wall_seconds"] = run.wall_seconds;
  run.converged = run.report["converged"].get<bool>();
  return run;
}

}  // namespace rotorad::trim
