// Trim by harmonic balance (seed eq. 210-216): the rotor-blade variables of one blade are
// Fourier series with nhTRM harmonics, all blades identical and shifted in azimuth; the
// residuals are the Fourier coefficients of that blade's equations sampled at MPTTRM azimuths,
// plus the one-revolution averages of the selected fixed and augmented equations.
//
// Unknowns V (eq. 211), in this order: the selected fixed DOF, fixed DOF rates, augmented
// states, blade controls (nonrotating components of the selected types) and fixed controls,
// then the Fourier coefficients (a_0, a_1c, a_1s, a_2c, ...) of each selected rotor DOF type.
// Residuals F (eq. 214), scaled to comparable sizes: the blade equations' coefficients per
// rotor DOF type, then the averaged fixed equations and augmented equations. Everything not
// adjusted keeps its value from the base state (e.g. a set climb rate). A prescribed side-slip
// angle (FlightCondition::sideslip) adds theta_z to the unknowns (unless selected already) and
// the equation v_F / |V_F| - sin(beta) = 0 at the end.
#pragma once

#include "core/helicopter.h"
#include "core/trim_settings.h"
#include "trim/flight_condition.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rotorad::trim {

// The index in X (trim representation: rotating rotor DOF, nonrotating controls) of a fixed DOF,
// rate, augmented state or control by its name (theta_y, R_mx_dot, lambda_0, pitch_1s, theta_0TR,
// ...), or -1. Rotor DOF names are not searched.
int input_index(const Layout& layout, const std::string& name);

// A contiguous block of equations, for per-group residual norms.
struct EquationGroup {
  std::string name;  // flap, lag, torsion, forces, moments, inflow, sideslip
  int first = 0;
  int count = 0;
};

class HarmonicBalance {
 public:
  // Throws InvalidInput for a selection it cannot solve: no unknowns or no equations,
  // augmented states without Pitt/Peters inflow, too few azimuth points.
  HarmonicBalance(const Model& model, const TrimSettings& settings, const FlightCondition& flight);

  int unknowns() const { return static_cast<int>(unknown_names_.size()); }
  int equations() const { return static_cast<int>(equation_names_.size()); }
  const std::vector<std::string>& unknown_names() const { return unknown_names_; }
  const std::vector<std::string>& equation_names() const { return equation_names_; }
  const std::vector<EquationGroup>& equation_groups() const { return groups_; }
  // X index that unknown i sets, or -1 for a Fourier coefficient.
  int unknown_x_index(int i) const { return i < static_cast<int>(fixed_x_.size()) ? fixed_x_[i] : -1; }
  const Model& model() const { return *model_; }
  const TrimSettings& settings() const { return settings_; }
  const FlightCondition& flight() const { return flight_; }
  int azimuth_points() const { return settings_.azimuth_points; }

  // Sets the value of a model input the trim does not adjust (e.g. the blade collective when only
  // the rotor is trimmed, a stabilator incidence, a fixed roll angle). Throws
  // InvalidInput for an adjusted unknown, a rotor DOF or the azimuth.
  void hold(int x_index, double value);
  // Surfaces whose incidence follows their schedule (tail.surfaces[i].schedule) in this trim: those
  // with a schedule whose i_TS is neither adjusted nor held. X indices of their i_TS inputs.
  std::vector<int> scheduled_inputs() const;

  // The base state (flight condition applied) and the initial guess taken from it.
  const Eigen::VectorXd& base_state() const { return base_; }
  Eigen::VectorXd initial_guess() const;

  // F(V), scaled; T is double or an AD type. Optionally the revolution averages of the
  // main-rotor shaft torque (eq. 134) and of the tail-rotor torque, for power objectives and
  // reports.
  template <typename T>
  void residual(const VectorX<T>& V, VectorX<T>& F, T* mean_shaft_torque = nullptr,
                T* mean_tail_rotor_torque = nullptr) const;
  // The model input X (rotating rotor DOF, nonrotating controls) at blade-1 azimuth psi.
  Eigen::VectorXd state_at(const Eigen::VectorXd& V, double psi) const;
  // Its derivatives along the columns of dV (at most kTangentDirections), exactly: one column of
  // X's derivative per column of dV.
  Eigen::MatrixXd state_tangents_at(const Eigen::VectorXd& V, const Eigen::MatrixXd& dV, double psi) const;
  // dF/dV exactly, by AD in fixed-size chunks.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& V) const;
  // The representation the trim evaluates the model in (rotating DOF, nonrotating controls).
  static Representation representation();

 private:
  const Model* model_;
  TrimSettings settings_;
  FlightCondition flight_;
  Eigen::VectorXd base_;
  std::vector<int> fixed_x_;         // X indices of the adjusted non-rotor inputs, in V order
  std::vector<int> rotor_types_;     // selected rotor DOF types
  std::vector<int> equation_fixed_;  // selected fixed equations (E indices)
  std::vector<int> equation_augmented_;
  std::vector<double> scale_rotor_, scale_fixed_, scale_augmented_;
  bool sideslip_equation_ = false;
  // surfaces flying their incidence schedule: i_TS = schedule(u, position) - a_y, with the input's
  // position (fraction of travel) = (row . (c - bias)) / travel from the mixer's controls c
  struct ScheduledSurface {
    int x_index = -1;  // i_TS of the surface
    int surface = 0;
    double incidence = 0.0;  // a_y
    Eigen::RowVectorXd row;  // the input's row of the mixer's inverse gain
    double bias_term = 0.0;  // row . bias
    double travel = 1.0;
    std::vector<int> control_x;  // X indices of the mixer's controls
  };
  std::vector<ScheduledSurface> scheduled_;
  template <typename T>
  void apply_schedules(VectorX<T>& X) const;
  // The model input at blade-1 azimuth psi from the unknowns V (state_at; in T for its tangents).
  template <typename T>
  VectorX<T> state_in(const VectorX<T>& V, double psi) const;
  std::vector<std::string> unknown_names_, equation_names_;
  std::vector<EquationGroup> groups_;
};

struct TrimResult {
  bool converged = false;
  Eigen::VectorXd V;
  double residual_norm = 0.0;  // max |F| (scaled)
  int iterations = 0;
  int model_evaluations = 0;     // model evaluations (an AD chunk counts as one)
  int residual_evaluations = 0;  // calls of F(V)
  int jacobian_evaluations = 0;  // calls of dF/dV
  std::string message;
  bool iteration_limit = false;  // stopped at the iteration (hybrid: evaluation) limit
  std::string solver_status;     // Ipopt's return status in words; empty for the hybrid method
};

// max |F_i| over each equation group.
std::vector<std::pair<std::string, double>> group_residual_norms(const HarmonicBalance& hb, const Eigen::VectorXd& F);

}  // namespace rotorad::trim
