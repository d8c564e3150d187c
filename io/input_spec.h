// The command line's `--input` grammar (and the Python module's `inputs`), read into the
// simulation's typed InputSpec (sim/input_signals.h), with the CSV file of a sampled series:
//
//   NAME:step:AMP@T0              AMP from T0 on
//   NAME:pulse:AMP@T0+WIDTH       AMP from T0 to T0 + WIDTH
//   NAME:doublet:AMP@T0+WIDTH     +AMP for WIDTH, then -AMP for WIDTH
//   NAME:ramp:AMP@T0+DURATION     linear from 0 at T0 to AMP at T0 + DURATION, then held
//   NAME:sweep:AMP@T0+DURATION:F0-F1
//                                 AMP sin(phase), frequency rising linearly from F0 to F1 Hz
//   NAME:csv:FILE                 columns time (s), value (in the input's unit); linear
//                                 interpolation, zero before the first and held after the last
//
// AMP may end in a unit: "in" or "%" (pilot inputs), "deg" or "rad" (angle controls); times are
// seconds, with an optional "s". What a name and a unit mean for a case is make_input_signal's.
#pragma once

#include "sim/input_signals.h"

#include <string>

namespace rotorad {

// OptionError("input", the text and the reason) for text outside the grammar (fields, kinds,
// numbers, negative times or widths) or a CSV file that cannot be read (the file and line named).
sim::InputSpec parse_input_spec(const std::string& text);

}  // namespace rotorad
