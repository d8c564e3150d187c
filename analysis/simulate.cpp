#include "analysis/simulate.h"

#include "core/units.h"
#include "core/case_error.h"
#include "core/input_units.h"
#include "core/layout.h"
#include "linear/trim_linearization.h"
#include "sim/closed_loop.h"
#include "sim/cvode_integrator.h"
#include "sim/ida_integrator.h"
#include "sim/implicit_form.h"
#include "sim/input_signals.h"
#include "sim/integrator.h"

#include <Eigen/Eigenvalues>
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace rotorad::analysis {

namespace {

using units::kDegPerRad;
using units::kPi;
constexpr double kMaxRevolutions = IntegrationSettings::kMaxRevolutions;
constexpr double kMinTolerance = IntegrationSettings::kMinTolerance;
constexpr int kMaxOutputPoints = IntegrationSettings::kMaxOutputPoints;

// Rows of a matrix from a list of vectors (all of one size).
Eigen::MatrixXd rows_of(const std::vector<Eigen::VectorXd>& v, int cols) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(v.size()), cols);
  for (size_t k = 0; k < v.size(); ++k) M.row(static_cast<Eigen::Index>(k)) = v[k].transpose();
  return M;
}

}  // namespace

void SimulateOptions::validate() const {
  trim.validate();
  if (final_time && (!(*final_time > 0.0) || !std::isfinite(*final_time)))
    throw OptionError("tf", "must be a finite time > 0");
  if (tolerance && !(*tolerance >= kMinTolerance && *tolerance <= 1.0))
    throw OptionError("tolint", fmt::format("must be within [{:g}, 1] (got {:g})", kMinTolerance, *tolerance));
  if (output_points && (*output_points < 2 || *output_points > kMaxOutputPoints))
    throw OptionError("points", fmt::format("must be within [2, {}] (got {})", kMaxOutputPoints, *output_points));
}

namespace {

// The case's integration settings with the options' overrides; the rotor revolutions they span,
// which need both, within the bound (the rest was checked at load and by validate).
IntegrationSettings integration_settings(const Case& c, const SimulateOptions& o) {
  IntegrationSettings settings = c.integration;
  if (o.final_time) settings.final_time = *o.final_time;
  if (o.tolerance) settings.tolerance = *o.tolerance;
  if (o.output_points) settings.output_points = *o.output_points;
  const double revolutions = settings.final_time * c.helicopter.rotor.omega / (2.0 * kPi);
  if (revolutions > kMaxRevolutions)
    throw OptionError("tf", fmt::format("{:g} is {:.0f} rotor revolutions: at most {:g} (as integration.final_time)",
                                        settings.final_time, revolutions, kMaxRevolutions));
  return settings;
}

// What is integrated: the model G about the trim, the case's blocks around it unless open_loop
// (seed figure 22), and the inputs as perturbations of the commands (closed loop) or of G's
// controls (open loop).
struct Plant {
  std::optional<sim::Simulator> G;
  sim::BlockDiagram diagram;
  std::optional<sim::ClosedLoopSimulator> closed;
  std::vector<std::string> input_names;
  std::vector<sim::InputSignal> signals;
  const MixerParameters* mixer = nullptr;

