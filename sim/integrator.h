// Time integration of a selected subset of the model (the seed's block G) in rotating
// blade coordinates with nonrotating blade controls, from an initial model input X0 (usually a
// trim, trim::HarmonicBalance::state_at).
//
// The model is implicit, E(q'', q', q, x', x, u) = 0, and linear in the accelerations (q'', x').
// With the selection of a case's [integration] table (the same rules as linear::Linearizer):
//   displacement states q: the selected rotor DOF of every blade and the selected fixed DOF;
//   rate states v:         the selected rotor DOF and fixed_rate_dofs;
//   augmented states x:    the selected inflow states;
//   equations:             the selected rotor, fixed and augmented equations (one per rate and
//                          augmented state);
//   inputs u:              the selected blade controls (nonrotating components) and fixed
//                          controls, as deltas about X0's values.
// The state is z = [q, v, x] and z' = [v(q), a, x'] where the accelerations a (and augmented
// rates x') solve  Mbar [a; x'] = -E_sel(a = 0, x' = 0),  Mbar = dE_sel/d[a, x'] the exact AD
// Jacobian (minus the mass matrix of eq. 186) at the current state. Everything not selected
// keeps its X0 value (displacement, rate and acceleration), except the azimuth psi: without the
// rotor-speed DOF (psi not in fixed_rate_dofs) it advances as psi = psi0 + psi0' t; with it, psi'
// is a rate state and psi a displacement state (added automatically).
//
// The time integrators: the explicit Runge-Kutta pairs of sim/runge_kutta.h (TOLINT and NPTINT
// as the seed's), and SUNDIALS's BDF methods (sim/cvode_integrator.h, sim/ida_integrator.h).
#pragma once

#include "core/helicopter.h"
#include "core/selection.h"
#include "core/integration_settings.h"
#include "sim/mass_matrix_compression.h"
#include "sim/runge_kutta.h"
#include "linear/state_selection.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <functional>
#include <string>
#include <vector>

namespace rotorad::sim {

// Accumulated wall time of the parts of z' (seconds) and their counts.
struct SimulatorTimings {
  double ad_jacobian = 0.0;   // AD passes: E at zero acceleration and the mass matrix (see derivative())
  double linear_solve = 0.0;  // LU of Mbar and the solve
  double assembly = 0.0;      // building X from (t, z, u), inputs u(t)
  long evaluations = 0;       // calls of derivative()
};

struct SimulationResult {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> z;  // state at each t
  std::vector<Eigen::VectorXd> u;  // input deltas at each t
  RkStats stats;
  double wall_seconds = 0.0;
};

// How Simulator::derivative takes the mass matrix of `columns` accelerations: `passes` AD passes of
// `width` (8 or 16) directions and `double_evaluations` double evaluations for the last columns,
// the cheaper of the two widths by the measured costs (in double evaluations).
struct MassMatrixPlan {
  int width = 8, passes = 1, double_evaluations = 0;
  double cost = 0.0;
};
MassMatrixPlan mass_matrix_plan(int columns);

class Simulator {
 public:
  // Input deltas about X0's selected controls as a function of time (empty: zero input).
  using Input = std::function<Eigen::VectorXd(double t)>;

  // X0 is in the trim representation (rotating rotor DOF, nonrotating controls). Throws
  // InvalidInput for a selection that is not a state-space model.
  Simulator(const Model& model, const Selection& selection, const Eigen::VectorXd& X0);

  // Rotating rotor DOF and blade outputs, nonrotating blade controls.
  static Representation representation();

  int size() const { return static_cast<int>(sel_.q.size() + sel_.v.size() + sel_.x.size()); }
  int inputs() const { return static_cast<int>(sel_.u.size()); }
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<std::string>& input_names() const { return input_names_; }
  // X indices of the states z and of the inputs.
  std::vector<int> state_indices() const;
  const std::vector<int>& input_indices() const { return sel_.u; }
  const std::vector<int>& equations() const { return sel_.equations; }
  const linear::StateSelection& state_selection() const { return sel_; }
  const Model& model() const { return *model_; }
  // X indices of the solved accelerations (rate states' accelerations, then augmented rates).
  std::vector<int> acceleration_indices() const;

