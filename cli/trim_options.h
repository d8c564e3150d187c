// Command-line options shared by `rotorad trim` and `rotorad sweep`: the flight condition (in
// knots, ft/min, degrees) and the trim solver with its objective and bounds.
#pragma once

#include "cli/commands.h"
#include "io/case_file.h"
#include "trim/harmonic_balance.h"
#include "trim/trim_run.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace rotorad::cli {

struct FlightOptions {
  std::optional<double> airspeed_kt;      // --speed
  std::optional<double> ground_speed_kt;  // --ground-speed
  double climb_ft_min = 0.0;
  double track_deg = 0.0;
  std::vector<double> wind;               // --wind KT FROM_DEG
  double heading_deg = 0.0;
  std::optional<double> sideslip_deg;
  double turn_rate_deg_s = 0.0;
  std::vector<std::string> holds;         // --hold NAME=VALUE (deg for angles)
};

// with_speed: add --speed/--ground-speed (the sweep sets the speed itself).
void add_flight_options(CLI::App* cmd, FlightOptions& o, bool with_speed);

// The flight condition in the case's units at the given speed in knots (airspeed or ground
// speed as the options say). Throws CaseError("command line", option, reason) for an impossible
// condition.
trim::FlightCondition flight_condition(const FlightOptions& o, const HelicopterParameters& P, double speed_kt);
// Applies --hold NAME=VALUE to the inputs the trim does not adjust (CaseError "command line" for
// unknown names or adjusted unknowns).
void apply_holds(const FlightOptions& o, trim::HarmonicBalance& hb);
// The flight options as given (knots, ft/min, deg) for results: airspeed_kt or ground_speed_kt,
// climb_ft_per_min, track_deg, wind, sideslip_deg or heading_offset_deg, turn_rate_deg_per_s.
nlohmann::json flight_json(const FlightOptions& o);
// The speed of the options in knots (0 without --speed or --ground-speed).
double option_speed_kt(const FlightOptions& o);

struct SolverOptions {
  std::string solver = "hybrid-ad";
  std::string objective = "none";
  std::vector<std::string> references;  // NAME=VALUE (deg for angles)
  std::vector<std::string> bounds;      // NAME=LO:HI (deg for angles)
  bool no_stick_bounds = false;
  double tolerance = 1e-9;
  int max_iterations = 400;
  int ipopt_print_level = 0;
};

void add_solver_options(CLI::App* cmd, SolverOptions& o);

// The run options for this harmonic balance (names checked against its unknowns; CaseError
// "command line" otherwise; a selection that does not fit the solver names the case's trim table).
trim::TrimRunOptions trim_run_options(const SolverOptions& o, const trim::HarmonicBalance& hb,
                                      const std::string& case_source);

// Knots and feet per minute in a case's units (nondimensional cases: fractions of Omega R).
double knots_to_case(const HelicopterParameters& P, double kt);
double ft_min_to_case(const HelicopterParameters& P, double fpm);

}  // namespace rotorad::cli
