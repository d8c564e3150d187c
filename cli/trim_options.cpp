#include "cli/trim_options.h"

#include "core/layout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotorad::cli {

namespace {

constexpr double kRad = 3.14159265358979323846 / 180.0;
const char* kCommandLine = "command line";

// Angles (controls, attitudes) are given in degrees on the command line.
bool is_angle(const std::string& name) {
  if (name.size() > 4 && name.compare(name.size() - 4, 4, "_dot") == 0) return false;
  return name.rfind("pitch_", 0) == 0 || name.rfind("theta_", 0) == 0 || name.rfind("i_TS", 0) == 0;
}

std::pair<std::string, std::string> split_at(const std::string& text, char sep, const std::string& option) {
  const auto p = text.find(sep);
  if (p == std::string::npos || p == 0 || p + 1 == text.size())
    throw CaseError(kCommandLine, option, "expected NAME" + std::string(1, sep) + "VALUE, got \"" + text + "\"");
  return {text.substr(0, p), text.substr(p + 1)};
}

double parse_number(const std::string& s, const std::string& option) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw CaseError(kCommandLine, option, "expected a number, got \"" + s + "\"");
  }
}

void require_unknown(const trim::HarmonicBalance& hb, const std::string& name, const std::string& option) {
  const auto& names = hb.unknown_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw CaseError(kCommandLine, option, "\"" + name + "\" is not a trim unknown; the unknowns are " + list);
  }
}

}  // namespace

double knots_to_case(const HelicopterParameters& P, double kt) {
  switch (P.units) {
    case UnitSystem::kFtSlugS: return kt * 1.6878098571;
    case UnitSystem::kSI: return kt * 0.5144444444;
    case UnitSystem::kNondimensional: return kt * P.rotor.omega * P.rotor.radius;
  }
  return kt;
}

double ft_min_to_case(const HelicopterParameters& P, double fpm) {
  switch (P.units) {
    case UnitSystem::kFtSlugS: return fpm / 60.0;
    case UnitSystem::kSI: return fpm * 0.3048 / 60.0;
    case UnitSystem::kNondimensional: return fpm * P.rotor.omega * P.rotor.radius;
  }
  return fpm;
}

void add_flight_options(CLI::App* cmd, FlightOptions& o, bool with_speed) {
  if (with_speed) {
    auto* a = cmd->add_option("--speed", o.airspeed_kt,
                              "airspeed along the flight path in knots (nondimensional cases: V / (Omega R))");
    auto* g = cmd->add_option("--ground-speed", o.ground_speed_kt, "horizontal speed over the ground in knots");
    a->excludes(g);
  }
  cmd->add_option("--climb", o.climb_ft_min, "climb rate in ft/min (nondimensional cases: V_z / (Omega R))");
  cmd->add_option("--track", o.track_deg, "flight-path direction over the ground, deg from north (default 0)");
  cmd->add_option("--wind", o.wind, "wind speed in knots and the direction it blows from, deg: --wind 20 270")
      ->expected(2);
  auto* h = cmd->add_option("--heading", o.heading_deg, "nose direction relative to the air-relative path, deg");
  auto* b = cmd->add_option("--sideslip", o.sideslip_deg,
                            "prescribed body-axis side slip, deg (frees the heading theta_z)");
  h->excludes(b);
  cmd->add_option("--turn-rate", o.turn_rate_deg_s, "steady turn rate, deg/s, positive to the right");
  cmd->add_option("--hold", o.holds,
                  "set a model input the trim does not adjust, NAME=VALUE (deg for angles), e.g. pitch_0=9; repeatable");
}

void apply_holds(const FlightOptions& o, trim::HarmonicBalance& hb) {
  for (const auto& text : o.holds) {
    const auto [name, value] = split_at(text, '=', "--hold");
    const int xi = trim::input_index(hb.model().layout(), name);
    if (xi < 0) throw CaseError(kCommandLine, "--hold", "\"" + name + "\" is not a model input");
    const double v = parse_number(value, "--hold");
    try {
      hb.hold(xi, is_angle(name) ? v * kRad : v);
    } catch (const std::invalid_argument& e) {
      throw CaseError(kCommandLine, "--hold", name + ": " + e.what());
    }
  }
}

nlohmann::json flight_json(const FlightOptions& f) {
  nlohmann::json j;
  if (f.ground_speed_kt) j["ground_speed_kt"] = *f.ground_speed_kt;
  else j["airspeed_kt"] = option_speed_kt(f);
  j["climb_ft_per_min"] = f.climb_ft_min;
  j["track_deg"] = f.track_deg;
  if (!f.wind.empty()) j["wind"] = {{"speed_kt", f.wind[0]}, {"from_deg", f.wind[1]}};
  if (f.sideslip_deg) j["sideslip_deg"] = *f.sideslip_deg;
  else j["heading_offset_deg"] = f.heading_deg;
  j["turn_rate_deg_per_s"] = f.turn_rate_deg_s;
  return j;
}

double option_speed_kt(const FlightOptions& o) {
  return o.airspeed_kt ? *o.airspeed_kt : o.ground_speed_kt ? *o.ground_speed_kt : 0.0;
}

