// rotorad simulate: time integration of the nonlinear model (block G, seed eq. 217-224) from its
// trim, in rotating blade coordinates with nonrotating controls, with control inputs as
// perturbations about trim; optionally the response of the linearized model to the same inputs
// (the seed plots both), added to the trim values. CSV time histories plus JSON metadata.
#include "cli/commands.h"
#include "cli/trim_options.h"
#include "core/layout.h"
#include "io/atomic_file.h"
#include "io/model_from_case.h"
#include "linear/trim_linearization.h"
#include "sim/cvode_integrator.h"
#include "sim/input_signals.h"
#include "sim/integrator.h"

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
  std::string out;
};

bool is_angle_name(const std::string& n) {
  return n.rfind("pitch_", 0) == 0 || n == "theta_0TR" || n.rfind("i_TS", 0) == 0;
}

int run(const SimulateOptions& o) {
  const Case c = load_case(o.c.name_or_path, o.c.overrides);
  const Model model = build_model(c);
  const auto& P = c.helicopter;
  const Layout& L = model.layout();
  if (o.integrator == "ida")
    throw CaseError("command line", "--integrator", "ida (SUNDIALS IDA) is not available yet; use cvode, dopri54 or dverk");
  const bool cvode = o.integrator == "cvode";
  const sim::RkMethod method = o.integrator == "dverk" || o.integrator == "verner65" ? sim::RkMethod::kVerner65
                                                                                      : sim::RkMethod::kDormandPrince54;
  IntegrationSettings settings = c.integration;
  if (o.final_time) settings.final_time = *o.final_time;
  if (o.tolerance) settings.tolerance = *o.tolerance;
  if (o.points) settings.output_points = *o.points;
  if (!(settings.final_time > 0.0)) throw CaseError("command line", "--tf", "must be > 0");
  if (!(settings.tolerance > 0.0)) throw CaseError("command line", "--tolint", "must be > 0");
  if (settings.output_points < 2) throw CaseError("command line", "--points", "must be >= 2");

  const trim::FlightCondition flight = flight_condition(o.flight, P, option_speed_kt(o.flight));
  trim::HarmonicBalance hb(model, c.trim, flight);
  apply_holds(o.flight, hb);
  const trim::TrimRun trimmed = trim::run_trim(hb, trim_run_options(o.solver, hb, c.source));
  if (!trimmed.converged) {
    fmt::print(stderr, "rotorad: error: the trim did not converge ({}); no simulation\n",
               trimmed.report.value("message", std::string("not converged")));
    return 1;
  }
  const Eigen::VectorXd X0 = hb.state_at(trimmed.result.V, 0.0);
  std::optional<sim::Simulator> simulator;
  try {
    simulator.emplace(model, settings.selection, X0);
  } catch (const std::invalid_argument& e) {
    throw CaseError(c.source, "integration", e.what());
  }
  const sim::Simulator& s = *simulator;
  std::vector<sim::InputSignal> signals;
  for (const auto& spec : o.inputs) {
    try {
      signals.push_back(sim::parse_input(spec, P.mixer, s.input_names()));
    } catch (const std::invalid_argument& e) {
      throw CaseError("command line", "--input", e.what());
    }
  }
  const auto u = [&](double t) { return sim::control_deltas(signals, P.mixer, s.input_names(), t); };
  try {
    u(0.0);
  } catch (const std::invalid_argument& e) {
    throw CaseError(c.source, "integration", e.what());
  }

  // the nonlinear model, with a progress line on stderr
  const auto t_start = std::chrono::steady_clock::now();
  double next_report = 0.1;
  const sim::OdeRhs f = [&](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
    s.derivative(t, z, u(t), dz);
    if (!dz.allFinite()) throw std::runtime_error(fmt::format("the model state is not finite at t = {} s", t));
    if (t >= next_report * settings.final_time) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      if (wall > 0.5) fmt::print(stderr, "simulate: t = {:.2f} of {:.2f} s ({:.0f} %)\n", t, settings.final_time, 100.0 * next_report);
      while (next_report * settings.final_time <= t) next_report += 0.1;
    }
  };
  sim::RkOptions rk;
  rk.method = method;
  rk.rtol = rk.atol = settings.tolerance;
  const auto grid = sim::output_grid(0.0, settings.final_time, settings.output_points);
  const sim::OdeSolution sol =
      cvode ? sim::cvode_bdf(f, 0.0, s.initial_state(), grid, rk) : sim::integrate(f, 0.0, s.initial_state(), grid, rk);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  // outputs Y at every output time, at the solved accelerations
  const auto names = layout_names(L, false, true, false);
  std::vector<Eigen::VectorXd> Y(sol.t.size());
  Eigen::VectorXd E(L.size_e()), dz;
  for (size_t k = 0; k < sol.t.size(); ++k) {
    Eigen::VectorXd X;
    s.derivative(sol.t[k], sol.z[k], u(sol.t[k]), dz, &X);
    Y[k].resize(L.size_y());
    evaluate<double>(model, sim::Simulator::representation(), X, E, Y[k]);
  }

  // the linearized model (nonrotating, averaged over the period) for the same inputs
  std::vector<Eigen::VectorXd> y_lin;
  if (o.linear) {
    const linear::Linearizer lin(model, settings.selection, linear::Frame::kNonrotating);
    const linear::StateSpace ss = linear::averaged_model(lin, hb, trimmed.result.V, c.linearization.azimuth_points);
    std::vector<int> to_sim(ss.inputs.size());
    for (size_t i = 0; i < ss.inputs.size(); ++i)
      to_sim[i] = static_cast<int>(std::find(s.input_names().begin(), s.input_names().end(), ss.inputs[i].name) -
                                   s.input_names().begin());
    auto du_lin = [&](double t) {
      const Eigen::VectorXd du = u(t);
      Eigen::VectorXd d(ss.inputs.size());
      for (size_t i = 0; i < ss.inputs.size(); ++i) d(i) = du(to_sim[i]);
      return d;
    };
    const sim::OdeRhs fl = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) { dx = ss.A * x + ss.B * du_lin(t); };
    const sim::OdeSolution ls = sim::integrate(fl, 0.0, Eigen::VectorXd::Zero(ss.A.rows()), grid, rk);
    // trim values of the outputs: their average over the first output interval's revolution
    Eigen::VectorXd y_trim = Eigen::VectorXd::Zero(L.size_y());
    const int M = 24;
    for (int m = 0; m < M; ++m) {
      Eigen::VectorXd Yt(L.size_y());
      evaluate<double>(model, sim::Simulator::representation(), hb.state_at(trimmed.result.V, 2.0 * 3.14159265358979323846 * m / M), E, Yt);
      y_trim += Yt / M;
    }
    for (size_t k = 0; k < ls.t.size(); ++k) y_lin.push_back(ss.C.bottomRows(L.ny) * ls.z[k] + ss.D.bottomRows(L.ny) * du_lin(ls.t[k]) + y_trim.tail(L.ny));
  }

  // CSV: time, azimuth, input deltas, states, outputs (and the linear model's fixed outputs)
  std::string csv = "t,psi_deg";
  for (const auto& n : s.input_names()) csv += ",d_" + n + (is_angle_name(n) ? "_deg" : "");
  for (const auto& n : s.state_names()) csv += "," + n;
  for (const auto& n : names.y) csv += "," + n;
  if (o.linear)
    for (int i = 0; i < L.ny; ++i) csv += ",linear_" + names.y[L.y() + i];
  csv += "\n";
  for (size_t k = 0; k < sol.t.size(); ++k) {
    csv += fmt::format("{:.17g},{:.17g}", sol.t[k], s.azimuth(sol.t[k], sol.z[k]) * kDeg);
    const Eigen::VectorXd du = u(sol.t[k]);
    for (int i = 0; i < du.size(); ++i) csv += fmt::format(",{:.17g}", is_angle_name(s.input_names()[i]) ? du(i) * kDeg : du(i));
    for (int i = 0; i < sol.z[k].size(); ++i) csv += fmt::format(",{:.17g}", sol.z[k](i));
    for (int i = 0; i < Y[k].size(); ++i) csv += fmt::format(",{:.17g}", Y[k](i));
    if (o.linear)
      for (int i = 0; i < L.ny; ++i) csv += fmt::format(",{:.17g}", y_lin[k](i));
    csv += "\n";
  }
  nlohmann::json meta;
  meta["case"] = P.name;
  meta["flight"] = {{"airspeed_kt", option_speed_kt(o.flight)}, {"climb_ft_per_min", o.flight.climb_ft_min}};
  meta["trim"] = {{"converged", true}, {"residual_norm", trimmed.result.residual_norm}, {"attitude", trimmed.report["attitude"]}};
  meta["inputs"] = nlohmann::json::array();
  for (const auto& sg : signals) meta["inputs"].push_back({{"spec", sg.description}, {"pilot", sg.pilot}});
  meta["integrator"] = cvode ? "cvode-bdf" : sim::to_string(method);
  meta["final_time"] = settings.final_time;
  meta["tolerance"] = settings.tolerance;
  meta["output_points"] = settings.output_points;
  meta["steps"] = sol.stats.steps;
  meta["rejected_steps"] = sol.stats.rejected;
  meta["model_derivatives"] = sol.stats.rhs_evaluations;
  meta["wall_seconds"] = wall;
  meta["real_time_factor"] = settings.final_time / wall;
  meta["states"] = s.state_names();
  meta["controls"] = s.input_names();
  meta["columns"] = "t (s), psi_deg, d_<control> (deg for angles), states (rad, rad/s, case units), outputs Y, linear_<output> (with --linear)";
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
  cmd->add_option("--integrator", o->integrator, "dopri54 (Dormand-Prince 5(4), default), dverk (Verner 6(5), the seed's), cvode (SUNDIALS BDF, stiff), ida")
      ->check(CLI::IsMember({"dopri54", "dverk", "verner65", "cvode", "ida"}));
  cmd->add_flag("--linear", o->linear, "also the response of the linearized model (added to the trim values)");
  cmd->add_option("--out", o->out, "write the time histories to FILE.csv and the metadata to FILE.json");
  return [o] { return run(*o); };
}

}  // namespace rotorad::cli
