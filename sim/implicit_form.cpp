#include "sim/implicit_form.h"

#include "ad/jacobian.h"

#include <stdexcept>

namespace rotorad::sim {

ImplicitForm::ImplicitForm(const Simulator& s) : s_(&s) {
  columns_ = s.state_indices();
  const auto acc = s.acceleration_indices();
  columns_.insert(columns_.end(), acc.begin(), acc.end());
}

Eigen::VectorXd ImplicitForm::consistent_rates(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& du) const {
  Eigen::VectorXd zp;
  s_->derivative(t, z, du, zp);
  return zp;
}

Eigen::VectorXd ImplicitForm::model_input(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& zp,
                                          const Eigen::VectorXd& du) const {
  Eigen::VectorXd X = s_->model_input_zero_acceleration(t, z, du);
  const auto& acc = s_->acceleration_indices();
  const int nq = s_->size() - static_cast<int>(acc.size());
  for (size_t j = 0; j < acc.size(); ++j) X(acc[j]) = zp(nq + static_cast<int>(j));
  return X;
}

void ImplicitForm::residual(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& zp, const Eigen::VectorXd& du,
                            Eigen::VectorXd& F, Eigen::VectorXd* Y_out) const {
  const linear::StateSelection& sel = s_->state_selection();
  const int nq = static_cast<int>(sel.q.size());
  const Eigen::VectorXd X = model_input(t, z, zp, du);
  const Layout& L = s_->model().layout();
  Eigen::VectorXd E(L.size_e()), Y(L.size_y());
  evaluate<double>(s_->model(), Simulator::representation(), X, E, Y);
  F.resize(size());
  for (int i = 0; i < nq; ++i) F(i) = zp(i) - z(nq + sel.q_in_v[i]);
  for (size_t r = 0; r < sel.equations.size(); ++r) F(nq + static_cast<int>(r)) = E(sel.equations[r]);
  if (Y_out) *Y_out = Y;
}

void ImplicitForm::jacobian(double t, double cj, const Eigen::VectorXd& z, const Eigen::VectorXd& zp,
                            const Eigen::VectorXd& du, Eigen::MatrixXd& J) const {
  const linear::StateSelection& sel = s_->state_selection();
  const int n = size(), nq = static_cast<int>(sel.q.size());
  const Eigen::VectorXd X = model_input(t, z, zp, du);
  Eigen::MatrixXd dE, dY;
  ad::jacobian(s_->model(), Simulator::representation(), X, columns_, dE, dY);
  J.setZero(n, n);
  for (int i = 0; i < nq; ++i) {
    J(i, i) = cj;                     // d(q' - v)/dq'
    J(i, nq + sel.q_in_v[i]) -= 1.0;  // d(q' - v)/dv
  }
  const int nacc = n - nq;  // accelerations a (of v) and inflow rates xd (of x): z' entries nq..n-1
  for (size_t r = 0; r < sel.equations.size(); ++r) {
    const int row = nq + static_cast<int>(r), e = sel.equations[r];
    J.row(row) = dE.row(e).head(n);
    J.row(row).tail(nacc) += cj * dE.row(e).tail(nacc);
  }
}

}  // namespace rotorad::sim
