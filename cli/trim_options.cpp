#include "cli/trim_options.h"

#include "core/number_text.h"

#include "core/case_error.h"

#include <cmath>
#include <stdexcept>

namespace rotorad::cli {

namespace {

const char* kCommandLine = "command line";

std::pair<std::string, std::string> split_at(const std::string& text, char sep, const std::string& option) {
  const auto p = text.find(sep);
  if (p == std::string::npos || p == 0 || p + 1 == text.size())
    throw CaseError(kCommandLine, option, "expected NAME" + std::string(1, sep) + "VALUE, got \"" + text + "\"");
  return {text.substr(0, p), text.substr(p + 1)};
}

}  // namespace

double parse_number(const std::string& s, const std::string& option) {
  const auto v = parse_number_text(s);
  if (!v || !std::isfinite(*v)) throw CaseError(kCommandLine, option, "expected a number, got \"" + s + "\"");
  return *v;
}

analysis::NamedValue parse_named_value(const std::string& text, const std::string& option) {
  const auto [name, value] = split_at(text, '=', option);
  return {name, parse_number(value, option)};
}

void add_flight_options(CLI::App* cmd, FlightOptions& o, bool with_speed) {
  if (with_speed) {
    auto* a = cmd->add_option("--speed", o.airspeed_kt,
                              "airspeed along the flight path in knots (nondimensional cases: V / (Omega R))")
                  ->check(finite_number());
    auto* g = cmd->add_option("--ground-speed", o.ground_speed_kt, "horizontal speed over the ground in knots")
                  ->check(finite_number());
    a->excludes(g);
  }
  cmd->add_option("--climb", o.climb_ft_min, "climb rate in ft/min (nondimensional cases: V_z / (Omega R))")
      ->check(finite_number());
  cmd->add_option("--track", o.track_deg, "flight-path direction over the ground, deg from north (default 0)")
      ->check(finite_number());
  cmd->add_option("--wind", o.wind, "wind speed in knots and the direction it blows from, deg: --wind 20 270")
      ->expected(2)
      ->check(finite_number());
  auto* h = cmd->add_option("--heading", o.heading_deg, "nose direction relative to the air-relative path, deg")
                ->check(finite_number());
  auto* b =
      cmd->add_option("--sideslip", o.sideslip_deg, "prescribed body-axis side slip, deg (frees the heading theta_z)")
          ->check(finite_number());
  h->excludes(b);
  cmd->add_option("--turn-rate", o.turn_rate_deg_s, "steady turn rate, deg/s, positive to the right")
      ->check(finite_number());
  cmd->add_option(
      "--hold", o.holds,
      "set a model input the trim does not adjust, NAME=VALUE (deg for angles), e.g. pitch_0=9; repeatable");
}

double option_speed_kt(const FlightOptions& o) {
  return o.airspeed_kt ? *o.airspeed_kt : o.ground_speed_kt ? *o.ground_speed_kt : 0.0;
}

analysis::FlightSpec flight_spec(const FlightOptions& o, double speed_kt) {
  analysis::FlightSpec f;
  f.speed_kt = speed_kt;
  f.ground_speed = o.ground_speed_kt.has_value();
  f.climb_ft_per_min = o.climb_ft_min;
  f.track_deg = o.track_deg;
  if (!o.wind.empty()) f.wind = analysis::Wind{o.wind.at(0), o.wind.at(1)};
  f.heading_offset_deg = o.heading_deg;
  f.sideslip_deg = o.sideslip_deg;
  f.turn_rate_deg_per_s = o.turn_rate_deg_s;
  for (const auto& text : o.holds) f.holds.push_back(parse_named_value(text, "--hold"));
  return f;
}

void add_solver_options(CLI::App* cmd, SolverOptions& o) {
  cmd->add_option("--solver", o.solver,
                  "ipopt (exact sparse Jacobian), hybrid-ad (Powell hybrid, exact Jacobian; default), "
                  "hybrid-fd (Powell hybrid, central differences: the seed's method)")
      ->check(CLI::IsMember(accepted_names<trim::TrimSolver>()));
  cmd->add_option("--objective", o.objective,
                  "with ipopt and more unknowns than equations: none, power (minimum main-rotor power) or "
                  "control-deviation (minimum distance of the controls from --reference)")
      ->check(CLI::IsMember(accepted_names<trim::TrimObjective>()));
  cmd->add_option("--reference", o.references, "reference control for control-deviation, NAME=VALUE (deg for angles)");
  cmd->add_option("--bound", o.bounds, "bound on a trim unknown for ipopt, NAME=LO:HI (deg for angles)");
  cmd->add_flag("--no-stick-bounds", o.no_stick_bounds, "ipopt: do not keep the sticks within 0-100 % of travel");
  cmd->add_option("--tolerance", o.tolerance, "convergence tolerance on max |F| (scaled residuals)")
      ->check(positive_number());
  cmd->add_option("--ipopt-print-level", o.ipopt_print_level, "Ipopt's own output, 0 (none) to 12")
      ->check(CLI::Range(0, 12));
  cmd->add_option("--max-iterations", o.max_iterations,
                  "iteration limit (Ipopt iterations; hybrid: residual evaluations)")
      ->check(positive_number());
}

analysis::TrimOptions trim_options(const FlightOptions& flight, const SolverOptions& o) {
  analysis::TrimOptions r;
  r.flight = flight_spec(flight);
  r.solver = from_name<trim::TrimSolver>(o.solver);
  r.objective = from_name<trim::TrimObjective>(o.objective);
  r.stick_travel_bounds = !o.no_stick_bounds;
  r.ipopt_print_level = o.ipopt_print_level;
  r.tolerance = o.tolerance;
  r.max_iterations = o.max_iterations;
  for (const auto& text : o.references) r.references.push_back(parse_named_value(text, "--reference"));
  for (const auto& text : o.bounds) {
    const auto [name, range] = split_at(text, '=', "--bound");
    const auto [lo, hi] = split_at(range, ':', "--bound");
    r.bounds.push_back({name, parse_number(lo, "--bound"), parse_number(hi, "--bound")});
  }
  return r;
}

}  // namespace rotorad::cli
