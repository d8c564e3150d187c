// rotorad trim: harmonic-balance trim of a case at a flight condition (seed eq. 210-216) with
// Ipopt (exact sparse Jacobian; objectives and bounds), Powell's hybrid method with the exact AD
// Jacobian (hybrid-ad, default) or the seed's central differences (hybrid-fd). A trim that does
// not converge is reported with the unsatisfied equations and exit status 1, never as converged.
#include "cli/commands.h"
#include "cli/trim_options.h"
#include "io/atomic_file.h"
#include "io/budget_json.h"
#include "io/model_from_case.h"
#include "trim/moment_budget.h"
#include "trim/trim_report.h"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <fstream>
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

Eigen::VectorXd read_initial(const std::string& path, const trim::HarmonicBalance& hb) {
  std::ifstream in(path);
  if (!in) throw CaseError(path, "--initial", "cannot open file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw CaseError(path, "--initial", std::string("not valid JSON: ") + e.what());
  }
  std::string why;
  const auto V = trim::unknowns_from_report(hb, j, &why);
  if (!V) throw CaseError(path, "unknowns", "cannot start from this trim: " + why);
  return *V;
}

int run(const TrimOptions& o) {
  const Case c = load_case(o.c.name_or_path, o.c.overrides);
  const Model model = build_model(c);
  const auto& P = c.helicopter;
  const trim::FlightCondition flight = flight_condition(o.flight, P, option_speed_kt(o.flight));
  trim::HarmonicBalance hb(model, c.trim, flight);
  apply_holds(o.flight, hb);
  const trim::TrimRunOptions run_options = trim_run_options(o.solver, hb, c.source);
  std::optional<Eigen::VectorXd> V0;
  if (!o.initial.empty()) V0 = read_initial(o.initial, hb);
  const trim::TrimRun run = trim::run_trim(hb, run_options, V0 ? &*V0 : nullptr);
  if (run.result.V.size() == 0) throw CaseError(c.source, "trim", run.result.message);

  nlohmann::json j;
  j["case"] = P.name;
  j["flight"] = flight_json(o.flight);
  j["objective"] = o.solver.objective;
  j.update(run.report);
  const trim::MomentBudget budget = trim::moment_budget(hb, run.result.V);  // loads by component
  j["budget"] = budget_json(budget);
  if (!o.out.empty()) {
    try {
      write_file_atomically(o.out, j.dump(2) + "\n");
    } catch (const std::exception& e) {
      throw CaseError(o.out, "--out", std::string("cannot write file: ") + e.what());
    }
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return run.converged ? 0 : 1;
  }
  fmt::print("trim of {} at {} kt, climb {} ft/min ({}): {}\n", P.name, option_speed_kt(o.flight),
             o.flight.climb_ft_min, o.solver.solver, run.converged ? "CONVERGED" : "NOT CONVERGED");
  fmt::print("  max |residual| {:.3e}, {} iterations, {} model evaluations, {:.3f} s\n", run.result.residual_norm,
             run.result.iterations, run.result.model_evaluations, run.wall_seconds);
  for (const auto& ctl : j["controls"]) {
    if (ctl.contains("deg"))
      fmt::print("  {:<12} {:>12.6f} deg\n", ctl["name"].get<std::string>(), ctl["deg"].get<double>());
    else
      fmt::print("  {:<12} {:>12.6g}\n", ctl["name"].get<std::string>(), ctl["value"].get<double>());
  }
  if (j.contains("pilot_controls"))
    for (const auto& p : j["pilot_controls"])
      fmt::print("  {:<12} {:>8.2f} % of travel ({:.3f} in){}\n", p["name"].get<std::string>(),
                 p["percent"].get<double>(), p["inches"].get<double>(),
                 p["within_travel"].get<bool>() ? "" : "  OUTSIDE THE TRAVEL");
  fmt::print("  attitude: roll {:.3f} deg, pitch {:.3f} deg\n", j["attitude"]["roll_deg"].get<double>(),
             j["attitude"]["pitch_deg"].get<double>());
  fmt::print("  C_T {:.6f}, main-rotor power {:.6g}, tail-rotor power {:.6g}\n",
             j["power"]["thrust_coefficient"].get<double>(), j["power"]["main_rotor"].get<double>(),
             j["power"]["tail_rotor"].get<double>());
  fmt::print("{}", budget_table(budget));
  if (!run.converged) {
    fmt::print("  {}\n", j["message"].get<std::string>());
    fmt::print("  unsatisfied equations: {}\n", fmt::join(j["unsatisfied_equations"].get<std::vector<std::string>>(), " "));
  }
  return run.converged ? 0 : 1;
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
