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
// The time integrator is explicit Runge-Kutta with error control: Dormand-Prince 5(4) with
// Shampine's dense output (default: the output grid does not limit its steps) or Verner's 6(5)
// pair of the seed's DVERK (steps end on the output times, as the seed calls DVERK from output
// to output), with Hairer's step-size control; relative and absolute tolerance TOLINT, outputs at
// NPTINT equally spaced times.
#pragma once

#include "core/enum_names.h"
#include "core/helicopter.h"
#include "core/selection.h"
#include "sim/integration_settings.h"
#include "sim/mass_matrix_compression.h"
#include "linear/state_selection.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <functional>
#include <string>
#include <vector>

namespace rotorad::sim {

// ---------------------------------------------------------------------------------------------
// Explicit Runge-Kutta pairs with error control: Dormand-Prince 5(4) (dense output) and Verner 6(5).

using OdeRhs = std::function<void(double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz)>;

enum class RkMethod {
  // Verner's 8-stage 6(5) pair as in DVERK (Hull, Enright & Jackson 1976, the seed's IMSL
  // routine): 6th-order solution, 5th-order error estimate, steps end on the output times.
  kVerner65,
  // Dormand-Prince 5(4) (FSAL, 6 evaluations per step) with a free 4th-order dense output.
  kDormandPrince54,
};

struct RkOptions {
  RkMethod method = RkMethod::kDormandPrince54;
  double rtol = 1e-3;
  double atol = 1e-3;
  double initial_step = 0.0;  // 0: Hairer's automatic initial step
  double max_step = 0.0;      // 0: unlimited (the output interval does not limit the step)
  long max_steps = 10000000;
};

struct RkStats {
  long steps = 0;           // accepted steps
  long rejected = 0;        // rejected steps
  long rhs_evaluations = 0;
};

struct OdeSolution {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> z;  // at each t
  RkStats stats;
};

// Integrates z' = f(t, z) from (t0, z0) and returns z at the given output times (increasing,
// the first may equal t0), interpolated by the dense output. Throws std::runtime_error when the
// step size underflows, the step limit is reached or the solution is not finite.
// The error test per step is the RMS over components of err_i / (atol + rtol max(|z_i|, |z_i,new|))
// <= 1, as in Hairer's codes.
OdeSolution integrate(const OdeRhs& f, double t0, const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                      const RkOptions& options = {});
OdeSolution dormand_prince(const OdeRhs& f, double t0, const Eigen::VectorXd& z0,
                           const std::vector<double>& output_times, const RkOptions& options = {});
OdeSolution verner65(const OdeRhs& f, double t0, const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                     const RkOptions& options = {});

// An ODE whose inputs are evaluated at their own time t_input: within a segment that ends at an
// input break b, t_input = min(t, b - ulp), so that no stage of the step ending on b sees the
// input after its jump.
using PiecewiseOdeRhs =
    std::function<void(double t, double t_input, const Eigen::VectorXd& z, Eigen::VectorXd& dz)>;
// One integrator run (integrate, cvode_bdf, ...) over a segment with its output times.
using OdeIntegrator = std::function<OdeSolution(const OdeRhs& f, double t0, const Eigen::VectorXd& z0,
                                                const std::vector<double>& output_times)>;

// Integrates from (t0, z0) to the last output time in segments between the input breaks inside
// (t0, tf), restarting the integrator at each break (inputs with steps and kinks: error control
// and dense output assume a smooth right-hand side within a step). Returns the state at the
// output times and the summed statistics.
OdeSolution integrate_piecewise(const OdeIntegrator& integrator, const PiecewiseOdeRhs& f, double t0,
                                const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                                const std::vector<double>& breaks);

// n equally spaced times from t0 to tf (n >= 2; n = 1 gives tf only).
std::vector<double> output_grid(double t0, double tf, int n);

// ---------------------------------------------------------------------------------------------
// The helicopter as an ODE.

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
  // std::invalid_argument for a selection that is not a state-space model.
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
  linear::StateSelection sel_;               // the states, inputs and equations of the selection
  std::vector<int> columns_;                 // the solved accelerations: sel_.a then sel_.xd
  int psi_in_q_ = -1;                        // position of psi in q (rotor-speed DOF), or -1
  std::vector<std::string> state_names_, input_names_;
  mutable SimulatorTimings timings_;
  // the AD directions of derivative(): X indices seeded together (compressed or one per column)
  const std::vector<std::vector<int>>& directions() const { return compressed_ ? compressed_dirs_ : unit_dirs_; }
  void probe_mass_matrix_compression();
  SymmetricCompression compression_;   // colours == 0: not available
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

namespace rotorad {

template <>
struct EnumNames<sim::RkMethod> {
  static constexpr const char* option = "integrator";
  static constexpr std::array<EnumName<sim::RkMethod>, 2> names{{
      {sim::RkMethod::kDormandPrince54, "dopri54"},
      {sim::RkMethod::kVerner65, "verner65"}}};
  static constexpr std::array<EnumName<sim::RkMethod>, 1> aliases{{
      {sim::RkMethod::kVerner65, "dverk"}}};
};

}  // namespace rotorad
