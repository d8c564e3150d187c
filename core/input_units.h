// What kind of quantity each model input is, in one place: users give and read angles in
// degrees (blade pitch, tail-rotor collective, tail-surface incidence, attitudes, blade angles,
// the azimuth) and everything else in the case's units. The CLI's options, the input signals of
// the simulation and the trim's reports all ask here instead of matching name prefixes.
#pragma once

#include "core/layout.h"

#include <string>

namespace rotorad {

enum class InputQuantity {
  kAngle,        // rad in the model, deg for users
  kAngularRate,  // rad per time unit
  kOther,        // lengths, speeds, inflow, moments, torque: the case's units
};

// The quantity of entry x_index of X.
InputQuantity input_quantity(const Layout& layout, int x_index);

// The quantity of a named input by the names core/layout.cpp gives, in either representation
// of the blade quantities (flap_1 or flap_1c, pitch_2 or pitch_1s, theta_x, R_mx_dot, psi,
// theta_0TR, i_TS1, flap_moment_1, ...); kOther for names that are not angles or their rates.
// Agrees with input_quantity(layout, index) on every name of every layout (tests/test_input_units).
InputQuantity input_quantity(const std::string& name);

inline bool is_angle_input(const std::string& name) { return input_quantity(name) == InputQuantity::kAngle; }

}  // namespace rotorad
