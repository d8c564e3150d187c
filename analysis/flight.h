// The flight condition as engineers give it: knots, feet per minute, degrees, and the model
// inputs held at given values. What `rotorad trim`, `linearize`, `periodic`, `simulate` and
// `sweep` share, and what the Python module takes as keyword arguments.
#pragma once

#include "core/case.h"
#include "trim/flight_condition.h"
#include "trim/harmonic_balance.h"

#include <optional>
#include <string>
#include <vector>

namespace rotorad::analysis {

// A named value in user units: degrees for angles (core/input_units.h), else the case's units.
struct NamedValue {
  std::string name;
  double value = 0.0;
};

struct Wind {
  double speed_kt = 0.0;
  double from_deg = 0.0;  // the direction it blows from
};

struct FlightSpec {
  // The speed: airspeed along the flight path, or (ground_speed) the horizontal speed over the
  // ground along the track. Knots; nondimensional cases: V / (Omega R).
  double speed_kt = 0.0;
  bool ground_speed = false;
  double climb_ft_per_min = 0.0;  // nondimensional cases: V_z / (Omega R)
  double track_deg = 0.0;
  std::optional<Wind> wind;
  double heading_offset_deg = 0.0;     // theta_z minus the air-path direction
  std::optional<double> sideslip_deg;  // prescribed body-axis side slip (frees theta_z)
  double turn_rate_deg_per_s = 0.0;    // steady turn, positive to the right
  std::vector<NamedValue> holds;       // inputs the trim does not adjust, at these values
};

// Knots and feet per minute in a case's units (nondimensional cases: fractions of Omega R).
double knots_to_case(const HelicopterParameters& P, double kt);
double ft_min_to_case(const HelicopterParameters& P, double fpm);

// The flight condition in the case's units. OptionError naming the option (speed, climb, wind,
// sideslip, ...) when a value is not finite or the condition is impossible.
trim::FlightCondition flight_condition(const FlightSpec& spec, const HelicopterParameters& P);

// Holds spec.holds on the harmonic balance. OptionError("hold", ...) for names that are not
// model inputs, adjusted unknowns or non-finite values.
void apply_holds(const FlightSpec& spec, trim::HarmonicBalance& hb);

}  // namespace rotorad::analysis
