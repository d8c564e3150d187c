#include "ad/derivative_check.h"

#include <chrono>
#include <cmath>

namespace rotorad::ad {

bool DerivativeCheck::agrees() const {
  for (const auto& b : blocks)
    if (!b.agrees()) return false;
  return true;
}

DerivativeCheck check_derivatives(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                                  const std::vector<Block>& blocks, const FiniteDifferenceSteps& fd_steps) {
  using Clock = std::chrono::steady_clock;
  const Layout& L = model.layout();
  const auto names = layout_names(L, rep.rotor_nonrotating, rep.controls_nonrotating, rep.outputs_nonrotating);
  std::vector<std::string> out_names = names.e;
  out_names.insert(out_names.end(), names.y.begin(), names.y.end());
  DerivativeCheck result;
  Eigen::VectorXd E0, Y0;
  evaluate_double(model, rep, X, E0, Y0);
  // Magnitude of each output for the round-off of differences: the largest value of its
  // group (rotor, fixed, inflow equations; blade and fixed outputs), since multiblade sums can
  // be small results of large terms.
  Eigen::VectorXd EY0(E0.size() + Y0.size());
  EY0 << E0, Y0;
  const int group_start[] = {L.r_eq(),           L.f_eq(),           L.x_eq(),
                             L.size_e() + L.w(), L.size_e() + L.y(), L.size_e() + L.size_y()};
  Eigen::VectorXd magnitude(EY0.size());
  for (int g = 0; g < 5; ++g) {
    const int n = group_start[g + 1] - group_start[g];
    if (n <= 0) continue;
    const double m = EY0.segment(group_start[g], n).cwiseAbs().maxCoeff();
    magnitude.segment(group_start[g], n).setConstant(m);
  }
  for (Block b : blocks) {
    const std::vector<int> cols = block_columns(L, b);
    if (cols.empty()) continue;
    BlockCheck bc;
    bc.block = b;
    bc.columns = static_cast<int>(cols.size());
    Eigen::MatrixXd dE, dY, fE, fY, fE2, fY2;
    auto t0 = Clock::now();
    jacobian(model, rep, X, cols, dE, dY);
    auto t1 = Clock::now();
    std::vector<double> h = finite_difference_steps(L, cols, X, fd_steps);
    central_difference(model, rep, X, cols, h, fE, fY);
    auto t2 = Clock::now();
    for (double& s : h) s *= 0.5;
    central_difference(model, rep, X, cols, h, fE2, fY2);
    const std::vector<double>& h_half = h;
    bc.seconds_ad = std::chrono::duration<double>(t1 - t0).count();
    bc.seconds_fd = std::chrono::duration<double>(t2 - t1).count();
    Eigen::MatrixXd J(dE.rows() + dY.rows(), dE.cols()), F(J.rows(), J.cols()), F2(J.rows(), J.cols());
    J << dE, dY;
    F << fE, fY;
    F2 << fE2, fY2;
    for (int i = 0; i < J.rows(); ++i) {
      const double row_scale = J.row(i).cwiseAbs().maxCoeff();
      for (int j = 0; j < J.cols(); ++j) {
        const double err = std::abs(J(i, j) - F2(i, j));
        if (!std::isfinite(J(i, j)) || !std::isfinite(F2(i, j))) {
          ++bc.disagreements;
          continue;
        }
        // Richardson: the error of F2 is about (F - F2) / 3; allow a wide margin, plus the
        // round-off of a difference quotient, eps |output| / h, plus round-off of the row.
        const double roundoff = 100.0 * 2.2e-16 * (magnitude(i) + row_scale * std::abs(X(cols[j])) + 1.0) / h_half[j];
        const double allowed = 10.0 * std::abs(F(i, j) - F2(i, j)) + roundoff + 1e-7 * row_scale;
        const double rel = err / (row_scale + roundoff + 1e-300);
        bc.max_abs_difference = std::max(bc.max_abs_difference, err);
        if (rel > bc.max_rel_difference && row_scale > 0.0) {
          bc.max_rel_difference = rel;
          bc.worst_entry = "d(" + out_names[i] + ")/d(" + names.x[cols[j]] + ")";
        }
        if (err > allowed) ++bc.disagreements;
      }
    }
    result.blocks.push_back(bc);
  }
  return result;
}

}  // namespace rotorad::ad
