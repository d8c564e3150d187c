// The steady flight condition a trim is computed at, and how it sets the fixed-DOF rates,
// accelerations and the air-mass (gust) velocity of the model input X.
//
// Frames as in docs/model.md: I is north-east-down. The flight path is along the track angle
// chi (from north, positive toward east). The speed is given either as
//   - airspeed: the speed of the fuselage reference point m relative to the air, along the
//     path; its vertical part is the climb rate relative to the air, so the velocity over the
//     ground is V_air (cos chi cos gamma, sin chi cos gamma, -sin gamma) + wind;
//   - ground speed: the horizontal speed over the ground along the track, with the climb rate
//     over the ground; the air-relative velocity is then R' - wind.
// The wind is the air-mass velocity in I (the model's gust inputs, eq. 209), given as a speed and
// the direction it blows FROM (meteorological convention).
//
// Heading: the fuselage yaw angle theta_z is the direction of the air-relative path (the track
// when there is no wind; with a crosswind the aircraft crabs) plus `heading_offset`, unless the
// side-slip angle is prescribed, in which case theta_z becomes a trim unknown and the body-axis side-slip
// beta = asin(v_F / |V_air|) an extra equation (HarmonicBalance adds both).
//
// Steady turn at yaw rate Omega_t (positive to the right, about z_I): the Euler rates are
// (0, 0, Omega_t), the Euler accelerations zero, and the air-relative velocity turns with the
// aircraft, R'' = Omega_t z_I x V_air (constant wind). The model is invariant under a rotation
// about z_I, so the frozen state at t = 0 represents the whole steady turn exactly.
#pragma once

#include "core/layout.h"

#include <Eigen/Core>
#include <optional>
#include <string>

namespace rotorad::trim {

struct FlightCondition {
  enum class Speed { kAirspeed, kGroundSpeed };
  Speed speed_kind = Speed::kAirspeed;
  double speed = 0.0;              // airspeed (along the path) or horizontal ground speed, >= 0
  double climb_rate = 0.0;         // positive up; relative to the air (airspeed) or the ground
  double track = 0.0;              // rad from north
  double wind_speed = 0.0;         // >= 0
  double wind_from = 0.0;          // rad from north, the direction the wind blows from
  double heading_offset = 0.0;     // theta_z - air-path direction, rad, when the side-slip is not prescribed
  std::optional<double> sideslip;  // rad, body-axis beta; makes theta_z a trim unknown
  double turn_rate = 0.0;          // rad/s, positive right

  // The wind as an air-mass velocity in I.
  Eigen::Vector3d wind_I() const;
  // The air-relative and the inertial velocity of the reference point in I.
  Eigen::Vector3d air_velocity_I() const;
  Eigen::Vector3d ground_velocity_I() const;
};

// Throws OptionError naming the flight option (speed, ground_speed, climb, wind, sideslip, ...)
// and the reason when the flight condition is impossible (negative speed, climb faster than the airspeed, side slip in
// hover, non-finite values).
void validate(const FlightCondition& flight);

// Writes the flight condition into the base model input X: R', R'', Euler angle theta_z and
// rates, and the gust inputs. Other entries are untouched.
void apply_flight_condition(const Layout& layout, const FlightCondition& flight, Eigen::VectorXd& X);

}  // namespace rotorad::trim
