// rotorad simulate: time integration of the nonlinear model (block G, seed eq. 217-224) from its
// trim, in rotating blade coordinates with nonrotating controls, with control inputs as
// perturbations about trim; optionally the response of the linearized model to the same inputs
// (the seed plots both), added to the trim values. CSV time histories plus JSON metadata. With
// the case's [[blocks]], the closed loop of the seed's figure 22 (sim/closed_loop.h).
#include "cli/commands.h"
#include "cli/trim_options.h"
#include "core/layout.h"
#include "io/atomic_file.h"
#include "io/model_from_case.h"
#include "io/trim_json.h"
#include "linear/trim_linearization.h"
#include "sim/closed_loop.h"
#include "sim/cvode_integrator.h"
#include "sim/ida_integrator.h"
#include "sim/implicit_form.h"
#include "sim/input_signals.h"
#include "sim/integrator.h"

#include <Eigen/Eigenvalues>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace rotorad::cli {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct SimulateOptions {
  CaseOptions c;
  FlightOptions flight;
  SolverOptions solver;
  std::vector<std::string> inputs;
  std::optional<double> final_time, tolerance;
  std::optional<int> points;
  std::string integrator = "dopri54";
  bool linear = false;
  bool open_loop = false;
  bool rotor_speed_dof = false;
  std::string blocks_file;
  std::string out;
};

// Adds the rotor-speed DOF (psi' a state, the shaft-torque equation) with the torque as a
// control, to the trim (which then balances the torque) and to the integration.
void add_rotor_speed_dof(Case& c) {
  auto add = [](std::vector<int>& v, int i) {
    if (std::find(v.begin(), v.end(), i) == v.end()) v.push_back(i);
  };
  add(c.trim.selection.fixed_equations, kPsi);
  add(c.trim.selection.fixed_controls, kTorque);
  Selection& s = c.integration.selection;
  add(s.fixed_rate_dofs, kPsi);
  add(s.fixed_equations, kPsi);
  add(s.fixed_controls, kTorque);
}

