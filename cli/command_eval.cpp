// rotorad eval: the equations E and outputs Y at one input X, in full precision.
#include "cli/commands.h"
#include "ad/jacobian.h"
#include "core/case_error.h"
#include "io/model_from_case.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace rotorad::cli {

namespace {

struct EvalOptions {
  CaseOptions c;
  std::string state_file;
  bool at_rest = false;
  bool json = false;
  bool nonrotating = false;
};

int run_eval(const EvalOptions& o) {
  const Case c = load_case(o.c.name_or_path, o.c.overrides);
  const Model model = build_model(c);
  const Layout& L = model.layout();
  Representation rep;
  rep.rotor_nonrotating = rep.controls_nonrotating = rep.outputs_nonrotating = o.nonrotating;
  const Eigen::VectorXd X = o.at_rest ? rest_state(model) : read_state_file(o.state_file, model, rep);
  Eigen::VectorXd E, Y;
  RotorSummary<double> s;
  ad::evaluate_double(model, rep, X, E, Y, &s);
  const auto names = layout_names(L, rep.rotor_nonrotating, rep.controls_nonrotating, rep.outputs_nonrotating);
  // a state the model cannot evaluate is the state file's fault (or, at rest, the case's)
  const auto not_finite = [&](const std::string& what) {
    throw CaseError(o.at_rest ? c.source : o.state_file, "",
                    "the model evaluates to a non-finite " + what + (o.at_rest ? " at rest" : " at this state") +
                        ": a value lies outside what the model can evaluate (docs/case-format.md, physical ranges)");
  };
  for (int i = 0; i < E.size(); ++i)
    if (!std::isfinite(E(i))) not_finite("equation " + names.e[i]);
  for (int i = 0; i < Y.size(); ++i)
    if (!std::isfinite(Y(i))) not_finite("output " + names.y[i]);

  // A tail-rotor solve that did not converge is never used silently (exit status 1).
  const bool tail_ok = s.tail_rotor_converged;
  if (!tail_ok)
    fmt::print(stderr, "rotorad: error: the tail-rotor inflow/flapping solve did not converge (residual {:.3g})\n",
               s.tail_rotor_residual);
  if (o.json) {
    nlohmann::json j;
    j["case"] = c.helicopter.name;
    j["representation"] = o.nonrotating ? "nonrotating" : "rotating";
    nlohmann::json jx = nlohmann::json::object(), je = nlohmann::json::object(), jy = nlohmann::json::object();
    for (int i = 0; i < X.size(); ++i) jx[names.x[i]] = X(i);
    for (int i = 0; i < E.size(); ++i) je[names.e[i]] = E(i);
    for (int i = 0; i < Y.size(); ++i) jy[names.y[i]] = Y(i);
    j["X"] = jx;
    j["E"] = je;
    j["Y"] = jy;
    j["rotor"] = {{"thrust_coefficient", s.thrust_coefficient},
                  {"advance_ratio", s.advance_ratio},
                  {"inflow_ratio", s.inflow_ratio},
                  {"shaft_torque", s.shaft_torque},
                  {"aerodynamic_torque", s.aerodynamic_torque}};
    if (model.has_tail_rotor())
      j["tail_rotor"] = {{"thrust", s.tail_rotor_thrust},
                         {"torque", s.tail_rotor_torque},
                         {"thrust_coefficient", s.tail_rotor_thrust_coefficient},
                         {"inflow_ratio", s.tail_rotor_inflow},
                         {"converged", s.tail_rotor_converged},
                         {"residual", s.tail_rotor_residual}};
    std::cout << j.dump(2) << "\n";
    return tail_ok ? 0 : 1;
  }
  fmt::print("case {} at {} ({} blade coordinates)\n", c.helicopter.name, o.at_rest ? "rest" : o.state_file,
             o.nonrotating ? "nonrotating" : "rotating");
  fmt::print("equations E:\n");
  for (int i = 0; i < E.size(); ++i) fmt::print("  {:<24} {:>25.17g}\n", names.e[i], E(i));
  fmt::print("outputs Y:\n");
  for (int i = 0; i < Y.size(); ++i) fmt::print("  {:<24} {:>25.17g}\n", names.y[i], Y(i));
  fmt::print("rotor: C_T {:.17g}  mu {:.17g}  lambda {:.17g}  shaft torque {:.17g}\n", s.thrust_coefficient,
             s.advance_ratio, s.inflow_ratio, s.shaft_torque);
  if (model.has_tail_rotor())
    fmt::print("tail rotor: thrust {:.17g}  torque {:.17g}  C_T {:.17g}  lambda {:.17g}  {}\n", s.tail_rotor_thrust,
               s.tail_rotor_torque, s.tail_rotor_thrust_coefficient, s.tail_rotor_inflow,
               s.tail_rotor_converged ? "converged" : "NOT CONVERGED");
  return tail_ok ? 0 : 1;
}

}  // namespace

Runner register_eval(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "equations E and outputs Y at an input X (full precision)");
  add_case_options(cmd, o->c);
  auto* state = cmd->add_option("--state", o->state_file, "JSON file {\"values\": {name: value}} or {\"X\": [...]}");
  auto* rest = cmd->add_flag("--at-rest", o->at_rest, "fuselage at rest, blades undeflected, rotor at nominal speed");
  state->excludes(rest);
  rest->excludes(state);
  cmd->add_flag("--json", o->json, "write JSON");
  cmd->add_flag("--nonrotating", o->nonrotating, "blade inputs and outputs in multiblade coordinates");
  cmd->callback([o, cmd] {
    if (o->state_file.empty() && !o->at_rest)
      throw CLI::ValidationError("eval", "one of --state FILE or --at-rest is required");
  });
  return [o] { return run_eval(*o); };
}

}  // namespace rotorad::cli
