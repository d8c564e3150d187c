// rotorad linearize: the exact linear model of a case about its trim (seed eq. 225-226, 231-240):
// at a blade azimuth or averaged over the fundamental period, in rotating or nonrotating rotor
// coordinates, optionally reduced to quasi-static rotor and inflow or to the 8-state body model,
// with the eigen-analysis, or closed with the case's [[blocks]]. A trim that does not converge
// gives no model (exit 1).
#include "cli/commands.h"
#include "cli/linear_output.h"
#include "cli/trim_options.h"
#include "io/budget_json.h"
#include "io/model_from_case.h"
#include "linear/frequency_response.h"
#include "linear/modes.h"
#include "linear/reduced_models.h"
#include "linear/trim_linearization.h"
#include "trim/moment_budget.h"
#include "sim/closed_loop.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

namespace rotorad::cli {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct LinearizeOptions {
  CaseOptions c;
  FlightOptions flight;
  SolverOptions solver;
  std::string frame = "nonrotating";
  std::optional<double> azimuth_deg;
  std::string reduce = "none";
  std::string derivatives = "ad";
  std::string inputs = "auto";
  std::vector<std::string> bode;            // INPUT:OUTPUT
  std::vector<double> bode_range{0.1, 100.0};  // rad/s
  int bode_points = 200;
  bool json = false;
  bool closed_loop = false;
  std::string blocks_file;
  std::string out;
};

int run(const LinearizeOptions& o) {
  Case c = load_case(o.c.name_or_path, o.c.overrides);
  if (!o.blocks_file.empty()) c.blocks = load_blocks_file(o.blocks_file);
  const std::string& blocks_source = o.blocks_file.empty() ? c.source : o.blocks_file;  // for wiring errors
  const Model model = build_model(c);
  const auto& P = c.helicopter;
  const trim::FlightCondition flight = flight_condition(o.flight, P, option_speed_kt(o.flight));
  trim::HarmonicBalance hb(model, c.trim, flight);
  apply_holds(o.flight, hb);
  const trim::TrimRun trimmed = trim::run_trim(hb, trim_run_options(o.solver, hb, c.source));
  if (!trimmed.converged) {
    fmt::print(stderr, "rotorad: error: the trim did not converge ({}); no linear model\n",
               trimmed.report.value("message", std::string("not converged")));
    return 1;
  }
  const linear::Frame frame = o.frame == "rotating" ? linear::Frame::kRotating : linear::Frame::kNonrotating;
  std::optional<linear::Linearizer> lin;
  try {
    lin.emplace(model, c.linearization.selection, frame);
  } catch (const std::invalid_argument& e) {
    throw CaseError(c.source, "linearization", e.what());
  }
  const linear::Derivatives d = o.derivatives == "fd" ? linear::Derivatives::kCentralDifference : linear::Derivatives::kAD;
  const double step = c.linearization.perturbation;
  const auto t0 = std::chrono::steady_clock::now();
  linear::StateSpace ss = [&] {
    try {
      return o.azimuth_deg ? linear::linearize_trim(*lin, hb, trimmed.result.V, *o.azimuth_deg * kPi / 180.0, d, step)
                           : linear::averaged_model(*lin, hb, trimmed.result.V, c.linearization.azimuth_points, d, step);
    } catch (const linear::SingularMassMatrix& e) {
      throw CaseError(c.source, "linearization", e.what());
    }
  }();
  // the closed loop of the case's [[blocks]] (seed figure 22) around G's model, the blocks
  // linearized exactly at their initial conditions (figure 23) from the trim at the azimuth
  nlohmann::json closed_loop_json;
  if (o.closed_loop) {
    if (o.reduce != "none" || o.inputs == "pilot")
      throw CaseError("command line", "--closed-loop", "works on the full model (no --reduce, no --inputs pilot)");
    if (c.blocks.empty()) throw CaseError(c.source, "blocks", "--closed-loop needs [[blocks]] in the case or --blocks FILE");
    const Eigen::VectorXd X = linear::trim_point(*lin, hb, trimmed.result.V, o.azimuth_deg ? *o.azimuth_deg * kPi / 180.0 : 0.0);
    Eigen::VectorXd E(model.layout().size_e()), Y(model.layout().size_y());
    evaluate<double>(model, lin->representation(), X, E, Y);
    try {
      const sim::BlockWiring w(sim::block_diagram(c.blocks), sim::plant_signals(ss));
      Eigen::VectorXd u_G0(ss.inputs.size());
      for (size_t j = 0; j < ss.inputs.size(); ++j) u_G0(j) = X(lin->input_indices()[j]);
      const sim::BlockInitialConditions ic =
          sim::block_initial_conditions(w, u_G0, sim::sensed_signals(w, lin->state_of(X), Y));
      ss = sim::closed_loop_model(ss, w, ic);
      closed_loop_json = {{"commands", w.command_names()},
                          {"command_trim_values", std::vector<double>(ic.u_P.data(), ic.u_P.data() + ic.u_P.size())},
                          {"block_states", w.state_names()},
                          {"block_initial_states", std::vector<double>(ic.x_blocks.data(), ic.x_blocks.data() + ic.x_blocks.size())}};
    } catch (const std::invalid_argument& e) {
      throw CaseError(blocks_source, "blocks", e.what());
    } catch (const std::runtime_error& e) {
      fmt::print(stderr, "rotorad: error: {}; no closed-loop model\n", e.what());
      return 1;
    }
  }
  const bool pilot = !o.closed_loop && (o.inputs == "pilot" || (o.inputs == "auto" && o.reduce == "body8" && !P.mixer.empty()));
  if (o.inputs == "pilot" && P.mixer.empty())
    throw CaseError(c.source, "mixer", "--inputs pilot needs a [mixer] in the case");
  if (pilot) ss = linear::with_pilot_inputs(ss, P.mixer);
  if (o.reduce != "none") ss = linear::quasi_static(ss);
  if (o.reduce == "body8") {
    try {
      ss = linear::body8(ss);
    } catch (const std::invalid_argument& e) {
      throw CaseError(c.source, "linearization", e.what());
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto modes = linear::modes(ss, P.rotor.omega * P.rotor.radius);

  nlohmann::json j = state_space_json(ss, modes);
  j["case"] = P.name;
  j["flight"] = {{"airspeed_kt", option_speed_kt(o.flight)}, {"climb_ft_per_min", o.flight.climb_ft_min}};
  j["trim"] = {{"converged", true}, {"residual_norm", trimmed.result.residual_norm},
               {"solver", o.solver.solver}, {"attitude", trimmed.report["attitude"]},
               {"budget", budget_json(trim::moment_budget(hb, trimmed.result.V))}};
  j["derivatives"] = o.derivatives;
  j["reduce"] = o.reduce;
  j["averaged_over_points"] = o.azimuth_deg ? nlohmann::json(nullptr) : nlohmann::json(c.linearization.azimuth_points);
  j["azimuth_deg"] = o.azimuth_deg ? nlohmann::json(*o.azimuth_deg) : nlohmann::json(nullptr);
  j["time_unit"] = P.units == UnitSystem::kNondimensional ? "1/Omega" : "s";
  j["wall_seconds"] = wall;
  if (o.closed_loop) j["closed_loop"] = closed_loop_json;
  if (!o.bode.empty()) {
    if (o.bode_range.size() != 2 || !(o.bode_range[0] > 0.0) || !(o.bode_range[1] > o.bode_range[0]))
      throw CaseError("command line", "--bode-range", "expected LO HI with 0 < LO < HI (rad/s)");
    const auto omega = linear::log_frequencies(o.bode_range[0], o.bode_range[1], o.bode_points);
    j["frequency_response"] = nlohmann::json::array();
    for (const std::string& pair : o.bode) {
      const auto colon = pair.find(':');
      if (colon == std::string::npos)
        throw CaseError("command line", "--bode", "expected INPUT:OUTPUT, got \"" + pair + "\"");
      linear::FrequencyResponse fr;
      try {
        fr = linear::frequency_response(ss, pair.substr(0, colon), pair.substr(colon + 1), omega);
      } catch (const std::invalid_argument& e) {
        throw CaseError("command line", "--bode", e.what());
      }
      j["frequency_response"].push_back({{"input", fr.input}, {"output", fr.output}, {"omega", fr.omega},
                                         {"magnitude_db", fr.magnitude_db}, {"phase_deg", fr.phase_deg}});
    }
  }
  if (!o.out.empty()) write_linear_output(o.out, j, ss);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print("linear model of {} at {} kt ({} frame, {}, {}): {} states, {} inputs, {} outputs ({:.3f} s)\n", P.name,
             option_speed_kt(o.flight), ss.frame,
             o.azimuth_deg ? fmt::format("azimuth {} deg", *o.azimuth_deg)
                           : fmt::format("averaged over {} azimuths", c.linearization.azimuth_points),
             o.reduce == "none" ? "full" : o.reduce, ss.states.size(), ss.inputs.size(), ss.outputs.size(), wall);
  fmt::print("  {:>14} {:>14} {:>12} {:>9}  {}\n", "real", "imag", "frequency", "damping", "dominant state");
  for (const auto& m : modes)
    fmt::print("  {:>14.6g} {:>14.6g} {:>12.6g} {:>9.4f}  {}\n", m.eigenvalue.real(), m.eigenvalue.imag(), m.frequency,
               m.damping, m.label);
  return 0;
}

}  // namespace

Runner register_linearize(CLI::App& app) {
  auto o = std::make_shared<LinearizeOptions>();
  CLI::App* cmd = app.add_subcommand("linearize", "exact linear model about the trim (seed eq. 225-240)");
  add_case_options(cmd, o->c);
  add_flight_options(cmd, o->flight, true);
  add_solver_options(cmd, o->solver);
  cmd->add_option("--frame", o->frame, "rotor coordinates: nonrotating (multiblade, default) or rotating")
      ->check(CLI::IsMember({"nonrotating", "rotating"}));
  cmd->add_option("--azimuth", o->azimuth_deg,
                  "blade-1 azimuth of the operating point, deg (default: the average over the fundamental period)");
  cmd->add_option("--reduce", o->reduce, "none, quasi-static (rotor and inflow, eq. 233-238) or body8 (eq. 239-240)")
      ->check(CLI::IsMember({"none", "quasi-static", "body8"}));
  cmd->add_option("--derivatives", o->derivatives, "ad (exact, default) or fd (the seed's central differences)")
      ->check(CLI::IsMember({"ad", "fd"}));
  cmd->add_option("--inputs", o->inputs,
                  "controls (blade and fixed controls, rad), pilot (the mixer's stick inches) or auto (pilot for body8)")
      ->check(CLI::IsMember({"auto", "controls", "pilot"}));
  cmd->add_option("--bode", o->bode, "frequency response of INPUT:OUTPUT (names as in the model), repeatable");
  cmd->add_option("--bode-range", o->bode_range, "frequency range LO HI in rad per time unit (default 0.1 100)")
      ->expected(2);
  cmd->add_option("--bode-points", o->bode_points, "log-spaced frequencies (default 200)")->check(CLI::Range(2, 100000));
  cmd->add_flag("--closed-loop", o->closed_loop,
                "close the loop of the case's [[blocks]] (P, A, S, C) around the model: states G's and the blocks', "
                "inputs the commands, outputs G's and the driven controls");
  cmd->add_option("--blocks", o->blocks_file,
                  "with --closed-loop: a TOML file of [[blocks]] (a control system kept apart from the case) replacing the case's");
  cmd->add_flag("--json", o->json, "write JSON");
  cmd->add_option("--out", o->out, "also write the model to FILE.json, FILE.mat (MATLAB/Octave) or FILE.csv");
  return [o] { return run(*o); };
}

}  // namespace rotorad::cli
