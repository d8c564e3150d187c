// Time integration from trim as a library operation (seed eq. 217-224): the nonlinear model in
// rotating blade coordinates with nonrotating controls, control inputs as perturbations about
// trim, open loop or closed with the case's blocks (figure 22), with one of four integrators,
// and optionally the linearized model's response to the same inputs.
#pragma once

#include "core/enum_names.h"
#include "analysis/trim.h"
#include "sim/input_signals.h"

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rotorad::analysis {

enum class Integrator {
  kDormandPrince54,  // explicit 5(4), the default
  kVerner65,         // explicit 6(5), the seed's DVERK
  kCvode,            // SUNDIALS CVODE BDF (stiff)
  kIda,              // SUNDIALS IDA BDF on the implicit form E = 0
};

struct SimulateOptions {
  TrimOptions trim;  // trim.rotor_speed_dof also adds the rotor-speed DOF to the integration
  // Inputs about trim (sim/input_signals.h); io/input_spec.h reads them from the command line's
  // grammar, e.g. "collective:step:1in@0.5", "pitch_1s:doublet:0.5deg@1+0.5", "lateral:csv:FILE".
  std::vector<sim::InputSpec> inputs;
  std::optional<double> final_time;  // s; default the case's integration.final_time
  std::optional<double> tolerance;   // TOLINT; default the case's
  std::optional<int> output_points;  // NPTINT; default the case's
  Integrator integrator = Integrator::kDormandPrince54;
  bool linear = false;     // also the linearized (averaged, nonrotating) model's response
  bool open_loop = false;  // ignore the case's blocks
  // Called as the integration advances (t, final time), e.g. for a progress line.
  std::function<void(double t, double final_time)> progress;

  // The checks that need no case, the trim's included (tf > 0, tolint and points within the
  // bounds of core/integration_settings.h): OptionError naming the option. The number of rotor
  // revolutions, which needs the case's rotor speed, is checked by simulate.
  void validate() const;
};

struct BlockSummary {
  std::string role, name;
  int states = 0, inputs = 0, outputs = 0;
};

struct Simulation {
  TrimSolution trim;
  // Rows are output times.
  std::vector<double> t;                   // s (nondimensional cases: 1/Omega)
  std::vector<double> azimuth_deg;         // blade-1 azimuth
  std::vector<std::string> control_names;  // G's controls
  Eigen::MatrixXd control_deltas;          // G's control deltas about trim, rad or case units
  std::vector<std::string> command_names;  // with blocks: the commands
  Eigen::MatrixXd commands;                // with blocks: the command perturbations
  std::vector<std::string> state_names;    // G's integration states, then the blocks' <role>_x<k>
  Eigen::MatrixXd states;
  std::vector<std::string> output_names;  // Y (blade outputs, then fixed outputs)
  Eigen::MatrixXd outputs;
  std::vector<std::string> linear_output_names;  // with linear: the fixed outputs
  Eigen::MatrixXd linear_outputs;                // with linear: trim value + the linear response
  int linear_states = 0;
  double linear_max_real_eigenvalue = 0.0;
  bool closed_loop = false;
  std::vector<BlockSummary> blocks;
  Eigen::VectorXd initial_commands, initial_block_states;  // the blocks' initial conditions
  double initial_conditions_residual = 0.0;
  int initial_conditions_iterations = 0;
  std::vector<std::string> input_descriptions;  // normalised specs
  std::vector<bool> input_is_pilot;
  Integrator integrator = Integrator::kDormandPrince54;
  double final_time = 0.0, tolerance = 0.0;
  int output_points = 0;
  long steps = 0, rejected_steps = 0, model_derivatives = 0;
  double wall_seconds = 0.0;
  bool rotor_speed_dof = false;
  // Controls or blade angles more than 90 deg from trim: the response left the model's range.
  std::vector<std::string> warnings;
};

// Trims, then integrates. TrimNotConverged when the trim does not converge; OptionError for
// inputs or settings that cannot be used; CaseError for a selection that cannot be integrated;
// OperationFailed when the integration fails (step size underflow, a non-finite state).
Simulation simulate(const Case& c, const Model& model, const SimulateOptions& options);

}  // namespace rotorad::analysis

namespace rotorad {

template <>
struct EnumNames<analysis::Integrator> {
  static constexpr const char* option = "integrator";
  static constexpr std::array<EnumName<analysis::Integrator>, 4> names{
      {{analysis::Integrator::kDormandPrince54, "dopri54"},
       {analysis::Integrator::kVerner65, "verner65"},
       {analysis::Integrator::kCvode, "cvode"},
       {analysis::Integrator::kIda, "ida"}}};
  static constexpr std::array<EnumName<analysis::Integrator>, 1> aliases{{{analysis::Integrator::kVerner65, "dverk"}}};
};

}  // namespace rotorad
