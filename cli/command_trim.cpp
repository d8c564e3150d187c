// rotorad trim: harmonic-balance trim of a case at a flight condition (seed eq. 210-216) with
// Ipopt (exact sparse Jacobian; objectives and bounds), Powell's hybrid method with the exact AD
// Jacobian (hybrid-ad, default) or the seed's central differences (hybrid-fd). A trim that does
// not converge is reported with the unsatisfied equations and exit status 1, never as converged.
#include "cli/commands.h"
#include "core/units.h"
#include "cli/trim_options.h"
#include "io/budget_json.h"
#include "io/model_from_case.h"
#include "io/trim_json.h"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace rotorad::cli {

namespace {

struct TrimOptions {
  CaseOptions c;
  FlightOptions flight;
  SolverOptions solver;
  std::string initial;  // a trim JSON to start from
  bool json = false;
  std::string out;
};

int run(const TrimOptions& o) {
  const Case c = load_case(o.c.name_or_path, o.c.overrides);
  const Model model = build_model(c);
  analysis::TrimOptions options = trim_options(o.flight, o.solver);
  if (!o.initial.empty())
    options.initial_unknowns = read_initial_unknowns(o.initial, *analysis::harmonic_balance(c, model, options));
  const analysis::TrimSolution t = analysis::trim(c, model, options);
  analysis::require_point(t, c.source);
  const nlohmann::json j = trim_json(t);
  if (!o.out.empty()) write_output_file(o.out, j.dump(2) + "\n");
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return t.converged() ? 0 : 1;
  }
  fmt::print("trim of {} at {} kt, climb {} ft/min ({}): {}\n", c.helicopter.name, option_speed_kt(o.flight),
             o.flight.climb_ft_min, o.solver.solver, t.converged() ? "CONVERGED" : "NOT CONVERGED");
  fmt::print("  max |residual| {:.3e}, {} iterations, {} model evaluations, {:.3f} s\n", t.result.residual_norm,
             t.result.iterations, t.result.model_evaluations, t.wall_seconds);
  // the text is the typed summary's (the JSON above is written from the same summary)
  const trim::TrimSummary& sm = t.summary;
  for (const auto& ctl : sm.controls) {
    if (ctl.angle)
      fmt::print("  {:<12} {:>12.6f} deg\n", ctl.name, ctl.value * units::kDegPerRad);
    else
      fmt::print("  {:<12} {:>12.6g}\n", ctl.name, ctl.value);
  }
  for (const auto& p : sm.pilot_controls)
    fmt::print("  {:<12} {:>8.2f} % of travel ({:.3f} in){}\n", p.name, p.percent, p.inches,
               p.within_travel ? "" : "  OUTSIDE THE TRAVEL");
  fmt::print("  attitude: roll {:.3f} deg, pitch {:.3f} deg\n", sm.attitude.roll_deg, sm.attitude.pitch_deg);
  fmt::print("  C_T {:.6f}, main-rotor power {:.6g}, tail-rotor power {:.6g}\n", sm.power.thrust_coefficient,
             sm.power.main_rotor, sm.power.tail_rotor);
  if (t.budget) fmt::print("{}", budget_table(*t.budget));
  if (!t.converged()) {
    fmt::print("  {} ({})\n", sm.message, rotorad::to_string(t.status));
    fmt::print("  unsatisfied equations: {}\n", fmt::join(sm.unsatisfied_equations, " "));
  }
  return t.converged() ? 0 : 1;
}

}  // namespace

Runner register_trim(CLI::App& app) {
  auto o = std::make_shared<TrimOptions>();
  CLI::App* cmd = app.add_subcommand("trim", "harmonic-balance trim at a flight condition (seed eq. 210-216)");
  add_case_options(cmd, o->c);
  add_flight_options(cmd, o->flight, true);
  add_solver_options(cmd, o->solver);
  cmd->add_option("--initial", o->initial, "start from the unknowns of an earlier trim's JSON result");
  cmd->add_flag("--json", o->json, "write JSON");
  cmd->add_option("--out", o->out, "also write the JSON result to FILE (atomically)");
  return [o] { return run(*o); };
}

}  // namespace rotorad::cli
