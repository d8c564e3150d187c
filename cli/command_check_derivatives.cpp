// rotorad check-derivatives: AD Jacobians against central differences for every block of X,
// with per-block differences, the worst entry and wall times. Exit status 1 when AD and the
// differences disagree beyond the differences' truncation error.
#include "ad/derivative_check.h"
#include "analysis/trim.h"
#include "cli/commands.h"
#include "io/model_from_case.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace rotorad::cli {

namespace {

struct CheckOptions {
  CaseOptions c;
  std::string at = "random";
  unsigned seed = 1;
  double speed = 0.0;  // for --at trim, in the case's velocity unit
  bool json = false;
  bool nonrotating = false;
};

int run_check(const CheckOptions& o) {
  const Case c = load_case(o.c.name_or_path, o.c.overrides);
  const Model model = build_model(c);
  Representation rep;
  rep.rotor_nonrotating = rep.controls_nonrotating = rep.outputs_nonrotating = o.nonrotating;
  Eigen::VectorXd X;
  if (o.at == "rest") {
    X = rest_state(model);
  } else if (o.at == "random") {
    X = random_state(model, o.seed, 0.08);
  } else {  // trim: harmonic balance with the case's trim selection, blade 1 at psi = 0
    if (!std::isfinite(o.speed)) throw CaseError("command line", "--speed", "must be a finite speed");
    analysis::TrimOptions to;
    to.flight.speed_kt = o.speed / analysis::knots_to_case(c.helicopter, 1.0);  // --speed is in case units
    const analysis::TrimSolution t = analysis::trim(c, model, to);
    analysis::require_converged(t, c.source, "no derivatives checked");
    const trim::HarmonicBalance& hb = *t.balance;
    X = hb.state_at(t.result.V, 0.0);
    rep.controls_nonrotating = true;  // the trim's controls are multiblade components
    if (o.nonrotating) {
      throw CaseError(c.source, "--nonrotating",
                      "not available with --at trim (the trim state is in rotating blade coordinates)");
    }
  }
  const ad::DerivativeCheck r = ad::check_derivatives(model, rep, X);
  if (o.json) {
    nlohmann::json j;
    j["case"] = c.helicopter.name;
    j["at"] = o.at;
    j["representation"] = o.nonrotating ? "nonrotating" : "rotating";
    j["agrees"] = r.agrees();
    for (const auto& b : r.blocks)
      j["blocks"].push_back({{"block", ad::block_name(b.block)},
                             {"columns", b.columns},
                             {"max_abs_difference", b.max_abs_difference},
                             {"max_rel_difference", b.max_rel_difference},
                             {"worst_entry", b.worst_entry},
                             {"disagreements", b.disagreements},
                             {"seconds_ad", b.seconds_ad},
                             {"seconds_central_difference", b.seconds_fd}});
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print("case {} at {} ({} blade coordinates): AD against central differences\n", c.helicopter.name, o.at,
               o.nonrotating ? "nonrotating" : "rotating");
    fmt::print("{:<8} {:>5} {:>12} {:>12} {:>6} {:>10} {:>10}  {}\n", "block", "cols", "max |diff|", "max rel", "bad",
               "AD [ms]", "FD [ms]", "worst entry");
    for (const auto& b : r.blocks)
      fmt::print("{:<8} {:>5} {:>12.3e} {:>12.3e} {:>6} {:>10.3f} {:>10.3f}  {}\n", ad::block_name(b.block), b.columns,
                 b.max_abs_difference, b.max_rel_difference, b.disagreements, 1e3 * b.seconds_ad, 1e3 * b.seconds_fd,
                 b.worst_entry);
    fmt::print("{}\n", r.agrees() ? "AD and central differences agree to the differences' truncation error"
                                  : "DISAGREEMENT beyond the truncation error of the differences");
  }
  return r.agrees() ? 0 : 1;
}

}  // namespace

Runner register_check_derivatives(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd =
      app.add_subcommand("check-derivatives", "AD Jacobians against central differences for every block of X");
  add_case_options(cmd, o->c);
  cmd->add_option("--speed", o->speed, "airspeed for --at trim (case velocity unit, default 0)")
      ->check(finite_number());
  cmd->add_option("--at", o->at, "where: rest, random, or trim (harmonic balance of the case's trim selection)")
      ->check(CLI::IsMember({"rest", "random", "trim"}));
  cmd->add_option("--seed", o->seed, "seed of the random state");
  cmd->add_flag("--json", o->json, "write JSON");
  cmd->add_flag("--nonrotating", o->nonrotating, "blade quantities in multiblade coordinates");
  return [o] { return run_check(*o); };
}

}  // namespace rotorad::cli
