// The angle units every layer converts with: one pi, and degrees <-> radians by name, so that a
// factor cannot mean 180/pi in one function and pi/180 in the next. Users give and read angles in
// degrees (options, reports); the model works in radians (core/input_units.h says which inputs
// are angles).
#pragma once

#include <numbers>

namespace rotorad::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadPerDeg = kPi / 180.0;  // multiply degrees by this to get radians
inline constexpr double kDegPerRad = 180.0 / kPi;  // multiply radians by this to get degrees

// Templated so that AD scalars convert too (the derivative scales by the same factor).
template <typename T>
constexpr T deg_to_rad(const T& deg) {
  return deg * kRadPerDeg;
}
template <typename T>
constexpr T rad_to_deg(const T& rad) {
  return rad * kDegPerRad;
}

}  // namespace rotorad::units