trim::FlightCondition flight_condition(const FlightOptions& o, const HelicopterParameters& P, double speed_kt) {
  trim::FlightCondition f;
  f.speed_kind = o.ground_speed_kt ? trim::FlightCondition::Speed::kGroundSpeed : trim::FlightCondition::Speed::kAirspeed;
  f.speed = knots_to_case(P, speed_kt);
  f.climb_rate = ft_min_to_case(P, o.climb_ft_min);
  f.track = o.track_deg * kRad;
  if (!o.wind.empty()) {
    f.wind_speed = knots_to_case(P, o.wind.at(0));
    f.wind_from = o.wind.at(1) * kRad;
  }
  f.heading_offset = o.heading_deg * kRad;
  if (o.sideslip_deg) f.sideslip = *o.sideslip_deg * kRad;
  f.turn_rate = o.turn_rate_deg_s * kRad;
  try {
    trim::validate(f);
  } catch (const std::invalid_argument& e) {
    throw CaseError(kCommandLine, "flight condition", e.what());
  }
  return f;
}

void add_solver_options(CLI::App* cmd, SolverOptions& o) {
  cmd->add_option("--solver", o.solver,
                  "ipopt (exact sparse Jacobian), hybrid-ad (Powell hybrid, exact Jacobian; default), "
                  "hybrid-fd (Powell hybrid, central differences: the seed's method)")
      ->check(CLI::IsMember({"hybrid-ad", "hybrid-fd", "ipopt"}));
  cmd->add_option("--objective", o.objective,
                  "with ipopt and more unknowns than equations: none, power (minimum main-rotor power) or "
                  "control-deviation (minimum distance of the controls from --reference)")
      ->check(CLI::IsMember({"none", "power", "control-deviation"}));
  cmd->add_option("--reference", o.references, "reference control for control-deviation, NAME=VALUE (deg for angles)");
  cmd->add_option("--bound", o.bounds, "bound on a trim unknown for ipopt, NAME=LO:HI (deg for angles)");
  cmd->add_flag("--no-stick-bounds", o.no_stick_bounds, "ipopt: do not keep the sticks within 0-100 % of travel");
  cmd->add_option("--tolerance", o.tolerance, "convergence tolerance on max |F| (scaled residuals)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--ipopt-print-level", o.ipopt_print_level, "Ipopt's own output, 0 (none) to 12")
      ->check(CLI::Range(0, 12));
  cmd->add_option("--max-iterations", o.max_iterations, "iteration (hybrid: function evaluation) limit")
      ->check(CLI::PositiveNumber);
}

trim::TrimRunOptions trim_run_options(const SolverOptions& o, const trim::HarmonicBalance& hb,
                                      const std::string& case_source) {
  trim::TrimRunOptions r;
  r.solver = trim::solver_from_name(o.solver);
  r.tolerance = o.tolerance;
  r.max_iterations = o.max_iterations;
  r.ipopt.objective = trim::objective_from_name(o.objective);
  r.ipopt.stick_travel_bounds = !o.no_stick_bounds;
  r.ipopt.print_level = o.ipopt_print_level;
  for (const auto& text : o.references) {
    const auto [name, value] = split_at(text, '=', "--reference");
    require_unknown(hb, name, "--reference");
    const double v = parse_number(value, "--reference");
    r.ipopt.reference.emplace_back(name, is_angle(name) ? v * kRad : v);
  }
  for (const auto& text : o.bounds) {
    const auto [name, range] = split_at(text, '=', "--bound");
    require_unknown(hb, name, "--bound");
    const auto [lo, hi] = split_at(range, ':', "--bound");
    const double s = is_angle(name) ? kRad : 1.0;
    trim::UnknownBound b{name, parse_number(lo, "--bound") * s, parse_number(hi, "--bound") * s};
    if (!(b.lower <= b.upper)) throw CaseError(kCommandLine, "--bound", "lower bound above upper for " + name);
    r.ipopt.bounds.push_back(b);
  }
  if (r.solver != trim::TrimSolver::kIpopt && (r.ipopt.objective != trim::TrimObjective::kNone || !o.bounds.empty()))
    throw CaseError(kCommandLine, "--objective/--bound", "objectives and bounds need --solver ipopt");
  const int free = trim::free_unknowns(hb, r.ipopt);
  if (r.solver != trim::TrimSolver::kIpopt && free != hb.equations())
    throw CaseError(case_source, "trim",
                    "the trim selection has " + std::to_string(free) + " free unknowns and " +
                        std::to_string(hb.equations()) +
                        " equations; the hybrid method needs a square system (use --solver ipopt with an objective)");
  if (free > hb.equations() && r.ipopt.objective == trim::TrimObjective::kNone)
    throw CaseError(kCommandLine, "--objective",
                    "the trim selection has more free unknowns (" + std::to_string(free) + ") than equations (" +
                        std::to_string(hb.equations()) + "): choose --objective power or control-deviation");
  if (free < hb.equations())
    throw CaseError(case_source, "trim",
                    "more equations (" + std::to_string(hb.equations()) + ") than free unknowns (" +
                        std::to_string(free) + ")");
  return r;
}

}  // namespace rotorad::cli