  const Eigen::VectorXd& initial_input() const { return X0_; }
  // z of a model input X (e.g. X0, or a trim state at another azimuth).
  Eigen::VectorXd state_of(const Eigen::VectorXd& X) const;
  Eigen::VectorXd initial_state() const { return state_of(X0_); }
  // The azimuth at time t (the state's psi with the rotor-speed DOF).
  double azimuth(double t, const Eigen::VectorXd& z) const;

  // The model input at (t, z, du) with the selected accelerations set to zero.
  Eigen::VectorXd model_input_zero_acceleration(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& du) const;
  // z' at (t, z, du); optionally the full model input with the solved accelerations and the
  // model outputs Y there (Y is affine in the accelerations like E, so it comes from the same AD
  // pass at no extra model evaluation).
  void derivative(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& du, Eigen::VectorXd& dz,
                  Eigen::VectorXd* X_solved = nullptr, Eigen::VectorXd* Y_solved = nullptr) const;

  // Integrates from t = 0, z = initial_state() to final_time with tolerance TOLINT and
  // output_points equally spaced outputs (including t = 0 and final_time).
  SimulationResult simulate(double final_time, double tolerance, int output_points, const Input& u = {},
                            RkMethod method = RkMethod::kDormandPrince54) const;
  SimulationResult simulate(const IntegrationSettings& settings, const Input& u = {},
                            RkMethod method = RkMethod::kDormandPrince54) const {
    return simulate(settings.final_time, settings.tolerance, settings.output_points, u, method);
  }

  // The mass matrix by symmetric compression (sim/mass_matrix_compression.h): on when the
  // constructor found M symmetric with a pattern whose compression needs cheaper AD passes, and
  // verified the compressed M against the dense one at its probe states. Turning it off (e.g. to
  // compare) takes every acceleration as its own AD direction.
  bool mass_matrix_compressed() const { return compressed_; }
  int mass_matrix_directions() const { return static_cast<int>(directions().size()); }
  // A choice of working method, not of result (z' agrees to round-off either way), so it is
  // const like the work space it selects.
  void use_mass_matrix_compression(bool on) const { compressed_ = on && compression_.colours > 0; }

  // Timings accumulated by derivative(), which also keeps work space: a Simulator is not
  // thread-safe (use one per thread).
  const SimulatorTimings& timings() const { return timings_; }
  void reset_timings() const { timings_ = {}; }

 private:
  const Model* model_;
  Eigen::VectorXd X0_;
  linear::StateSelection sel_;  // the states, inputs and equations of the selection
  std::vector<int> columns_;    // the solved accelerations: sel_.a then sel_.xd
  int psi_in_q_ = -1;           // position of psi in q (rotor-speed DOF), or -1
  std::vector<std::string> state_names_, input_names_;
  mutable SimulatorTimings timings_;
  // the AD directions of derivative(): X indices seeded together (compressed or one per column)
  const std::vector<std::vector<int>>& directions() const { return compressed_ ? compressed_dirs_ : unit_dirs_; }
  void probe_mass_matrix_compression();
  SymmetricCompression compression_;  // colours == 0: not available
  std::vector<std::vector<int>> unit_dirs_, compressed_dirs_;
  mutable bool compressed_ = false;
  struct Buffers {
    Eigen::MatrixXd dE, dE_ad, dY, dY_ad, M;
    Eigen::VectorXd E, Y, E_unit, Y_unit, rhs, acc;
    std::vector<std::vector<int>> ad_groups;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  };
  mutable Buffers buffers_;  // work space of derivative()
};

}  // namespace rotorad::sim
