// Linearization of a selected subset of the model about an operating point (seed eq. 225-226),
// with exact AD derivatives or the seed's central differences, in rotating or nonrotating
// (multiblade) rotor coordinates.
//
// The model is implicit and second order, E(q'', q', q, x', x, u) = 0 (eq. 200-209). With the
// selection of a case's [linearization] table:
//   displacement states q: the selected rotor DOF (every blade or multiblade component) and the
//                          selected fixed DOF (fixed_dofs);
//   rate states v:         the selected rotor DOF and fixed_rate_dofs (a fixed DOF may have only
//                          its rate as a state, e.g. the velocity R_mx' without the position);
//   augmented states x:    the selected inflow states;
//   inputs u:              the selected blade controls (nonrotating components) and fixed controls;
//   equations:             the selected rotor, fixed and augmented equations, one per rate state
//                          and augmented state.
// Linearizing E gives  M_a dv' + M_x dx' = -(E_q dq + E_v dv + E_x dx + E_u du),  with M_a, M_x
// the Jacobians with respect to the accelerations and augmented rates (the mass matrix, eq. 186),
// so that with z = [q, v, x]:
//   A = [ S   ;  -Mbar^-1 [E_q E_v E_x] ],   B = [ 0 ; -Mbar^-1 E_u ],   Mbar = [M_a M_x],
// where S picks each displacement's rate (q' = v). The outputs Y (blade outputs, fuselage
// accelerometers, c.g. velocity, body rates) depend on the states, inputs and accelerations:
//   C = Y_z + Y_acc A_lower,  D = Y_u + Y_acc B_lower.
// In nonrotating coordinates the multiblade transform is part of the model evaluation (eq.
// 194-199), so A includes its Omega-dependent terms exactly.
#pragma once

#include "core/enum_names.h"
#include "core/helicopter.h"
#include "core/selection.h"
#include "linear/state_selection.h"
#include "linear/state_space.h"

#include <Eigen/LU>

#include <vector>

namespace rotorad::linear {

enum class Frame { kRotating, kNonrotating };
enum class Derivatives { kAD, kCentralDifference };

class Linearizer {
 public:
  // Throws InvalidInput when the selection does not define a state-space model (a
  // displacement without its rate, equations not matching the rate and augmented states).
  Linearizer(const Model& model, const Selection& selection, Frame frame);

  Frame frame() const { return frame_; }
  // The representation the model is evaluated in: rotor DOF and blade outputs in the frame,
  // blade controls always nonrotating.
  Representation representation() const;
  const std::vector<Signal>& states() const { return states_; }
  const std::vector<Signal>& inputs() const { return inputs_; }
  const std::vector<Signal>& outputs() const { return outputs_; }
  // X indices of the inputs (the order of inputs()).
  const std::vector<int>& input_indices() const { return sel_.u; }

  // The model input in this linearizer's representation from one in the trim representation
  // (rotating rotor DOF with rates and accelerations, nonrotating controls).
  Eigen::VectorXd from_rotating(const Eigen::VectorXd& X_rotating) const;
  // Its derivative at X_rotating along dX_rotating: the same linear map of the rotor DOF, for a
  // tangent that holds the azimuth, the rotor speed and its rate (std::invalid_argument otherwise).
  Eigen::VectorXd from_rotating_tangent(const Eigen::VectorXd& X_rotating, const Eigen::VectorXd& dX_rotating) const;

  // The linear model at X (this linearizer's representation). The central-difference step is
  // relative: h = step (1 + |x|).
  StateSpace linearize(const Eigen::VectorXd& X, Derivatives d = Derivatives::kAD, double step = 1e-5) const;
  // The exact first-order Jacobian at X in the columns a linearization differentiates, and the
  // linear model from it (linearize(X) is linear_model(jacobian_at(X))). The linear model's
  // tangents and the bilinear forms of its eigenvalue derivatives: linear/linearizer_tangents.h.
  struct JacobianAt {
    Eigen::VectorXd X;
    Eigen::MatrixXd dE, dY;
  };
  JacobianAt jacobian_at(const Eigen::VectorXd& X) const;
  StateSpace linear_model(const JacobianAt& J) const;

  // The state vector z = [q, v, x] of an input X (for comparisons with simulations).
  Eigen::VectorXd state_of(const Eigen::VectorXd& X) const;

 private:
  friend class LinearizerTangents;  // linear/linearizer_tangents.h: the tangents and forms on this model
  // OperationFailed naming a Jacobian's first entry that is not finite (its equation or output and
  // the input).
  void require_finite(const JacobianAt& J) const;
  // The columns of X a linearization differentiates: q, v, x, u, then the accelerations a, x'.
  std::vector<int> columns() const;
  // Whether `other` has this model's inputs, equations and outputs (a seeded or rebuilt copy).
  bool same_layout(const Model& other) const;
  // The selected equations' rows of a Jacobian (columns as columns()): the state, input and
  // acceleration blocks.
  struct Blocks {
    Eigen::MatrixXd Ez, Eu, Macc;
  };
  Blocks split(const Eigen::MatrixXd& J) const;
  // The factorised mass matrix M = Macc; SingularMassMatrix (check_mass_matrix) where it is singular.
  Eigen::FullPivLU<Eigen::MatrixXd> factor_mass(const Eigen::MatrixXd& Macc) const;
  // A, B, C, D from the Jacobian at X (and their tangents from the Jacobian's, when given).
  StateSpace assemble(const Eigen::VectorXd& X, const std::vector<int>& columns, const Eigen::MatrixXd& dE,
                      const Eigen::MatrixXd& dY, const std::vector<Eigen::MatrixXd>* dE_t,
                      const std::vector<Eigen::MatrixXd>* dY_t, std::vector<StateSpaceTangent>* tangents) const;
  // The nonrotating form of `input` with the multiblade transform at X_rotating's azimuth and
  // rotor speed (input = X_rotating: from_rotating; a tangent: its derivative).
  Eigen::VectorXd nonrotating_map(const Eigen::VectorXd& X_rotating, const Eigen::VectorXd& input) const;

  const Model* model_;
  Frame frame_;
  StateSelection sel_;
  std::vector<Signal> states_, inputs_, outputs_;
};

}  // namespace rotorad::linear

namespace rotorad {

template <>
struct EnumNames<linear::Frame> {
  static constexpr const char* option = "frame";
  static constexpr std::array<EnumName<linear::Frame>, 2> names{
      {{linear::Frame::kNonrotating, "nonrotating"}, {linear::Frame::kRotating, "rotating"}}};
};

template <>
struct EnumNames<linear::Derivatives> {
  static constexpr const char* option = "derivatives";
  static constexpr std::array<EnumName<linear::Derivatives>, 2> names{
      {{linear::Derivatives::kAD, "ad"}, {linear::Derivatives::kCentralDifference, "fd"}}};
};

}  // namespace rotorad
