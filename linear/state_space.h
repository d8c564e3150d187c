// A linear state-space model x' = A x + B u, y = C x + D u with every state, input and output
// named, and its unit and frame recorded (what `rotorad linearize` exports).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rotorad::linear {

struct Signal {
  std::string name;   // e.g. flap_1c, flap_1c_dot, theta_y, R_mx_dot, lambda_0, pitch_1s, u_cg
  std::string unit;   // e.g. rad, rad/s, ft/s, 1 (nondimensional), ft-lb
  std::string frame;  // rotating, nonrotating (multiblade), euler, inertial, body, disk, control
};

struct StateSpace {
  std::string frame;     // rotating or nonrotating rotor coordinates
  double azimuth = 0.0;  // blade-1 azimuth of the operating point, rad (averaged models: NaN)
  std::vector<Signal> states, inputs, outputs;
  Eigen::MatrixXd A, B, C, D;
};

// The derivative of a StateSpace's matrices along one direction (a parameter's total derivative
// along the trim's tangent, analysis/sensitivity.h). The functions that transform models
// (linear/reduced_models.h) carry these along when given them.
struct StateSpaceTangent {
  Eigen::MatrixXd A, B, C, D;
};

// Bilinear forms of a StateSpace's A and C (an eigenvalue's derivative w dA v, carried
// back through the reductions without forming dA): form i is
//   left_A.row(i) A right.col(i) + left_C.row(i) C right.col(i),
// with left_C empty (no rows) where no form has a C part.
struct BilinearForms {
  Eigen::MatrixXcd left_A, left_C, right;
  Eigen::Index size() const { return right.cols(); }
};

// Index of a named state, input or output (-1 when absent).
int index_of(const std::vector<Signal>& signals, const std::string& name);

}  // namespace rotorad::linear
