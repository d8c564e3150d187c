// Second derivatives by forward-over-forward AD: the model's Jacobian together with its
// directional derivatives along tangents, exactly, from one evaluation per chunk of columns.
//
// A tangent t moves the model input X by dX.col(t) and, when the model evaluated is a seeded copy
// (ad/parameter_seeding.h) whose coefficient t carries direction t, that coefficient by 1. With
// X(s) = X + s dX and p(s) = p + s the tangent's derivative of the Jacobian is
//   d/ds [d(E, Y)/dX](X(s), p(s)) at s = 0,
// which a sensitivity needs for the total derivative of a linear model along the trim's tangent
// (analysis/sensitivity.h): the second derivatives d2E/dX2 dX and d2E/dXdp. The scalar is
// SecondOrderScalar (core/scalar.h): kSecondOrderChunk Jacobian columns per evaluation, each
// carrying kTangentDirections tangents.
#pragma once

#include "core/helicopter.h"

#include <Eigen/Core>
#include <vector>

namespace rotorad::ad {

// Whether this build has the second-order scalar (a ROTORAD_FEW_SCALARS build, for the
// sanitizers, has not: callers then difference along the tangent).
bool has_second_order();

struct JacobianTangents {
  Eigen::VectorXd E, Y;                     // the values at X
  Eigen::MatrixXd dE, dY;                   // d(E, Y)/dX(columns)
  std::vector<Eigen::MatrixXd> dE_t, dY_t;  // their derivatives along each tangent
};

// At most kTangentDirections tangents (dX: size_x rows, one column per tangent). Throws
// std::invalid_argument for bad sizes, std::logic_error in a build without the scalar.
JacobianTangents jacobian_tangents(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                                   const Eigen::MatrixXd& dX, const std::vector<int>& columns);

// The same along directions of X instead of its columns: dE = d(E, Y)/dX directions (one column
// per direction, size_x rows each) and its derivatives along the tangents, one evaluation per
// kSecondOrderChunk directions. Where only a few products J d are needed (the bilinear forms of
// an eigenvalue's derivative, linear/linearizer.h), this takes fewer evaluations than the columns.
JacobianTangents directional_tangents(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                                      const Eigen::MatrixXd& dX, const Eigen::MatrixXd& directions);

}  // namespace rotorad::ad
