// The helicopter (block G) in the implicit form F(t, z, z') = 0 for sim::ida_bdf, over the same
// state z = [q, v, x] as sim::Simulator:
//   F = [ q' - v(q) ;  E_sel(q, v, x, a = v', x' ; u) ]
// (the rate of each displacement, then the selected equations with the accelerations and
// inflow rates taken from z'). No mass matrix is formed per evaluation: one double model
// evaluation per residual, and the iteration matrix dF/dz + cj dF/dz' exactly by AD (the
// Jacobian of E with respect to the states and to the accelerations, as the linearizer's).
#pragma once

#include "sim/integrator.h"

namespace rotorad::sim {

class ImplicitForm {
 public:
  explicit ImplicitForm(const Simulator& s);
  int size() const { return s_->size(); }
  // z' consistent with z at t (from the simulator's explicit form).
  Eigen::VectorXd consistent_rates(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& du) const;
  // Optionally the model outputs Y at (z, z') too (for a closed loop's sensors).
  void residual(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& zp, const Eigen::VectorXd& du,
                Eigen::VectorXd& F, Eigen::VectorXd* Y = nullptr) const;
  void jacobian(double t, double cj, const Eigen::VectorXd& z, const Eigen::VectorXd& zp, const Eigen::VectorXd& du,
                Eigen::MatrixXd& J) const;

 private:
  Eigen::VectorXd model_input(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& zp,
                              const Eigen::VectorXd& du) const;
  const Simulator* s_;
  std::vector<int> columns_;  // X indices of z (q, v, x) then of the accelerations (a, xd)
};

}  // namespace rotorad::sim