  Eigen::VectorXd u(double t) const { return sim::control_deltas(signals, *mixer, input_names, t); }
  // w' of the open or closed loop; optionally G's control deltas and outputs Y (inputs at
  // t_input: see sim::integrate_piecewise)
  void derivative(double t, double t_input, const Eigen::VectorXd& w, Eigen::VectorXd& dw, Eigen::VectorXd* du_G,
                  Eigen::VectorXd* Y) const {
    if (closed) {
      closed->derivative(t, w, u(t_input), dw, du_G, Y);
    } else {
      const Eigen::VectorXd du = u(t_input);
      G->derivative(t, w, du, dw, nullptr, Y);
      if (du_G) *du_G = du;
    }
  }
  Eigen::VectorXd initial_state() const { return closed ? closed->initial_state() : G->initial_state(); }
};

// The plant of a case at X0 (the trim at t = 0): CaseError naming the integration selection or
// the blocks, OptionError naming an input, OperationFailed when the blocks' initial conditions
// cannot be found.
void build_plant(const Case& c, const Model& model, const SimulateOptions& o, const IntegrationSettings& settings,
                 const Eigen::VectorXd& X0, const std::vector<std::string>& output_names, Plant& p) {
  const std::string& blocks_source = c.blocks_file();  // for wiring errors
  try {
    p.G.emplace(model, settings.selection, X0);
  } catch (const InvalidInput& e) {
    throw CaseError(c.source, "integration", e.what());
  }
  if (!o.open_loop) {
    try {
      p.diagram = sim::block_diagram(c.blocks);
    } catch (const InvalidInput& e) {
      throw CaseError(blocks_source, "blocks", e.what());
    }
  }
  if (!p.diagram.open_loop()) {
    try {
      p.closed.emplace(*p.G, p.diagram, output_names);
    } catch (const InvalidInput& e) {
      throw CaseError(blocks_source, "blocks", e.what());
    } catch (const OperationFailed& e) {  // the blocks' initial conditions: the result's name added
      throw OperationFailed(std::string(e.what()) + "; no simulation");
    }
  }
  p.mixer = &c.helicopter.mixer;
  p.input_names = p.closed ? p.closed->wiring().command_names() : p.G->input_names();
  for (const auto& spec : o.inputs) {
    try {
      p.signals.push_back(sim::make_input_signal(spec, c.helicopter.mixer, p.input_names));
    } catch (const InvalidInput& e) {
      throw OptionError("input", e.what());
    }
  }
  try {
    p.u(0.0);
  } catch (const InvalidInput& e) {
    throw CaseError(p.closed ? blocks_source : c.source, p.closed ? "blocks" : "integration", e.what());
  }
}

// The nonlinear response on the output grid: explicit Runge-Kutta, CVODE, or IDA on the implicit
// form, restarted at every input break (step edges) so that no step straddles a jump.
sim::OdeSolution integrate_plant(const Plant& p, const SimulateOptions& o, const IntegrationSettings& settings,
                                 const std::vector<double>& grid, const std::vector<double>& breaks) {
  const bool cvode = o.integrator == Integrator::kCvode, ida = o.integrator == Integrator::kIda;
  const sim::PiecewiseOdeRhs f = [&](double t, double t_input, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
    p.derivative(t, t_input, z, dz, nullptr, nullptr);
    if (!dz.allFinite()) throw OperationFailed(fmt::format("the model state is not finite at t = {} s", t));
    if (o.progress) o.progress(t, settings.final_time);
  };
  const std::optional<sim::ImplicitForm> implicit = ida ? std::optional<sim::ImplicitForm>(*p.G) : std::nullopt;
  sim::RkOptions rk;
  rk.method = o.integrator == Integrator::kVerner65 ? sim::RkMethod::kVerner65 : sim::RkMethod::kDormandPrince54;
  rk.rtol = rk.atol = settings.tolerance;
  const sim::OdeIntegrator integrator = [&](const sim::OdeRhs& fk, double a, const Eigen::VectorXd& za,
                                            const std::vector<double>& outs) {
    if (ida) {
      // the implicit form E(z', z, u) = 0 directly, inputs from the left at the segment's end
      const double t_input_max = std::nextafter(outs.back(), -INFINITY);
      const auto du = [&](double t) { return p.u(std::min(t, t_input_max)); };
      const sim::DaeResidual F = [&](double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                                     Eigen::VectorXd& res) {
        if (p.closed)
          p.closed->residual(*implicit, t, y, yp, du(t), res);
        else
          implicit->residual(t, y, yp, du(t), res);
        if (o.progress) o.progress(t, settings.final_time);
      };
      const sim::DaeJacobian J = [&](double t, double cj, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                                     Eigen::MatrixXd& Jm) { implicit->jacobian(t, cj, y, yp, du(t), Jm); };
      Eigen::VectorXd yp0;
      if (p.closed)
        p.closed->derivative(a, za, p.u(a), yp0);
      else
        yp0 = implicit->consistent_rates(a, za, p.u(a));
      // the closed loop's iteration matrix by IDA's differences; the open loop's exact by AD
      return sim::ida_bdf(F, a, za, yp0, outs, rk, p.closed ? nullptr : &J);
    }
    return cvode ? sim::cvode_bdf(fk, a, za, outs, rk) : sim::integrate(fk, a, za, outs, rk);
  };
  try {
    return sim::integrate_piecewise(integrator, f, 0.0, p.initial_state(), grid, breaks);
  } catch (const OperationFailed& e) {  // the integrator's: what failed added
    throw OperationFailed(std::string("the integration failed: ") + e.what());
  }
}

// Outputs Y (at the solved accelerations), G's control deltas and the commands at every output
// time, with the tail rotor's Newton solve checked there: loads from a solve that did not converge
// are not results (the integrator's intermediate stages are not checked).
void record_response(const Model& model, const Plant& p, const sim::OdeSolution& sol, Simulation& r) {
  const Layout& L = model.layout();
  const sim::Simulator& s = *p.G;
  const int nt = static_cast<int>(sol.t.size());
  std::vector<Eigen::VectorXd> Y(nt), du_G(nt), dr(nt);
  Eigen::VectorXd dz;
  Eigen::VectorXd X_solved, E_check(L.size_e()), Y_check(L.size_y());
  for (int k = 0; k < nt; ++k) {
    p.derivative(sol.t[k], sol.t[k], sol.z[k], dz, &du_G[k], &Y[k]);
    dr[k] = p.u(sol.t[k]);
    if (model.has_tail_rotor()) {
      s.derivative(sol.t[k], sol.z[k].head(s.size()), du_G[k], dz, &X_solved);
      RotorSummary<double> rs;
      evaluate<double>(model, sim::Simulator::representation(), X_solved, E_check, Y_check, &rs);
      if (!rs.tail_rotor_converged)
        throw OperationFailed(
            fmt::format("the tail-rotor solve did not converge at t = {} s (residual {:.3g}); the "
                        "simulation is not valid from there on",
                        sol.t[k], rs.tail_rotor_residual));
    }
  }
  r.t = sol.t;
  for (int k = 0; k < nt; ++k) r.azimuth_deg.push_back(s.azimuth(sol.t[k], sol.z[k]) * kDegPerRad);
  r.control_names = s.input_names();
  r.control_deltas = rows_of(du_G, s.inputs());
  if (p.closed) {
    r.command_names = p.input_names;
    r.commands = rows_of(dr, static_cast<int>(p.input_names.size()));
  }
  r.states = rows_of(sol.z, static_cast<int>(p.initial_state().size()));
  r.outputs = rows_of(Y, L.size_y());
}

// The linearized model's response (nonrotating, averaged over the period) to the same inputs;
// with blocks, the closed-loop linear model (blocks linearized at their initial conditions).
void record_linear_response(const Case& c, const Model& model, const Plant& p, const IntegrationSettings& settings,
                            const trim::HarmonicBalance& hb, const Eigen::VectorXd& V, const std::vector<double>& grid,
                            const std::vector<double>& breaks, Simulation& r) {
  const Layout& L = model.layout();
  const linear::Linearizer lin(model, settings.selection, linear::Frame::kNonrotating);
  linear::StateSpace ss = linear::averaged_model(lin, hb, V, c.linearization.azimuth_points);
  const int ny_G = static_cast<int>(ss.C.rows());
  if (p.closed) {
    try {
      const sim::BlockWiring wiring(p.diagram, sim::plant_signals(ss));
      ss = sim::closed_loop_model(ss, wiring, p.closed->initial_conditions());
    } catch (const InvalidInput& e) {
      throw CaseError(c.blocks_file(), "blocks", std::string("the closed-loop linear model (nonrotating): ") + e.what());
    }
  }
  std::vector<int> to_sim(ss.inputs.size());
  for (size_t i = 0; i < ss.inputs.size(); ++i)
    to_sim[i] = static_cast<int>(std::find(p.input_names.begin(), p.input_names.end(), ss.inputs[i].name) -
                                 p.input_names.begin());
  auto du_lin = [&](double t) {
    const Eigen::VectorXd du = p.u(t);
    Eigen::VectorXd d(ss.inputs.size());
    for (size_t i = 0; i < ss.inputs.size(); ++i) d(i) = du(to_sim[i]);
    return d;
  };
  const sim::PiecewiseOdeRhs fl = [&](double, double t_input, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx = ss.A * x + ss.B * du_lin(t_input);
  };
  // the linear model is cheap: integrate it tightly, so that its curve is the model's, not TOLINT's
  sim::RkOptions rk_linear;
  rk_linear.method = sim::RkMethod::kDormandPrince54;
  rk_linear.rtol = rk_linear.atol = std::min(settings.tolerance, 1e-9);
  const sim::OdeIntegrator rk_integrator = [&](const sim::OdeRhs& fk, double a, const Eigen::VectorXd& za,
                                               const std::vector<double>& outs) {
    return sim::integrate(fk, a, za, outs, rk_linear);
  };
  const sim::OdeSolution ls =
      sim::integrate_piecewise(rk_integrator, fl, 0.0, Eigen::VectorXd::Zero(ss.A.rows()), grid, breaks);
  // trim values of the outputs: their average over the first output interval's revolution
  Eigen::VectorXd y_trim = Eigen::VectorXd::Zero(L.size_y()), E(L.size_e());
  const int M = 24;
  for (int m = 0; m < M; ++m) {
    Eigen::VectorXd Yt(L.size_y());
    evaluate<double>(model, sim::Simulator::representation(), hb.state_at(V, 2.0 * kPi * m / M), E, Yt);
    y_trim += Yt / M;
  }
  // G's fixed outputs are the last L.ny of its outputs (the closed loop appends the controls)
  const Eigen::MatrixXd C_fixed = ss.C.middleRows(ny_G - L.ny, L.ny), D_fixed = ss.D.middleRows(ny_G - L.ny, L.ny);
  std::vector<Eigen::VectorXd> y_lin;
  for (size_t k = 0; k < ls.t.size(); ++k)
    y_lin.push_back(C_fixed * ls.z[k] + D_fixed * du_lin(ls.t[k]) + y_trim.tail(L.ny));
  const auto names = layout_names(L, false, true, false);
  for (int i = 0; i < L.ny; ++i) r.linear_output_names.push_back(names.y[L.y() + i]);
  r.linear_outputs = rows_of(y_lin, L.ny);
  r.linear_states = static_cast<int>(ss.A.rows());
  const Eigen::VectorXcd ev = ss.A.eigenvalues();
  double max_real = -INFINITY;
  for (int i = 0; i < ev.size(); ++i) max_real = std::max(max_real, ev(i).real());
  r.linear_max_real_eigenvalue = max_real;
}

// Results that left the model's range: angle controls or blade angles beyond 90 deg from trim
// (e.g. a destabilising feedback gain). Reported, not hidden.
void range_warnings(const Model& model, const sim::Simulator& s, Simulation& r) {
  const Layout& L = model.layout();
  auto check = [&](const std::string& name, double largest) {
    if (largest > 0.5 * kPi)
      r.warnings.push_back(
          fmt::format("{} moved {:.0f} deg from its trim value; the response is outside the "
                      "range the model is built for (no blade stops, no control limits): check the inputs and blocks",
                      name, largest * kDegPerRad));
  };
  for (int i = 0; i < s.inputs(); ++i) {
    if (!is_angle_input(s.input_names()[i])) continue;
    check(s.input_names()[i], r.control_deltas.col(i).cwiseAbs().maxCoeff());
  }
  const Eigen::VectorXd z0 = s.initial_state();
  const std::vector<int> x_of_z = s.state_indices();
  for (int i = 0; i < s.size(); ++i) {
    if (x_of_z[i] >= L.rd()) continue;  // blade angles: the rotor displacements of X
    check(s.state_names()[i], (r.states.col(i).array() - z0(i)).abs().maxCoeff());
  }
}

// The blocks as they were wired and initialised.
void record_blocks(const sim::ClosedLoopSimulator& closed, Simulation& r) {
  const sim::BlockWiring& w = closed.wiring();
  const sim::BlockInitialConditions& ic = closed.initial_conditions();
  for (sim::BlockRole role :
       {sim::BlockRole::kPrecompensator, sim::BlockRole::kActuator, sim::BlockRole::kSensor, sim::BlockRole::kFeedback}) {
    const sim::Block& b = w.block(role);
    r.blocks.push_back({rotorad::to_string(role), b.name(), b.states(), b.inputs(), b.outputs()});
  }
  r.initial_commands = ic.u_P;
  r.initial_block_states = ic.x_blocks;
  r.initial_conditions_residual = ic.residual_norm;
  r.initial_conditions_iterations = ic.iterations;
}

}  // namespace

