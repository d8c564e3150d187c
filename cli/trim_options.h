// Command-line options shared by every command that trims: the flight condition (in knots,
// ft/min, degrees) and the trim solver with its objective and bounds, parsed into the typed
// options of analysis/trim.h. Parsing errors name the option (CaseError "command line").
#pragma once

#include "analysis/trim.h"
#include "cli/commands.h"

#include <optional>
#include <string>
#include <vector>

namespace rotorad::cli {

struct FlightOptions {
  std::optional<double> airspeed_kt;      // --speed
  std::optional<double> ground_speed_kt;  // --ground-speed
  double climb_ft_min = 0.0;
  double track_deg = 0.0;
  std::vector<double> wind;  // --wind KT FROM_DEG
  double heading_deg = 0.0;
  std::optional<double> sideslip_deg;
  double turn_rate_deg_s = 0.0;
  std::vector<std::string> holds;  // --hold NAME=VALUE (deg for angles)
};

// with_speed: add --speed/--ground-speed (the sweep sets the speed itself).
void add_flight_options(CLI::App* cmd, FlightOptions& o, bool with_speed);
// The speed of the options in knots (0 without --speed or --ground-speed).
double option_speed_kt(const FlightOptions& o);
// The flight condition of the options at the given speed in knots (airspeed or ground speed as
// the options say).
analysis::FlightSpec flight_spec(const FlightOptions& o, double speed_kt);
inline analysis::FlightSpec flight_spec(const FlightOptions& o) { return flight_spec(o, option_speed_kt(o)); }

struct SolverOptions {
  std::string solver = "hybrid-ad";
  std::string objective = "none";
  std::vector<std::string> references;  // NAME=VALUE (deg for angles)
  std::vector<std::string> bounds;      // NAME=LO:HI (deg for angles)
  bool no_stick_bounds = false;
  double tolerance = trim::TrimLimits::kDefaultTolerance;
  int max_iterations = trim::TrimLimits::kDefaultMaxIterations;
  int ipopt_print_level = 0;
};

void add_solver_options(CLI::App* cmd, SolverOptions& o);

// The trim options of the command line (flight condition and solver).
analysis::TrimOptions trim_options(const FlightOptions& flight, const SolverOptions& solver);

// "NAME=VALUE" and "NAME=LO:HI" as the options give them; CaseError("command line", option, ...).
analysis::NamedValue parse_named_value(const std::string& text, const std::string& option);
double parse_number(const std::string& text, const std::string& option);

}  // namespace rotorad::cli
