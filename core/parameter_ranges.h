// The physical ranges of a helicopter's parameters: finite but absurd values (1e308 as a
// station, a twist, a drag coefficient) that pass the per-key checks would make the evaluation
// overflow to a non-finite equation with no key named. The bounds are envelopes of what the
// model describes, far outside any real aircraft, not tuned values (core/parameter_ranges.cpp
// lists them). The case loader applies them to every case it builds, and a program that builds
// its parameters in code can apply the same checks before it builds a Model.
#pragma once

#include "core/parameters.h"

#include <string>

namespace rotorad {

// CaseError(source, key, reason), the key named as the case file names it ("rotor.aero.drag[0]",
// "tail.rotor.blade_mass"). weight_on_rotor: the rotor carries the aircraft's weight (a free
// flight trim), so the weight coefficient is checked too; a ground rig (Bousman's gimbal,
// whose translation is clamped) reacts the weight at its stand.
void validate(const HelicopterParameters& parameters, const std::string& source = "parameters",
              bool weight_on_rotor = true);

}  // namespace rotorad
