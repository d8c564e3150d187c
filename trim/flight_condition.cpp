#include "trim/flight_condition.h"

#include "core/case_error.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rotorad::trim {

namespace {

// The option (as the library's FlightSpec and the drivers name it) and the quantity in words.
void require_finite(double v, const char* option, const char* what) {
  if (!std::isfinite(v)) throw OptionError(option, std::string(what) + " must be a finite number");
}

}  // namespace

Eigen::Vector3d FlightCondition::wind_I() const {
  // blowing from wind_from: the air moves toward wind_from + pi
  return -wind_speed * Eigen::Vector3d(std::cos(wind_from), std::sin(wind_from), 0.0);
}

Eigen::Vector3d FlightCondition::air_velocity_I() const {
  if (speed_kind == Speed::kGroundSpeed) return ground_velocity_I() - wind_I();
  const double horizontal = std::sqrt(speed * speed - climb_rate * climb_rate);
  return {horizontal * std::cos(track), horizontal * std::sin(track), -climb_rate};
}

Eigen::Vector3d FlightCondition::ground_velocity_I() const {
  if (speed_kind == Speed::kAirspeed) return air_velocity_I() + wind_I();
  return {speed * std::cos(track), speed * std::sin(track), -climb_rate};
}

void validate(const FlightCondition& f) {
  const bool airspeed = f.speed_kind == FlightCondition::Speed::kAirspeed;
  const char* speed_option = airspeed ? "speed" : "ground_speed";
  const char* speed_name = airspeed ? "airspeed" : "ground speed";
  require_finite(f.speed, speed_option, speed_name);
  require_finite(f.climb_rate, "climb", "climb rate");
  require_finite(f.track, "track", "track");
  require_finite(f.wind_speed, "wind", "wind speed");
  require_finite(f.wind_from, "wind", "wind direction");
  require_finite(f.heading_offset, "heading", "heading");
  require_finite(f.turn_rate, "turn_rate", "turn rate");
  if (f.speed < 0.0)
    throw OptionError(speed_option,
                      std::string(speed_name) + " must be >= 0 (fly backwards or sideways with the track angle)");
  if (f.wind_speed < 0.0) throw OptionError("wind", "wind speed must be >= 0");
  if (airspeed && std::abs(f.climb_rate) > f.speed)
    throw OptionError("climb", "climb rate " + std::to_string(f.climb_rate) + " exceeds the airspeed " +
                                   std::to_string(f.speed) + " (the airspeed is the speed along the flight path)");
  if (f.sideslip) {
    require_finite(*f.sideslip, "sideslip", "side-slip angle");
    if (std::abs(*f.sideslip) >= 1.5) throw OptionError("sideslip", "side-slip angle must be within +-86 deg");
    const Eigen::Vector3d v = f.air_velocity_I();
    if (v.head<2>().norm() < 1e-6 * (1.0 + f.speed))
      throw OptionError("sideslip", "a side-slip angle needs horizontal motion through the air (the airspeed is zero)");
  }
}

void apply_flight_condition(const Layout& L, const FlightCondition& f, Eigen::VectorXd& X) {
  validate(f);
  const Eigen::Vector3d v_ground = f.ground_velocity_I();
  const Eigen::Vector3d v_air = f.air_velocity_I();
  const Eigen::Vector3d wind = f.wind_I();
  const Eigen::Vector3d turn(0.0, 0.0, f.turn_rate);
  const Eigen::Vector3d a = turn.cross(v_air);
  for (int i = 0; i < 3; ++i) {
    X(L.fd() + kRmx + i) = v_ground(i);
    X(L.fdd() + kRmx + i) = a(i);
    X(L.fdd() + kThetaX + i) = 0.0;
  }
  X(L.fd() + kThetaX) = 0.0;
  X(L.fd() + kThetaY) = 0.0;
  X(L.fd() + kThetaZ) = f.turn_rate;
  // heading: along the air-relative path (the track when there is no wind) plus the offset
  const double path = v_air.head<2>().norm() > 0.0 ? std::atan2(v_air(1), v_air(0)) : f.track;
  X(L.f() + kThetaZ) = path + f.heading_offset;
  X(L.u() + kGustX) = wind(0);
  X(L.u() + kGustY) = wind(1);
  X(L.u() + kGustZ) = wind(2);
}

}  // namespace rotorad::trim
