// rotorad simulate: time integration of the nonlinear model (block G, seed eq. 217-224) from its
// trim, in rotating blade coordinates with nonrotating controls, with control inputs as
// perturbations about trim; optionally the response of the linearized model to the same inputs
// (the seed plots both), added to the trim values. CSV time histories plus JSON metadata. With
// the case's [[blocks]], the closed loop of the seed's figure 22 (sim/closed_loop.h).
#include "analysis/simulate.h"
#include "cli/commands.h"
#include "cli/trim_options.h"
#include "io/input_spec.h"
#include "io/model_from_case.h"
#include "io/simulation_output.h"

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace rotorad::cli {

namespace {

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

int run(const SimulateOptions& o) {
  Case c = load_case(o.c.name_or_path, o.c.overrides);
  if (!o.blocks_file.empty()) {
    c.blocks = load_blocks_file(o.blocks_file);
    c.blocks_source = o.blocks_file;
  }
  if (!o.out.empty() && std::filesystem::path(o.out).extension() != ".csv")
    throw CaseError(o.out, "--out", "the time histories are written as .csv");
  const Model model = build_model(c);
  analysis::SimulateOptions so;
  so.trim = trim_options(o.flight, o.solver);
  so.trim.rotor_speed_dof = o.rotor_speed_dof;
  for (const auto& text : o.inputs) so.inputs.push_back(parse_input_spec(text));
  so.final_time = o.final_time;
  so.tolerance = o.tolerance;
  so.output_points = o.points;
  so.integrator = from_name<analysis::Integrator>(o.integrator);
  so.linear = o.linear;
  so.open_loop = o.open_loop;
  // a progress line on stderr for runs longer than half a second
  const auto t_start = std::chrono::steady_clock::now();
  double next_report = 0.1;
  so.progress = [&](double t, double tf) {
    if (t >= next_report * tf) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      if (wall > 0.5) fmt::print(stderr, "simulate: t = {:.2f} of {:.2f} s ({:.0f} %)\n", t, tf, 100.0 * next_report);
      while (next_report * tf <= t) next_report += 0.1;
    }
  };
  const analysis::Simulation sim = analysis::simulate(c, model, so);
  for (const auto& w : sim.warnings) fmt::print(stderr, "rotorad: warning: {}\n", w);
  const std::string csv = simulation_csv(sim);
  if (o.out.empty()) {
    std::cout << csv;
    return 0;
  }
  write_output_file(o.out, csv);
  write_output_file(std::filesystem::path(o.out).replace_extension(".json").string(),
                    simulation_json(sim).dump(2) + "\n");
  fmt::print(stderr, "simulate: {} s of {} in {:.3f} s ({:.0f}x real time), {} steps; wrote {}\n", sim.final_time,
             c.helicopter.name, sim.wall_seconds, sim.final_time / sim.wall_seconds, sim.steps, o.out);
  return 0;
}

}  // namespace

Runner register_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd =
      app.add_subcommand("simulate", "time integration of the nonlinear model from trim (seed eq. 217-224)");
  add_case_options(cmd, o->c);
  add_flight_options(cmd, o->flight, true);
  add_solver_options(cmd, o->solver);
  cmd->add_option("--input", o->inputs,
                  "control input about trim, e.g. collective:step:1in@0.5s, longitudinal:doublet:1in@1+0.5, "
                  "pitch_1s:ramp:0.5deg@1+2, pedal:sweep:0.5in@1+10:0.1-2, lateral:csv:FILE; repeatable");
  cmd->add_option("--tf", o->final_time, "final time, s (default: the case's integration.final_time)")
      ->check(positive_number());
  cmd->add_option("--tolint", o->tolerance, "integrator tolerance TOLINT (default: the case's integration.tolerance)")
      ->check(positive_number());
  cmd->add_option("--points", o->points, "output points NPTINT (default: the case's)")->check(positive_number());
  cmd->add_option(
         "--integrator", o->integrator,
         "dopri54 (Dormand-Prince 5(4), default), dverk (Verner 6(5), the seed's), cvode (SUNDIALS CVODE BDF, "
         "stiff), ida (SUNDIALS IDA BDF on the implicit form E = 0, the exact AD iteration matrix in open loop)")
      ->check(CLI::IsMember(accepted_names<analysis::Integrator>()));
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