int run(const SimulateOptions& o) {
  Case c = load_case(o.c.name_or_path, o.c.overrides);
  if (o.rotor_speed_dof) add_rotor_speed_dof(c);
  if (!o.blocks_file.empty()) c.blocks = load_blocks_file(o.blocks_file);
  const std::string& blocks_source = o.blocks_file.empty() ? c.source : o.blocks_file;  // for wiring errors
  const Model model = build_model(c);
  const auto& P = c.helicopter;
  const Layout& L = model.layout();
  const bool cvode = o.integrator == "cvode", ida = o.integrator == "ida";
  const sim::RkMethod method = o.integrator == "dverk" || o.integrator == "verner65" ? sim::RkMethod::kVerner65
                                                                                      : sim::RkMethod::kDormandPrince54;
  IntegrationSettings settings = c.integration;
  if (o.final_time) settings.final_time = *o.final_time;
  if (o.tolerance) settings.tolerance = *o.tolerance;
  if (o.points) settings.output_points = *o.points;
  if (!(settings.final_time > 0.0)) throw CaseError("command line", "--tf", "must be > 0");
  if (!(settings.tolerance > 0.0)) throw CaseError("command line", "--tolint", "must be > 0");
  if (settings.output_points < 2) throw CaseError("command line", "--points", "must be >= 2");

  const analysis::TrimSolution trimmed = analysis::trim(c, model, trim_options(o.flight, o.solver));
  analysis::require_converged(trimmed, c.source, "no simulation");
  const trim::HarmonicBalance& hb = *trimmed.balance;
  const Eigen::VectorXd X0 = hb.state_at(trimmed.result.V, 0.0);
  std::optional<sim::Simulator> simulator;
  try {
    simulator.emplace(model, settings.selection, X0);
  } catch (const std::invalid_argument& e) {
    throw CaseError(c.source, "integration", e.what());
  }
  const sim::Simulator& s = *simulator;
  const auto names = layout_names(L, false, true, false);
  const std::vector<std::string> output_names(names.y.begin(), names.y.end());

  // the blocks of the case (seed figure 22), unless --open-loop
  const sim::BlockDiagram diagram = o.open_loop ? sim::BlockDiagram{} : [&] {
    try {
      return sim::block_diagram(c.blocks);
    } catch (const std::invalid_argument& e) {
      throw CaseError(blocks_source, "blocks", e.what());
    }
  }();
  std::optional<sim::ClosedLoopSimulator> closed;
  if (!diagram.open_loop()) {
    try {
      closed.emplace(s, diagram, output_names);
    } catch (const std::invalid_argument& e) {
      throw CaseError(blocks_source, "blocks", e.what());
    } catch (const std::runtime_error& e) {
      fmt::print(stderr, "rotorad: error: {}; no simulation\n", e.what());
      return 1;
    }
  }
  // the inputs: perturbations of the commands (closed loop) or of G's controls (open loop)
  const std::vector<std::string> input_names = closed ? closed->wiring().command_names() : s.input_names();
  std::vector<sim::InputSignal> signals;
  for (const auto& spec : o.inputs) {
    try {
      signals.push_back(sim::parse_input(spec, P.mixer, input_names));
    } catch (const std::invalid_argument& e) {
      throw CaseError("command line", "--input", e.what());
    }
  }
  const auto u = [&](double t) { return sim::control_deltas(signals, P.mixer, input_names, t); };
  try {
    u(0.0);
  } catch (const std::invalid_argument& e) {
    throw CaseError(closed ? blocks_source : c.source, closed ? "blocks" : "integration", e.what());
  }
  // w' of the open or closed loop; optionally G's control deltas and outputs Y
  // (inputs at t_input: see sim::integrate_piecewise)
  const auto derivative = [&](double t, double t_input, const Eigen::VectorXd& w, Eigen::VectorXd& dw,
                              Eigen::VectorXd* du_G, Eigen::VectorXd* Y) {
    if (closed) {
      closed->derivative(t, w, u(t_input), dw, du_G, Y);
    } else {
      const Eigen::VectorXd du = u(t_input);
      s.derivative(t, w, du, dw, nullptr, Y);
      if (du_G) *du_G = du;
    }
  };
  const Eigen::VectorXd w0 = closed ? closed->initial_state() : s.initial_state();
  const std::vector<std::string> state_names = closed ? closed->state_names() : s.state_names();

  // the nonlinear model, with a progress line on stderr
  const auto t_start = std::chrono::steady_clock::now();
  double next_report = 0.1;
  const auto progress = [&](double t) {
    if (t >= next_report * settings.final_time) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      if (wall > 0.5) fmt::print(stderr, "simulate: t = {:.2f} of {:.2f} s ({:.0f} %)\n", t, settings.final_time, 100.0 * next_report);
      while (next_report * settings.final_time <= t) next_report += 0.1;
    }
  };
  const sim::PiecewiseOdeRhs f = [&](double t, double t_input, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
    derivative(t, t_input, z, dz, nullptr, nullptr);
    if (!dz.allFinite()) throw std::runtime_error(fmt::format("the model state is not finite at t = {} s", t));
    progress(t);
  };
  const std::optional<sim::ImplicitForm> implicit = ida ? std::optional<sim::ImplicitForm>(s) : std::nullopt;
  sim::RkOptions rk;
  rk.method = method;
  rk.rtol = rk.atol = settings.tolerance;
  const auto grid = sim::output_grid(0.0, settings.final_time, settings.output_points);
  // restarted at every input break (step edges), so that no step straddles a jump
  const sim::OdeIntegrator integrator = [&](const sim::OdeRhs& fk, double a, const Eigen::VectorXd& za,
                                            const std::vector<double>& outs) {
    if (ida) {
      // the implicit form E(z', z, u) = 0 directly, inputs from the left at the segment's end
      const double t_input_max = std::nextafter(outs.back(), -INFINITY);
      const auto du = [&](double t) { return u(std::min(t, t_input_max)); };
      const sim::DaeResidual F = [&](double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& r) {
        if (closed) closed->residual(*implicit, t, y, yp, du(t), r);
        else implicit->residual(t, y, yp, du(t), r);
        progress(t);
      };
      const sim::DaeJacobian J = [&](double t, double cj, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                                     Eigen::MatrixXd& Jm) { implicit->jacobian(t, cj, y, yp, du(t), Jm); };
      Eigen::VectorXd yp0;
      if (closed) closed->derivative(a, za, u(a), yp0);
      else yp0 = implicit->consistent_rates(a, za, u(a));
      // the closed loop's iteration matrix by IDA's differences; the open loop's exact by AD
      return sim::ida_bdf(F, a, za, yp0, outs, rk, closed ? nullptr : &J);
    }
    return cvode ? sim::cvode_bdf(fk, a, za, outs, rk) : sim::integrate(fk, a, za, outs, rk);
  };
  const std::vector<double> breaks = sim::input_breaks(signals);
  const sim::OdeSolution sol = sim::integrate_piecewise(integrator, f, 0.0, w0, grid, breaks);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  // outputs Y (at the solved accelerations) and G's control deltas at every output time
  std::vector<Eigen::VectorXd> Y(sol.t.size()), du_G(sol.t.size());
  Eigen::VectorXd E(L.size_e()), dz;
  for (size_t k = 0; k < sol.t.size(); ++k) derivative(sol.t[k], sol.t[k], sol.z[k], dz, &du_G[k], &Y[k]);

  // the linearized model (nonrotating, averaged over the period) for the same inputs; with
  // blocks, the closed-loop linear model (blocks linearized at their initial conditions)
  std::vector<Eigen::VectorXd> y_lin;
  nlohmann::json linear_meta;
  if (o.linear) {
    const linear::Linearizer lin(model, settings.selection, linear::Frame::kNonrotating);
    linear::StateSpace ss = linear::averaged_model(lin, hb, trimmed.result.V, c.linearization.azimuth_points);
    const int ny_G = static_cast<int>(ss.C.rows());
    if (closed) {
      try {
        const sim::BlockWiring wiring(diagram, sim::plant_signals(ss));
        ss = sim::closed_loop_model(ss, wiring, closed->initial_conditions());
      } catch (const std::invalid_argument& e) {
        throw CaseError(blocks_source, "blocks", std::string("the closed-loop linear model (nonrotating): ") + e.what());
      }
    }
    std::vector<int> to_sim(ss.inputs.size());
    for (size_t i = 0; i < ss.inputs.size(); ++i)
      to_sim[i] = static_cast<int>(std::find(input_names.begin(), input_names.end(), ss.inputs[i].name) - input_names.begin());
    auto du_lin = [&](double t) {
      const Eigen::VectorXd du = u(t);
      Eigen::VectorXd d(ss.inputs.size());
      for (size_t i = 0; i < ss.inputs.size(); ++i) d(i) = du(to_sim[i]);
      return d;
    };
    const sim::PiecewiseOdeRhs fl = [&](double, double t_input, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
      dx = ss.A * x + ss.B * du_lin(t_input);
    };
    // the linear model is cheap: integrate it tightly, so that its curve is the model's, not TOLINT's
    sim::RkOptions rk_linear = rk;
    rk_linear.method = sim::RkMethod::kDormandPrince54;
    rk_linear.rtol = rk_linear.atol = std::min(settings.tolerance, 1e-9);
    const sim::OdeIntegrator rk_integrator = [&](const sim::OdeRhs& fk, double a, const Eigen::VectorXd& za,
                                                 const std::vector<double>& outs) {
      return sim::integrate(fk, a, za, outs, rk_linear);
    };
    const sim::OdeSolution ls =
        sim::integrate_piecewise(rk_integrator, fl, 0.0, Eigen::VectorXd::Zero(ss.A.rows()), grid, breaks);
    // trim values of the outputs: their average over the first output interval's revolution
    Eigen::VectorXd y_trim = Eigen::VectorXd::Zero(L.size_y());
    const int M = 24;
    for (int m = 0; m < M; ++m) {
      Eigen::VectorXd Yt(L.size_y());
      evaluate<double>(model, sim::Simulator::representation(), hb.state_at(trimmed.result.V, 2.0 * 3.14159265358979323846 * m / M), E, Yt);
      y_trim += Yt / M;
    }
    // G's fixed outputs are the last L.ny of its outputs (the closed loop appends the controls)
    const Eigen::MatrixXd C_fixed = ss.C.middleRows(ny_G - L.ny, L.ny), D_fixed = ss.D.middleRows(ny_G - L.ny, L.ny);
    for (size_t k = 0; k < ls.t.size(); ++k) y_lin.push_back(C_fixed * ls.z[k] + D_fixed * du_lin(ls.t[k]) + y_trim.tail(L.ny));
    linear_meta["states"] = ss.A.rows();
    linear_meta["closed_loop"] = closed.has_value();
    const Eigen::VectorXcd ev = ss.A.eigenvalues();
    double max_real = -INFINITY;
    for (int i = 0; i < ev.size(); ++i) max_real = std::max(max_real, ev(i).real());
    linear_meta["max_real_eigenvalue"] = max_real;
  }

  // CSV: time, azimuth, input deltas, states, outputs (and the linear model's fixed outputs)
  std::string csv = "t,psi_deg";
  for (const auto& n : s.input_names()) csv += ",d_" + n + (sim::is_angle_control(n) ? "_deg" : "");
  if (closed)
    for (const auto& n : input_names) csv += ",command_" + n + (sim::is_angle_control(n) ? "_deg" : "");
  for (const auto& n : state_names) csv += "," + n;
  for (const auto& n : names.y) csv += "," + n;
  if (o.linear)
    for (int i = 0; i < L.ny; ++i) csv += ",linear_" + names.y[L.y() + i];
  csv += "\n";
  for (size_t k = 0; k < sol.t.size(); ++k) {
    csv += fmt::format("{:.17g},{:.17g}", sol.t[k], s.azimuth(sol.t[k], sol.z[k]) * kDeg);
    const Eigen::VectorXd& du = du_G[k];
    for (int i = 0; i < du.size(); ++i) csv += fmt::format(",{:.17g}", sim::is_angle_control(s.input_names()[i]) ? du(i) * kDeg : du(i));
    if (closed) {
      const Eigen::VectorXd dr = u(sol.t[k]);
      for (int i = 0; i < dr.size(); ++i) csv += fmt::format(",{:.17g}", sim::is_angle_control(input_names[i]) ? dr(i) * kDeg : dr(i));
    }
    for (int i = 0; i < sol.z[k].size(); ++i) csv += fmt::format(",{:.17g}", sol.z[k](i));
    for (int i = 0; i < Y[k].size(); ++i) csv += fmt::format(",{:.17g}", Y[k](i));
    if (o.linear)
      for (int i = 0; i < L.ny; ++i) csv += fmt::format(",{:.17g}", y_lin[k](i));
    csv += "\n";
  }
  // Results that left the model's range: angle controls or blade angles beyond 90 deg from trim
  // (e.g. a destabilising feedback gain). Reported, not hidden; the files are still written.
  std::vector<std::string> warnings;
  {
    auto check = [&](const std::string& name, double largest) {
      if (largest > 0.5 * 3.14159265358979323846)
        warnings.push_back(fmt::format("{} moved {:.0f} deg from its trim value; the response is outside the "
                                       "range the model is built for (no blade stops, no control limits): check the inputs and blocks",
                                       name, largest * kDeg));
    };
    for (int i = 0; i < s.inputs(); ++i) {
      if (!sim::is_angle_control(s.input_names()[i])) continue;
      double m = 0.0;
      for (const auto& d : du_G) m = std::max(m, std::abs(d(i)));
      check(s.input_names()[i], m);
    }
    const Eigen::VectorXd z0 = s.initial_state();
    const std::vector<int> x_of_z = s.state_indices();
    for (int i = 0; i < s.size(); ++i) {
      if (x_of_z[i] >= L.rd()) continue;  // blade angles: the rotor displacements of X
      double m = 0.0;
      for (const auto& z : sol.z) m = std::max(m, std::abs(z(i) - z0(i)));
      check(s.state_names()[i], m);
    }
    for (const auto& w : warnings) fmt::print(stderr, "rotorad: warning: {}\n", w);
  }
  nlohmann::json meta;
  meta["warnings"] = warnings;
  meta["case"] = P.name;
  meta["flight"] = {{"airspeed_kt", option_speed_kt(o.flight)}, {"climb_ft_per_min", o.flight.climb_ft_min}};
  meta["trim"] = {{"converged", true}, {"residual_norm", trimmed.result.residual_norm}, {"attitude", trim_brief_json(trimmed)["attitude"]}};
  meta["inputs"] = nlohmann::json::array();
  for (const auto& sg : signals) meta["inputs"].push_back({{"spec", sg.description}, {"pilot", sg.pilot}});
  meta["integrator"] = cvode ? "cvode-bdf" : ida ? "ida-bdf" : sim::to_string(method);
  meta["final_time"] = settings.final_time;
  meta["tolerance"] = settings.tolerance;
  meta["output_points"] = settings.output_points;
  meta["steps"] = sol.stats.steps;
  meta["rejected_steps"] = sol.stats.rejected;
  meta["model_derivatives"] = sol.stats.rhs_evaluations;
  meta["wall_seconds"] = wall;
  meta["real_time_factor"] = settings.final_time / wall;
  meta["states"] = state_names;
  meta["controls"] = s.input_names();
  meta["rotor_speed_dof"] = o.rotor_speed_dof;
  if (closed) {
    const sim::BlockWiring& w = closed->wiring();
    const sim::BlockInitialConditions& ic = closed->initial_conditions();
    nlohmann::json blocks = nlohmann::json::array();
    for (sim::BlockRole r : {sim::BlockRole::kPrecompensator, sim::BlockRole::kActuator, sim::BlockRole::kSensor,
                             sim::BlockRole::kFeedback}) {
      const sim::Block& b = w.block(r);
      blocks.push_back({{"role", sim::to_string(r)}, {"name", b.name()}, {"states", b.states()}, {"inputs", b.inputs()},
                        {"outputs", b.outputs()}});
    }
    meta["blocks"] = blocks;
    meta["commands"] = w.command_names();
    meta["initial_conditions"] = {
        {"commands", std::vector<double>(ic.u_P.data(), ic.u_P.data() + ic.u_P.size())},
        {"block_states", std::vector<double>(ic.x_blocks.data(), ic.x_blocks.data() + ic.x_blocks.size())},
        {"residual_norm", ic.residual_norm},
        {"iterations", ic.iterations}};
  }
  if (o.linear) meta["linear_model"] = linear_meta;
  meta["columns"] =
      "t (s), psi_deg, d_<control> (G's control deltas about trim, deg for angles), command_<name> (the command "
      "perturbations, with blocks), states (rad, rad/s, case units; block states <role>_x<k>), outputs Y, "
      "linear_<output> (with --linear)";
  if (o.out.empty()) {
    std::cout << csv;
  } else {
    const std::filesystem::path p(o.out);
    if (p.extension() != ".csv") throw CaseError(o.out, "--out", "the time histories are written as .csv");
    try {
      write_file_atomically(o.out, csv);
      write_file_atomically(std::filesystem::path(o.out).replace_extension(".json").string(), meta.dump(2) + "\n");
    } catch (const std::exception& e) {
      throw CaseError(o.out, "--out", std::string("cannot write file: ") + e.what());
    }
    fmt::print(stderr, "simulate: {} s of {} in {:.3f} s ({:.0f}x real time), {} steps; wrote {}\n", settings.final_time,
               P.name, wall, settings.final_time / wall, sol.stats.steps, o.out);
  }
  return 0;
}

}  // namespace

