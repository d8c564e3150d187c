// The integration structure of the seed's figure 22: the helicopter G between a precompensator
// P, an actuator/mixer A, a sensor S and a feedback C,
//
//   r --> P --y_P--> (+) --u_A--> A --u_G--> G --y_G--> S --y_S--> C --y_C--+
//                     ^                                                    |
//                     +----------------------------------------------------+
//
// with u_A = y_P + y_C (the sign of the feedback is C's: a negative gain for negative feedback).
// Signals are joined by name:
//   G controls u_G   the simulation's selected controls (pitch_0, pitch_1s, ..., theta_0TR, torque),
//                    absolute values (rad, case units); A drives some or all of them, the others
//                    stay at trim;
//   G signals y_G    the model outputs Y (a_x, q, u_cg, blade outputs, ...) and the states of G
//                    (theta_y, R_mx_dot, ...): S reads any of them;
//   A inputs         named channels (the default: the names of the controls A drives) that P and
//                    C outputs are summed into by name;
//   S outputs        named (the default S_1, S_2, ...), read by C by name;
//   P inputs r       the commands: the names --input addresses (the default: A's input names).
// Defaults (seed): P and A identity feed-through, S and C zero (the open-loop helicopter).
//
// Initial conditions (figure 23): with G at its trim (x_G0, u_G0, y_G0) and every block state
// rate zero, solve for the block states and the commands u_P0 such that A's outputs equal u_G0.
// That needs as many commands as controls driven by A. The solve is Newton's method with step
// halving and the exact AD Jacobian of the blocks. Integration (figure 24): y_S = h_S(x_S)
// first (S has no feed-through), then C, P, A, G and S's state rates.
//
// The closed-loop linear model combines G's linear model (any frame) with the blocks linearized
// exactly at their initial conditions into one state-space model from the command perturbations
// dr to G's outputs and the controls.
#pragma once

#include "core/integration_settings.h"
#include "linear/state_space.h"
#include "sim/blocks.h"
#include "sim/implicit_form.h"
#include "sim/integrator.h"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotorad::sim {

// One block and the names of its input and output signals (empty: the role's default).
struct BlockSlot {
  std::shared_ptr<const Block> block;  // null: the role's default (P, A identity; S, C zero)
  std::vector<std::string> inputs, outputs;
};

struct BlockDiagram {
  BlockSlot P, A, S, C;
  bool open_loop() const { return !P.block && !A.block && !S.block && !C.block; }
};

// The diagram of a case's [[blocks]] (linear blocks; roles without a block take the default).
// Throws InvalidInput naming the block's key.
BlockDiagram block_diagram(const std::vector<BlockParameters>& blocks);

// The names of G's signals the blocks connect to.
struct PlantSignals {
  std::vector<std::string> controls;  // G's inputs
  std::vector<std::string> outputs;   // G's outputs Y
  std::vector<std::string> states;    // G's states
};

// A diagram resolved against a plant: every block present (defaults filled in), every name
// turned into an index. Throws InvalidInput naming the block and the signal.
class BlockWiring {
 public:
  BlockWiring(const BlockDiagram& diagram, const PlantSignals& plant);

  const Block& block(BlockRole r) const { return *blocks_[static_cast<int>(r)]; }
  int states() const;
  // Offsets of each block's states in the blocks' state vector [x_P, x_A, x_S, x_C].
  int offset(BlockRole r) const { return offsets_[static_cast<int>(r)]; }
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<std::string>& command_names() const { return command_names_; }
  const std::vector<std::string>& sensor_output_names() const { return sensor_output_names_; }
  // u_A index of each P output and each C output
  const std::vector<int>& precompensator_to_actuator() const { return p_to_a_; }
  const std::vector<int>& feedback_to_actuator() const { return c_to_a_; }
  // S output index of each C input
  const std::vector<int>& sensor_to_feedback() const { return s_to_c_; }
  // G control index of each A output
  const std::vector<int>& actuator_to_plant() const { return a_to_g_; }
  // Each S input: a G output (index into Y) or a G state (index into z)
  struct PlantSignal {
    bool state = false;
    int index = -1;
    std::string name;
  };
  const std::vector<PlantSignal>& plant_to_sensor() const { return g_to_s_; }
  int actuator_inputs() const { return block(BlockRole::kActuator).inputs(); }

