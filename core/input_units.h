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

// The quantity of a named input in either representation of the blade quantities (flap_1 or
// flap_1c, pitch_2 or pitch_1s, theta_x, R_mx_dot, theta_0TR, i_TS1, ...), kOther when the name
// is not an input of this layout.
InputQuantity input_quantity(const Layout& layout, const std::string& name);

inline bool is_angle_input(const Layout& layout, const std::string& name) {
  return input_quantity(layout, name) == InputQuantity::kAngle;
}

}  // namespace rotorad