Simulation simulate(const Case& case_in, const Model& model, const SimulateOptions& o) {
  o.validate();
  Case c = case_in;
  if (o.trim.rotor_speed_dof) add_rotor_speed_dof(c.integration.selection);
  const IntegrationSettings settings = integration_settings(c, o);

  Simulation r;
  r.trim = trim(c, model, o.trim);
  require_converged(r.trim, c.source, "no simulation");
  const trim::HarmonicBalance& hb = *r.trim.balance;
  const Eigen::VectorXd& V = r.trim.result.V;
  const auto names = layout_names(model.layout(), false, true, false);
  r.output_names.assign(names.y.begin(), names.y.end());

  Plant p;
  build_plant(c, model, o, settings, hb.state_at(V, 0.0), r.output_names, p);
  for (const auto& sg : p.signals) r.input_descriptions.push_back(sg.description), r.input_is_pilot.push_back(sg.pilot);
  r.state_names = p.closed ? p.closed->state_names() : p.G->state_names();

  const auto grid = sim::output_grid(0.0, settings.final_time, settings.output_points);
  const std::vector<double> breaks = sim::input_breaks(p.signals);
  const auto t_start = std::chrono::steady_clock::now();
  const sim::OdeSolution sol = integrate_plant(p, o, settings, grid, breaks);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  record_response(model, p, sol, r);
  if (o.linear) record_linear_response(c, model, p, settings, hb, V, grid, breaks, r);
  range_warnings(model, *p.G, r);

  r.integrator = o.integrator;
  r.final_time = settings.final_time;
  r.tolerance = settings.tolerance;
  r.output_points = settings.output_points;
  r.steps = sol.stats.steps;
  r.rejected_steps = sol.stats.rejected;
  r.model_derivatives = sol.stats.rhs_evaluations;
  r.rotor_speed_dof = o.trim.rotor_speed_dof;
  r.closed_loop = p.closed.has_value();
  if (p.closed) record_blocks(*p.closed, r);
  return r;
}

}  // namespace rotorad::analysis
