// Powell's hybrid method on the harmonic balance (trim/hybrid_solver.h).
#include "trim/hybrid_solver.h"

#include "ad/jacobian.h"

#include <unsupported/Eigen/NonLinearOptimization>

#include <cmath>
#include <stdexcept>
#include <string>

namespace rotorad::trim {

namespace {

struct HybridFunctor {
  const HarmonicBalance& hb;
  bool use_ad;
  int* residual_calls;
  int* jacobian_calls;
  // The iteration limit: MINPACK's iter is 1 + the accepted steps; once max_steps steps are
  // accepted, the next trial point is refused (UserAsked), so the solver stops where it is.
  const Eigen::Index* iter = nullptr;
  int max_steps = 0;
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    if (iter && *iter - 1 >= max_steps) return -1;
    hb.residual<double>(x, f);
    ++*residual_calls;
    return f.allFinite() ? 0 : -1;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
    ++*jacobian_calls;
    if (use_ad) {
      J = hb.jacobian(x);
    } else {  // the seed's two-point central difference (eq. 225)
      J.resize(hb.equations(), hb.unknowns());
      Eigen::VectorXd xp = x, xm = x, fp, fm;
      for (int j = 0; j < x.size(); ++j) {
        const double h = 1e-6 * (1.0 + std::abs(x(j)));
        xp(j) = x(j) + h;
        xm(j) = x(j) - h;
        hb.residual<double>(xp, fp);
        hb.residual<double>(xm, fm);
        J.col(j) = (fp - fm) / (2.0 * h);
        xp(j) = xm(j) = x(j);
        *residual_calls += 2;
      }
    }
    return J.allFinite() ? 0 : -1;
  }
};

}  // namespace

TrimResult solve_hybrid(const HarmonicBalance& hb, bool use_ad, const TrimLimits& limits, const Eigen::VectorXd* V0) {
  const double tolerance = limits.tolerance;
  const int max_iterations = limits.max_iterations;
  TrimResult r;
  if (hb.unknowns() != hb.equations()) {
    r.message = "the trim selection is not square: " + std::to_string(hb.unknowns()) + " unknowns, " +
                std::to_string(hb.equations()) + " equations";
    return r;
  }
  if (hb.unknowns() == 0) {
    r.message = "the trim selection is empty (no unknowns, no equations)";
    return r;
  }
  if (max_iterations < 0) throw std::invalid_argument("solve_hybrid: max_iterations must be >= 0");
  int residual_calls = 0, jacobian_calls = 0;
  HybridFunctor f{hb, use_ad, &residual_calls, &jacobian_calls};
  Eigen::HybridNonLinearSolver<HybridFunctor> solver(f);
  r.V = V0 ? *V0 : hb.initial_guess();
  if (r.V.size() != hb.unknowns()) {
    r.message =
        "the starting point has " + std::to_string(r.V.size()) + " unknowns, the trim " + std::to_string(hb.unknowns());
    r.V.resize(0);
    return r;
  }
  // hybrj1's settings (unit scaling, xtol, 100 (n + 1) evaluations at most), but through
  // solve() so that they are not reset, with the caller's limit on the accepted steps on top
  // (hybrj1 overwrote maxfev: --max-iterations was ignored).
  const Eigen::Index n = hb.unknowns();
  solver.resetParameters();
  solver.parameters.xtol = 1e-14;
  solver.parameters.maxfev = 100 * (n + 1);
  solver.diag.setConstant(n, 1.0);
  solver.useExternalScaling = true;
  f.iter = &solver.iter;
  f.max_steps = max_iterations;
  solver.solve(r.V);
  const bool limit_reached = solver.iter - 1 >= max_iterations;
  Eigen::VectorXd F;
  hb.residual<double>(r.V, F);
  r.residual_norm = F.allFinite() ? F.cwiseAbs().maxCoeff() : INFINITY;
  r.iterations = static_cast<int>(solver.iter - 1);  // accepted steps
  r.converged = std::isfinite(r.residual_norm) && r.residual_norm <= tolerance;
  r.message = r.converged
                  ? "converged"
                  : "not converged (max |F| = " + std::to_string(r.residual_norm) + ")" +
                        (limit_reached ? ", iteration limit " + std::to_string(max_iterations) + " reached" : "");
  const int chunks = ad::chunk_passes(hb.unknowns());
  // each residual evaluates the model at every trim azimuth; an AD Jacobian once per chunk
  r.model_evaluations = (residual_calls + (use_ad ? jacobian_calls * chunks : 0)) * hb.azimuth_points();
  r.residual_evaluations = residual_calls;
  r.jacobian_evaluations = jacobian_calls;
  return r;
}

}  // namespace rotorad::trim
