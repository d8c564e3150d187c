// The linear model's exact derivatives on a Linearizer (linear/linearizer.h): its tangents along
// directions of X and model coefficients by second-order AD, and the bilinear forms w dA v of
// its eigenvalue derivatives without dA. What the parameter sensitivities need
// (linear/trim_linearization.h, analysis/sensitivity.h) and a plain linearization does not.
#pragma once

#include "linear/linearizer.h"
#include "linear/state_space.h"

#include <Eigen/Core>

#include <vector>

namespace rotorad::linear {

// Tangents of X (dX, at most kTangentDirections columns) and the model that carries their
// coefficients (as linearize_with_tangents' `evaluated`).
struct TangentPass {
  const Model* evaluated = nullptr;
  Eigen::MatrixXd dX;
};

// Bilinear forms of A and C (linear/state_space.h) prepared at a Jacobian, for their
// derivatives without dA or dC (an eigenvalue's derivative is w dA v). A's upper rows
// (q' = v) are constant and its lower rows are -M^-1 E_z (eq. 186), C = Y_z + Y_acc A_lower, so
// with d_i the direction of X that moves the states by right_i and the accelerations by
// A_lower right_i, any derivative of the model's Jacobian (dE, dY) moves form i by
//   left_C,i dY d_i - c_i dE d_i,   c_i = (left_A,i,lower + left_C,i Y_acc) M^-1:
// one product of the Jacobian's derivative with one direction per form (its real and imaginary
// parts, `directions`; a part that is zero takes none).
struct FormsAt {
  Eigen::VectorXd X;
  Eigen::MatrixXd directions;                   // size_x x (real directions)
  std::vector<int> re_direction, im_direction;  // per form: its parts' columns, -1 for none
  Eigen::MatrixXcd c_t;                         // the selected equations x forms: c_i^T
  Eigen::MatrixXcd left_C;                      // as the forms'
};

class LinearizerTangents {
 public:
  // `lin` must outlive this object.
  explicit LinearizerTangents(const Linearizer& lin) : lin_(&lin) {}

  // The linear model at X and its exact derivatives along tangents, by second-order AD
  // (ad/second_order.h; at most kTangentDirections): tangent t moves X by dX.col(t) and, where
  // `evaluated` is a seeded copy of this linearizer's model (ad/parameter_seeding.h), coefficient
  // t by 1; `evaluated` is the model itself or such a copy. tangents receives one per column of dX.
  StateSpace linearize_with_tangents(const Eigen::VectorXd& X, const Eigen::MatrixXd& dX, const Model& evaluated,
                                     std::vector<StateSpaceTangent>& tangents) const;

  FormsAt forms_at(const Linearizer::JacobianAt& J, const BilinearForms& forms) const;
  // The forms' derivatives along tangents (dJ by second-order AD, ad::directional_tangents): one
  // evaluation per kSecondOrderChunk directions for each pass, where dA takes one per chunk of
  // the Jacobian's columns. Rows: the forms; columns: the tangents, pass after pass.
  Eigen::MatrixXcd bilinear_tangents(const FormsAt& forms, const std::vector<TangentPass>& passes) const;
  // The same linear function of another model's first-order Jacobian along the directions,
  // left_C,i Y_X d_i - c_i E_X d_i, of `evaluated` at X (a model rebuilt at another value of a
  // parameter, same layout, at its own state for the held trim): differenced over such models it
  // gives the forms' partial derivative in the parameter, from one first-order pass of the
  // directions instead of a linear model.
  Eigen::VectorXcd bilinear_functional(const FormsAt& forms, const Model& evaluated, const Eigen::VectorXd& X) const;

 private:
  const Linearizer* lin_;
};

}  // namespace rotorad::linear
