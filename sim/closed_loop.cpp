#include "sim/closed_loop.h"
#include "core/case_error.h"

#include <fmt/core.h>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace rotorad::sim {

namespace {

constexpr std::array<BlockRole, 4> kRoles{BlockRole::kPrecompensator, BlockRole::kActuator, BlockRole::kSensor,
                                          BlockRole::kFeedback};
constexpr std::array<const char*, 4> kRoleWords{"precompensator P", "actuator A", "sensor S", "feedback C"};

int role_index(BlockRole r) { return static_cast<int>(r); }

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "(none)" : s;
}

int find_name(const std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// Indices of `wanted` in `known`, or all of `known` in order when `wanted` is empty and the
// count fits. `what` names the list in messages.
std::vector<int> resolve(const std::vector<std::string>& wanted, const std::vector<std::string>& known, int count,
                         const std::string& who, const std::string& what) {
  std::vector<int> out;
  if (wanted.empty()) {
    if (count != static_cast<int>(known.size()))
      throw InvalidInput(
          fmt::format("{} has {} {}, and there are {} ({}): name them", who, count, what, known.size(), join(known)));
    for (int i = 0; i < count; ++i) out.push_back(i);
    return out;
  }
  if (static_cast<int>(wanted.size()) != count)
    throw InvalidInput(fmt::format("{} names {} {}, its matrices have {}", who, wanted.size(), what, count));
  for (const auto& n : wanted) {
    const int i = find_name(known, n);
    if (i < 0) throw InvalidInput(fmt::format("{}: unknown signal \"{}\"; expected one of {}", who, n, join(known)));
    if (std::find(out.begin(), out.end(), i) != out.end())
      throw InvalidInput(fmt::format("{}: signal \"{}\" named twice", who, n));
    out.push_back(i);
  }
  return out;
}

// The input names of P or A: the slot's own (checked against the block's input count and for
// repeats) or, when none are given, the names of the signals its outputs drive (the block must
// then have as many inputs as outputs).
std::vector<std::string> input_names(const BlockSlot& s, int n_in, const std::vector<std::string>& driven,
                                     const std::string& who, const char* what, const char* hint) {
  if (s.inputs.empty()) {
    if (n_in != static_cast<int>(driven.size()))
      throw InvalidInput(
          fmt::format("{} has {} inputs and {} outputs: name its inputs{}", who, n_in, driven.size(), hint));
    return driven;
  }
  if (static_cast<int>(s.inputs.size()) != n_in)
    throw InvalidInput(fmt::format("{} names {} inputs, its matrices have {}", who, s.inputs.size(), n_in));
  for (const auto& n : s.inputs)
    if (std::count(s.inputs.begin(), s.inputs.end(), n) > 1)
      throw InvalidInput(fmt::format("{}: {} \"{}\" named twice", who, what, n));
  return s.inputs;
}

template <class T>
VectorX<T> segment(const VectorX<T>& v, int offset, int n) {
  return v.segment(offset, n);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

BlockDiagram block_diagram(const std::vector<BlockParameters>& blocks) {
  BlockDiagram d;
  for (const auto& p : blocks) {
    BlockSlot* slot = nullptr;
    switch (from_name<BlockRole>(p.role)) {
      case BlockRole::kPrecompensator: slot = &d.P; break;
      case BlockRole::kActuator: slot = &d.A; break;
      case BlockRole::kSensor: slot = &d.S; break;
      case BlockRole::kFeedback: slot = &d.C; break;
    }
    if (slot->block) throw InvalidInput(p.key + ": a second " + p.role + " block");
    try {
      slot->block = linear_block(p.name, p.A, p.B, p.C, p.D);
    } catch (const std::invalid_argument& e) {
      throw InvalidInput(p.key + ": " + e.what());
    }
    slot->inputs = p.inputs;
    slot->outputs = p.outputs;
  }
  return d;
}

BlockWiring::BlockWiring(const BlockDiagram& d, const PlantSignals& plant) {
  const std::array<const BlockSlot*, 4> slots{&d.P, &d.A, &d.S, &d.C};
  for (int r = 0; r < 4; ++r)
    if (slots[r]->block && slots[r]->block->name().empty())
      throw InvalidInput(fmt::format("the {} block has no name", kRoleWords[r]));
  auto who = [&](BlockRole r) {
    const auto& b = slots[role_index(r)]->block;
    return fmt::format("{} block{}", kRoleWords[role_index(r)], b ? " \"" + b->name() + "\"" : " (default)");
  };

  // A: outputs are G controls; inputs are named channels (by default, the controls it drives).
  std::vector<std::string> a_inputs;
  {
    const BlockSlot& s = d.A;
    const int n_out =
        s.block ? s.block->outputs() : static_cast<int>(s.outputs.empty() ? plant.controls.size() : s.outputs.size());
    a_to_g_ = resolve(s.outputs, plant.controls, n_out, who(BlockRole::kActuator), "outputs (the controls it drives)");
    if (!s.block)
      blocks_[1] = identity_block("A (identity)", n_out);
    else
      blocks_[1] = s.block;
    std::vector<std::string> driven;
    for (int i : a_to_g_) driven.push_back(plant.controls[i]);
    a_inputs = input_names(s, blocks_[1]->inputs(), driven, who(BlockRole::kActuator), "input", "");
  }
  // P: outputs feed A's inputs by name; inputs are the commands (by default A's input names).
  {
    const BlockSlot& s = d.P;
    const int n_out =
        s.block ? s.block->outputs() : static_cast<int>(s.outputs.empty() ? a_inputs.size() : s.outputs.size());
    p_to_a_ = resolve(s.outputs, a_inputs, n_out, who(BlockRole::kPrecompensator), "outputs (A's inputs it feeds)");
    if (!s.block)
      blocks_[0] = identity_block("P (identity)", n_out);
    else
      blocks_[0] = s.block;
    std::vector<std::string> fed;
    for (int i : p_to_a_) fed.push_back(a_inputs[i]);
    command_names_ =
        input_names(s, blocks_[0]->inputs(), fed, who(BlockRole::kPrecompensator), "command", " (the commands)");
  }
  // S: inputs are G outputs or states; outputs named (S_1, ... by default).
  {
    const BlockSlot& s = d.S;
    if (!s.block) {
      if (!s.inputs.empty() || !s.outputs.empty()) throw InvalidInput("the sensor S has signal names but no matrices");
      blocks_[2] = zero_block("S (zero)", 0, 0);
    } else {
      blocks_[2] = s.block;
      if (s.block->has_feedthrough())
        throw InvalidInput(
            fmt::format("{}: a sensor's output may not depend on its input (D must be zero, "
                        "seed figure 22)",
                        who(BlockRole::kSensor)));
      if (static_cast<int>(s.inputs.size()) != s.block->inputs())
        throw InvalidInput(fmt::format("{} has {} inputs; name the {} signals of G it reads (outputs {} or states {})",
                                       who(BlockRole::kSensor), s.block->inputs(), s.block->inputs(),
                                       join(plant.outputs), join(plant.states)));
      for (const auto& n : s.inputs) {
        PlantSignal g;
        g.name = n;
        g.index = find_name(plant.outputs, n);
        if (g.index < 0) g.state = true, g.index = find_name(plant.states, n);
        if (g.index < 0)
          throw InvalidInput(fmt::format("{}: unknown signal \"{}\" of G; expected an output ({}) or a state ({})",
                                         who(BlockRole::kSensor), n, join(plant.outputs), join(plant.states)));
        g_to_s_.push_back(g);
      }
    }
    const int n_out = blocks_[2]->outputs();
    if (s.outputs.empty()) {
      for (int i = 0; i < n_out; ++i) sensor_output_names_.push_back(fmt::format("S_{}", i + 1));
    } else {
      if (static_cast<int>(s.outputs.size()) != n_out)
        throw InvalidInput(
            fmt::format("{} names {} outputs, its matrices have {}", who(BlockRole::kSensor), s.outputs.size(), n_out));
      sensor_output_names_ = s.outputs;
    }
  }
  // C: inputs are S outputs by name; outputs feed A's inputs by name.
  {
    const BlockSlot& s = d.C;
    if (!s.block) {
      if (!s.inputs.empty() || !s.outputs.empty())
        throw InvalidInput("the feedback C has signal names but no matrices");
      blocks_[3] = zero_block("C (zero)", 0, 0);
    } else {
      blocks_[3] = s.block;
      s_to_c_ = resolve(s.inputs, sensor_output_names_, s.block->inputs(), who(BlockRole::kFeedback),
                        "inputs (sensor outputs)");
      c_to_a_ =
          resolve(s.outputs, a_inputs, s.block->outputs(), who(BlockRole::kFeedback), "outputs (A's inputs it feeds)");
    }
  }
  int off = 0;
  for (int r = 0; r < 4; ++r) {
    offsets_[r] = off;
    const int n = blocks_[r]->states();
    for (int i = 0; i < n; ++i) state_names_.push_back(fmt::format("{}_x{}", to_string(kRoles[r]), i + 1));
    off += n;
  }
}

int BlockWiring::states() const {
  int n = 0;
  for (const auto& b : blocks_) n += b->states();
  return n;
}

template <class T>
void BlockWiring::evaluate(const VectorX<T>& x, const VectorX<T>& u_P, const VectorX<T>& u_S, VectorX<T>& x_dot,
                           VectorX<T>& u_G_driven) const {
  const Block& P = block(BlockRole::kPrecompensator);
  const Block& A = block(BlockRole::kActuator);
  const Block& S = block(BlockRole::kSensor);
  const Block& C = block(BlockRole::kFeedback);
  auto part = [&](BlockRole r) { return segment<T>(x, offset(r), block(r).states()); };
  x_dot.resize(states());
  VectorX<T> dx, y_S, y_C, y_P;
  // S first: its output does not depend on its input (figure 24)
  S.evaluate(part(BlockRole::kSensor), u_S, dx, y_S);
  x_dot.segment(offset(BlockRole::kSensor), S.states()) = dx;
  VectorX<T> u_C(C.inputs());
  for (int k = 0; k < C.inputs(); ++k) u_C(k) = y_S(s_to_c_[k]);
  C.evaluate(part(BlockRole::kFeedback), u_C, dx, y_C);
  x_dot.segment(offset(BlockRole::kFeedback), C.states()) = dx;
  P.evaluate(part(BlockRole::kPrecompensator), u_P, dx, y_P);
  x_dot.segment(offset(BlockRole::kPrecompensator), P.states()) = dx;
  VectorX<T> u_A = VectorX<T>::Constant(A.inputs(), T(0.0));
  for (int k = 0; k < P.outputs(); ++k) u_A(p_to_a_[k]) += y_P(k);
  for (int k = 0; k < C.outputs(); ++k) u_A(c_to_a_[k]) += y_C(k);
  A.evaluate(part(BlockRole::kActuator), u_A, dx, u_G_driven);
  x_dot.segment(offset(BlockRole::kActuator), A.states()) = dx;
}

template void BlockWiring::evaluate<double>(const VectorX<double>&, const VectorX<double>&, const VectorX<double>&,
                                            VectorX<double>&, VectorX<double>&) const;
template void BlockWiring::evaluate<AutoDiffDynamic>(const VectorX<AutoDiffDynamic>&, const VectorX<AutoDiffDynamic>&,
                                                     const VectorX<AutoDiffDynamic>&, VectorX<AutoDiffDynamic>&,
                                                     VectorX<AutoDiffDynamic>&) const;

Eigen::VectorXd BlockWiring::sensor_outputs(const Eigen::VectorXd& x) const {
  const Block& S = block(BlockRole::kSensor);
  Eigen::VectorXd dx, y;
  evaluate_block(S, x.segment(offset(BlockRole::kSensor), S.states()), Eigen::VectorXd::Zero(S.inputs()), dx, y);
  return y;
}

// ---------------------------------------------------------------------------------------------
// Initial conditions (figure 23).

namespace {

// The equations of figure 23 in the unknowns v = [x_blocks, u_P]: the block rates, then A's
// outputs minus the trim controls.
struct InitialConditionEquations {
  const BlockWiring* w;
  Eigen::VectorXd u_G0_driven, u_S0;
  int n_states, n_commands;
  int values() const { return n_states + static_cast<int>(u_G0_driven.size()); }
  int inputs() const { return n_states + n_commands; }

  template <class T>
  void residual(const VectorX<T>& v, VectorX<T>& F) const {
    const VectorX<T> x = v.head(n_states), u_P = v.tail(n_commands);
    // constants with full-size zero derivatives: Eigen's matrix products of AutoDiffScalar
    // with dynamic derivatives can drop the derivatives when empty and full ones are mixed
    VectorX<T> u_S(u_S0.size());
    for (int i = 0; i < u_S.size(); ++i) {
      if constexpr (std::is_same_v<T, double>)
        u_S(i) = u_S0(i);
      else
        u_S(i) = T(u_S0(i), Eigen::VectorXd::Zero(v.size()));
    }
    VectorX<T> x_dot, u_G;
    w->evaluate<T>(x, u_P, u_S, x_dot, u_G);
    if (u_G.size() != u_G0_driven.size()) throw std::runtime_error("the actuator returned the wrong number of outputs");
    F.resize(values());
    F.head(n_states) = x_dot;
    for (int i = 0; i < u_G.size(); ++i) F(n_states + i) = u_G(i) - u_G0_driven(i);
  }
  void operator()(const Eigen::VectorXd& v, Eigen::VectorXd& F) const { residual<double>(v, F); }
  void jacobian(const Eigen::VectorXd& v, Eigen::MatrixXd& J) const {
    const int n = inputs();
    VectorX<AutoDiffDynamic> va(n), F;
    for (int i = 0; i < n; ++i) va(i) = AutoDiffDynamic(v(i), n, i);
    residual<AutoDiffDynamic>(va, F);
    J.setZero(values(), n);
    for (int i = 0; i < F.size(); ++i)
      if (F(i).derivatives().size() == n) J.row(i) = F(i).derivatives().transpose();
  }
};

}  // namespace

BlockInitialConditions block_initial_conditions(const BlockWiring& w, const Eigen::VectorXd& u_G0,
                                                const Eigen::VectorXd& u_S0, double tolerance) {
  const auto& a_to_g = w.actuator_to_plant();
  const int n_commands = w.block(BlockRole::kPrecompensator).inputs();
  if (n_commands != static_cast<int>(a_to_g.size()))
    throw InvalidInput(fmt::format(
        "the initial conditions need as many commands (P inputs: {}) as controls driven by A ({}), seed figure 23",
        n_commands, a_to_g.size()));
  if (u_S0.size() != w.block(BlockRole::kSensor).inputs())
    throw std::invalid_argument("block initial conditions: wrong number of sensed signals");
  InitialConditionEquations f{&w, Eigen::VectorXd(a_to_g.size()), u_S0, w.states(), n_commands};
  for (size_t i = 0; i < a_to_g.size(); ++i) f.u_G0_driven(i) = u_G0(a_to_g[i]);
  // start: block states at zero, commands at the trim controls (exact for identity blocks)
  Eigen::VectorXd v = Eigen::VectorXd::Zero(f.inputs());
  v.tail(n_commands) = f.u_G0_driven;
  BlockInitialConditions ic;
  Eigen::VectorXd F;
  f(v, F);
  // residuals are compared with the size of the values they are made of (round-off of K x terms)
  auto scale_of = [&](const Eigen::VectorXd& vv) {
    double s = 1.0;
    if (f.u_G0_driven.size()) s = std::max(s, 1.0 + f.u_G0_driven.cwiseAbs().maxCoeff());
    if (vv.size()) s = std::max(s, 1.0 + vv.cwiseAbs().maxCoeff());
    if (u_S0.size()) s = std::max(s, 1.0 + u_S0.cwiseAbs().maxCoeff());
    return s;
  };
  auto norm = [](const Eigen::VectorXd& r) {
    return r.size() ? (r.allFinite() ? r.cwiseAbs().maxCoeff() : INFINITY) : 0.0;
  };
  // Newton's method with the exact Jacobian and step halving (one full step for linear blocks)
  Eigen::MatrixXd J;
  for (int it = 0; it < 50 && norm(F) > tolerance * scale_of(v); ++it) {
    f.jacobian(v, J);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
    if (!lu.isInvertible())
      throw OperationFailed(
          "the initial conditions of the blocks (seed figure 23) are not unique: the Jacobian "
          "of the block equations is singular (e.g. an integrator whose input cannot be zero)");
    const Eigen::VectorXd dv = lu.solve(-F);
    const double f0 = norm(F);
    double lambda = 1.0;
    Eigen::VectorXd v1, F1;
    for (int k = 0; k < 30; ++k, lambda *= 0.5) {
      v1 = v + lambda * dv;
      f(v1, F1);
      if (norm(F1) < f0) break;
    }
    v = v1, F = F1;
    ic.iterations = it + 1;
  }
  ic.residual_norm = norm(F);
  if (!(ic.residual_norm <= tolerance * scale_of(v)))
    throw OperationFailed(
        fmt::format("the initial conditions of the blocks (seed figure 23) did not converge: "
                    "max |residual| {:.3g} after {} iterations",
                    ic.residual_norm, ic.iterations));
  ic.x_blocks = v.head(w.states());
  ic.u_P = v.tail(n_commands);
  ic.u_S = u_S0;
  ic.u_G = u_G0;
  return ic;
}

// ---------------------------------------------------------------------------------------------

PlantSignals plant_signals(const Simulator& G, const std::vector<std::string>& output_names) {
  return {G.input_names(), output_names, G.state_names()};
}

PlantSignals plant_signals(const linear::StateSpace& G) {
  PlantSignals p;
  for (const auto& s : G.inputs) p.controls.push_back(s.name);
  for (const auto& s : G.outputs) p.outputs.push_back(s.name);
  for (const auto& s : G.states) p.states.push_back(s.name);
  return p;
}

ClosedLoopSimulator::ClosedLoopSimulator(const Simulator& G, const BlockDiagram& diagram,
                                         const std::vector<std::string>& output_names)
    : G_(&G), wiring_(diagram, plant_signals(G, output_names)) {
  // G at its initial (trim) state: controls and sensed signals at t = 0
  const Eigen::VectorXd z0 = G.initial_state();
  Eigen::VectorXd dz, Y;
  G.derivative(0.0, z0, Eigen::VectorXd::Zero(G.inputs()), dz, nullptr, &Y);
  if (static_cast<int>(output_names.size()) != Y.size())
    throw std::invalid_argument("closed loop: the output names do not match the model outputs");
  Eigen::VectorXd u_G0(G.inputs());
  for (int j = 0; j < G.inputs(); ++j) u_G0(j) = G.initial_input()(G.input_indices()[j]);
  ic_ = block_initial_conditions(wiring_, u_G0, sensed_signals(wiring_, z0, Y));
}

Eigen::VectorXd sensed_signals(const BlockWiring& w, const Eigen::VectorXd& z, const Eigen::VectorXd& Y) {
  const auto& g = w.plant_to_sensor();
  Eigen::VectorXd u(g.size());
  for (size_t k = 0; k < g.size(); ++k) u(k) = g[k].state ? z(g[k].index) : Y(g[k].index);
  return u;
}

std::vector<std::string> ClosedLoopSimulator::state_names() const {
  std::vector<std::string> n = G_->state_names();
  for (const auto& s : wiring_.state_names()) n.push_back(s);
  return n;
}

Eigen::VectorXd ClosedLoopSimulator::initial_state() const {
  Eigen::VectorXd w(size());
  w << G_->initial_state(), ic_.x_blocks;
  return w;
}

void ClosedLoopSimulator::blocks_ahead_of_plant(const Eigen::VectorXd& x, const Eigen::VectorXd& dr,
                                                Eigen::VectorXd& x_dot, Eigen::VectorXd& du_G) const {
  Eigen::VectorXd u_P = ic_.u_P;
  if (dr.size() > 0) {
    if (dr.size() != u_P.size()) throw std::invalid_argument("closed loop: the command has the wrong size");
    u_P += dr;
  }
  Eigen::VectorXd u_G_driven;
  wiring_.evaluate<double>(x, u_P, ic_.u_S, x_dot, u_G_driven);  // S's rates: sensor_rates
  du_G = Eigen::VectorXd::Zero(G_->inputs());
  const auto& a_to_g = wiring_.actuator_to_plant();
  for (size_t k = 0; k < a_to_g.size(); ++k) du_G(a_to_g[k]) = u_G_driven(k) - ic_.u_G(a_to_g[k]);
}

void ClosedLoopSimulator::sensor_rates(const Eigen::VectorXd& x, const Eigen::VectorXd& z, const Eigen::VectorXd& Y,
                                       Eigen::VectorXd& x_dot) const {
  const Block& S = wiring_.block(BlockRole::kSensor);
  if (S.states() == 0) return;
  Eigen::VectorXd dx_S, y_S;
  evaluate_block(S, x.segment(wiring_.offset(BlockRole::kSensor), S.states()), sensed_signals(wiring_, z, Y), dx_S,
                 y_S);
  x_dot.segment(wiring_.offset(BlockRole::kSensor), S.states()) = dx_S;
}

void ClosedLoopSimulator::derivative(double t, const Eigen::VectorXd& w, const Eigen::VectorXd& dr, Eigen::VectorXd& dw,
                                     Eigen::VectorXd* du_G_out, Eigen::VectorXd* Y_out) const {
  const int nz = G_->size(), nb = wiring_.states();
  if (w.size() != size()) throw std::invalid_argument("closed loop: the state has the wrong size");
  const Eigen::VectorXd z = w.head(nz), x = w.tail(nb);
  Eigen::VectorXd x_dot, du_G, dz, Y;
  blocks_ahead_of_plant(x, dr, x_dot, du_G);
  G_->derivative(t, z, du_G, dz, nullptr, &Y);
  sensor_rates(x, z, Y, x_dot);
  dw.resize(size());
  dw << dz, x_dot;
  if (du_G_out) *du_G_out = du_G;
  if (Y_out) *Y_out = Y;
}

void ClosedLoopSimulator::residual(const ImplicitForm& implicit, double t, const Eigen::VectorXd& w,
                                   const Eigen::VectorXd& wp, const Eigen::VectorXd& dr, Eigen::VectorXd& F) const {
  const int nz = G_->size(), nb = wiring_.states();
  if (w.size() != size() || wp.size() != size())
    throw std::invalid_argument("closed loop: the state has the wrong size");
  const Eigen::VectorXd z = w.head(nz), x = w.tail(nb);
  Eigen::VectorXd x_dot, du_G, F_G, Y;
  blocks_ahead_of_plant(x, dr, x_dot, du_G);
  implicit.residual(t, z, wp.head(nz), du_G, F_G, &Y);
  sensor_rates(x, z, Y, x_dot);
  F.resize(size());
  F << F_G, wp.tail(nb) - x_dot;
}

// ---------------------------------------------------------------------------------------------
// The closed-loop linear model.

linear::StateSpace closed_loop_model(const linear::StateSpace& G, const BlockWiring& w,
                                     const BlockInitialConditions& ic) {
  const int nG = static_cast<int>(G.A.rows()), nb = w.states(), n = nG + nb;
  const int nr = static_cast<int>(ic.u_P.size());
  const int nyG = static_cast<int>(G.C.rows());
  const auto& a_to_g = w.actuator_to_plant();
  const int nd = static_cast<int>(a_to_g.size());
  if (static_cast<int>(G.inputs.size()) != ic.u_G.size())
    throw std::invalid_argument("closed-loop model: G's inputs differ from the simulation's controls");
  // G restricted to the driven controls
  Eigen::MatrixXd B_G(nG, nd), D_G(nyG, nd);
  for (int k = 0; k < nd; ++k) B_G.col(k) = G.B.col(a_to_g[k]), D_G.col(k) = G.D.col(a_to_g[k]);
  // sensed signals u_S = Cs x_G + Ds du_G
  const auto& g = w.plant_to_sensor();
  const int ns = static_cast<int>(g.size());
  Eigen::MatrixXd Cs = Eigen::MatrixXd::Zero(ns, nG), Ds = Eigen::MatrixXd::Zero(ns, nd);
  for (int k = 0; k < ns; ++k) {
    if (g[k].state) {
      Cs(k, g[k].index) = 1.0;
    } else {
      Cs.row(k) = G.C.row(g[k].index);
      Ds.row(k) = D_G.row(g[k].index);
    }
  }
  // the blocks linearized at their initial conditions
  const Block& P = w.block(BlockRole::kPrecompensator);
  const Block& A = w.block(BlockRole::kActuator);
  const Block& S = w.block(BlockRole::kSensor);
  const Block& C = w.block(BlockRole::kFeedback);
  auto x_of = [&](BlockRole r) { return Eigen::VectorXd(ic.x_blocks.segment(w.offset(r), w.block(r).states())); };
  const BlockLinearization lS = linearize_block(S, x_of(BlockRole::kSensor), ic.u_S);
  if (lS.D.size() && lS.D.cwiseAbs().maxCoeff() > 0.0)
    throw InvalidInput("closed-loop model: the sensor's output depends on its input");
  Eigen::VectorXd u_C(C.inputs());
  for (int k = 0; k < C.inputs(); ++k) u_C(k) = lS.y(w.sensor_to_feedback()[k]);
  const BlockLinearization lC = linearize_block(C, x_of(BlockRole::kFeedback), u_C);
  const BlockLinearization lP = linearize_block(P, x_of(BlockRole::kPrecompensator), ic.u_P);
  Eigen::VectorXd u_A = Eigen::VectorXd::Zero(A.inputs());
  for (int k = 0; k < P.outputs(); ++k) u_A(w.precompensator_to_actuator()[k]) += lP.y(k);
  for (int k = 0; k < C.outputs(); ++k) u_A(w.feedback_to_actuator()[k]) += lC.y(k);
  const BlockLinearization lA = linearize_block(A, x_of(BlockRole::kActuator), u_A);

  const int oP = nG + w.offset(BlockRole::kPrecompensator), oA = nG + w.offset(BlockRole::kActuator);
  const int oS = nG + w.offset(BlockRole::kSensor), oC = nG + w.offset(BlockRole::kFeedback);
  // the sensor outputs, C's inputs and the sum into A's inputs as functions of (w, dr)
  Eigen::MatrixXd YS_w = Eigen::MatrixXd::Zero(S.outputs(), n);
  YS_w.middleCols(oS, S.states()) = lS.C;
  Eigen::MatrixXd UC_w(C.inputs(), n);
  for (int k = 0; k < C.inputs(); ++k) UC_w.row(k) = YS_w.row(w.sensor_to_feedback()[k]);
  Eigen::MatrixXd YC_w = lC.D * UC_w;
  YC_w.middleCols(oC, C.states()) += lC.C;
  Eigen::MatrixXd YP_w = Eigen::MatrixXd::Zero(P.outputs(), n);
  YP_w.middleCols(oP, P.states()) = lP.C;
  const Eigen::MatrixXd& YP_r = lP.D;
  Eigen::MatrixXd UA_w = Eigen::MatrixXd::Zero(A.inputs(), n), UA_r = Eigen::MatrixXd::Zero(A.inputs(), nr);
  for (int k = 0; k < P.outputs(); ++k) {
    UA_w.row(w.precompensator_to_actuator()[k]) += YP_w.row(k);
    UA_r.row(w.precompensator_to_actuator()[k]) += YP_r.row(k);
  }
  for (int k = 0; k < C.outputs(); ++k) UA_w.row(w.feedback_to_actuator()[k]) += YC_w.row(k);
  Eigen::MatrixXd UG_w = lA.D * UA_w;
  UG_w.middleCols(oA, A.states()) += lA.C;
  const Eigen::MatrixXd UG_r = lA.D * UA_r;

  linear::StateSpace cl;
  cl.frame = G.frame;
  cl.azimuth = G.azimuth;
  cl.A = Eigen::MatrixXd::Zero(n, n);
  cl.B = Eigen::MatrixXd::Zero(n, nr);
  cl.A.topLeftCorner(nG, nG) = G.A;
  cl.A.topRows(nG) += B_G * UG_w;
  cl.B.topRows(nG) = B_G * UG_r;
  cl.A.block(oP, oP, P.states(), P.states()) = lP.A;
  cl.B.middleRows(oP, P.states()) = lP.B;
  cl.A.middleRows(oA, A.states()) += lA.B * UA_w;
  cl.A.block(oA, oA, A.states(), A.states()) += lA.A;
  cl.B.middleRows(oA, A.states()) = lA.B * UA_r;
  // S: x_S' = A_S x_S + B_S u_S, u_S = Cs x_G + Ds du_G
  Eigen::MatrixXd US_w = Ds * UG_w;
  US_w.leftCols(nG) += Cs;
  cl.A.middleRows(oS, S.states()) += lS.B * US_w;
  cl.A.block(oS, oS, S.states(), S.states()) += lS.A;
  cl.B.middleRows(oS, S.states()) = lS.B * Ds * UG_r;
  cl.A.middleRows(oC, C.states()) += lC.B * UC_w;
  cl.A.block(oC, oC, C.states(), C.states()) += lC.A;
  // outputs: G's, then the driven controls
  cl.C = Eigen::MatrixXd::Zero(nyG + nd, n);
  cl.D = Eigen::MatrixXd::Zero(nyG + nd, nr);
  cl.C.topLeftCorner(nyG, nG) = G.C;
  cl.C.topRows(nyG) += D_G * UG_w;
  cl.D.topRows(nyG) = D_G * UG_r;
  cl.C.bottomRows(nd) = UG_w;
  cl.D.bottomRows(nd) = UG_r;

  cl.states = G.states;
  for (const auto& s : w.state_names()) cl.states.push_back({s, "block", "block"});
  // a command named like a G control has its unit (identity P and A); others are the user's
  for (const auto& s : w.command_names()) {
    const int control = linear::index_of(G.inputs, s);
    cl.inputs.push_back(control >= 0 ? linear::Signal{s, G.inputs[control].unit, "command"}
                                     : linear::Signal{s, "command", "command"});
  }
  cl.outputs = G.outputs;
  for (int k = 0; k < nd; ++k) cl.outputs.push_back(G.inputs[a_to_g[k]]);
  return cl;
}

}  // namespace rotorad::sim