Runner register_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "time integration of the nonlinear model from trim (seed eq. 217-224)");
  add_case_options(cmd, o->c);
  add_flight_options(cmd, o->flight, true);
  add_solver_options(cmd, o->solver);
  cmd->add_option("--input", o->inputs,
                  "control input about trim, e.g. collective:step:1in@0.5s, longitudinal:doublet:1in@1+0.5, "
                  "pitch_1s:ramp:0.5deg@1+2, pedal:sweep:0.5in@1+10:0.1-2, lateral:csv:FILE; repeatable");
  cmd->add_option("--tf", o->final_time, "final time, s (default: the case's integration.final_time)");
  cmd->add_option("--tolint", o->tolerance, "integrator tolerance TOLINT (default: the case's integration.tolerance)");
  cmd->add_option("--points", o->points, "output points NPTINT (default: the case's)");
  cmd->add_option("--integrator", o->integrator, "dopri54 (Dormand-Prince 5(4), default), dverk (Verner 6(5), the seed's), cvode (SUNDIALS CVODE BDF, "
                  "stiff), ida (SUNDIALS IDA BDF on the implicit form E = 0, the exact AD iteration matrix in open loop)")
      ->check(CLI::IsMember({"dopri54", "dverk", "verner65", "cvode", "ida"}));
  cmd->add_flag("--linear", o->linear,
                "also the response of the linearized model (added to the trim values); with blocks, the closed loop's");
  cmd->add_flag("--open-loop", o->open_loop, "ignore the case's [[blocks]] (P, A identity; S, C zero)");
  cmd->add_option("--blocks", o->blocks_file,
                  "a TOML file of [[blocks]] (a control system kept apart from the case) replacing the case's");
  cmd->add_flag("--rotor-speed-dof", o->rotor_speed_dof,
                "add the rotor-speed DOF (psi' a state, the shaft-torque equation) with the torque as a control, in "
                "the trim and the integration; input e.g. torque:step:-2000@1 (case units)");
  cmd->add_option("--out", o->out, "write the time histories to FILE.csv and the metadata to FILE.json");
  return [o] { return run(*o); };
}

}  // namespace rotorad::cli