  // The blocks' rates and G's absolute controls (driven ones) from the block states, the
  // commands u_P and G's sensed signals u_S, following figure 24. Templated for the AD Newton solve.
  template <class T>
  void evaluate(const VectorX<T>& x_blocks, const VectorX<T>& u_P, const VectorX<T>& u_S, VectorX<T>& x_blocks_dot,
                VectorX<T>& u_G_driven) const;
  // S's outputs from its states alone.
  Eigen::VectorXd sensor_outputs(const Eigen::VectorXd& x_blocks) const;

 private:
  std::array<std::shared_ptr<const Block>, 4> blocks_;
  std::array<int, 4> offsets_{};
  std::vector<std::string> state_names_, command_names_, sensor_output_names_;
  std::vector<int> p_to_a_, c_to_a_, s_to_c_, a_to_g_;
  std::vector<PlantSignal> g_to_s_;
};

// The initial conditions of figure 23.
struct BlockInitialConditions {
  Eigen::VectorXd x_blocks;  // [x_P, x_A, x_S, x_C]
  Eigen::VectorXd u_P;       // the commands
  Eigen::VectorXd u_S;       // G's sensed signals at trim
  Eigen::VectorXd u_G;       // G's controls at trim (all of them, absolute)
  double residual_norm = 0.0;
  int iterations = 0;
};

// Throws std::runtime_error when the Newton solve does not converge (with its residual), and
// std::invalid_argument when the number of commands differs from the number of driven controls.
BlockInitialConditions block_initial_conditions(const BlockWiring& w, const Eigen::VectorXd& u_G0,
                                                const Eigen::VectorXd& u_S0, double tolerance = 1e-12);

// The closed-loop system w = [z_G, x_blocks] for time integration, about G's initial state.
class ClosedLoopSimulator {
 public:
  // Commands as perturbations dr about u_P0 as a function of time (empty: zero).
  using Command = std::function<Eigen::VectorXd(double t)>;

  // G's outputs are the model outputs Y; G's controls are the simulator's inputs.
  ClosedLoopSimulator(const Simulator& G, const BlockDiagram& diagram, const std::vector<std::string>& output_names);

  const Simulator& plant() const { return *G_; }
  const BlockWiring& wiring() const { return wiring_; }
  const BlockInitialConditions& initial_conditions() const { return ic_; }
  int size() const { return G_->size() + wiring_.states(); }
  std::vector<std::string> state_names() const;
  Eigen::VectorXd initial_state() const;

  // w' at (t, w, dr); optionally G's control deltas about trim and G's outputs Y.
  void derivative(double t, const Eigen::VectorXd& w, const Eigen::VectorXd& dr, Eigen::VectorXd& dw,
                  Eigen::VectorXd* du_G = nullptr, Eigen::VectorXd* Y = nullptr) const;
  // The implicit form for IDA: G's residual (implicit, built on this plant) with the controls from
  // the blocks, then x_blocks' - f_blocks. (IDA then forms its iteration matrix by differences.)
  void residual(const ImplicitForm& implicit, double t, const Eigen::VectorXd& w, const Eigen::VectorXd& wp,
                const Eigen::VectorXd& dr, Eigen::VectorXd& F) const;

 private:
  // The blocks ahead of G (figure 24): every block's rates but S's, and G's control deltas.
  void blocks_ahead_of_plant(const Eigen::VectorXd& x, const Eigen::VectorXd& dr, Eigen::VectorXd& x_dot,
                             Eigen::VectorXd& du_G) const;
  // S's rates from G's states and outputs, into x_dot.
  void sensor_rates(const Eigen::VectorXd& x, const Eigen::VectorXd& z, const Eigen::VectorXd& Y,
                    Eigen::VectorXd& x_dot) const;
  const Simulator* G_;
  BlockWiring wiring_;
  BlockInitialConditions ic_;
};

// The signals S reads (wiring.plant_to_sensor()) from G's states z and outputs Y.
Eigen::VectorXd sensed_signals(const BlockWiring& w, const Eigen::VectorXd& z, const Eigen::VectorXd& Y);

// PlantSignals of a simulator: its inputs, the model outputs Y, its states.
PlantSignals plant_signals(const Simulator& G, const std::vector<std::string>& output_names);
// PlantSignals of a linear model: its inputs, outputs and states.
PlantSignals plant_signals(const linear::StateSpace& G);

// The closed-loop linear model: states [G's, x_blocks], inputs the command perturbations dr,
// outputs G's outputs followed by the driven controls. The blocks are linearized exactly at ic.
// G's inputs must be named as the simulation's controls (the wiring's plant).
linear::StateSpace closed_loop_model(const linear::StateSpace& G, const BlockWiring& w,
                                     const BlockInitialConditions& ic);

}  // namespace rotorad::sim
