// Control inputs for simulations, as perturbations about trim: step, pulse, doublet, ramp,
// frequency sweep, or a sampled time series from a CSV file (flight-test inputs). Parsed from
// the command line's `--input` specifications:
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
// NAME is a pilot input of the case's mixer (longitudinal, lateral, collective, pedal: AMP in
// inches, "in", or percent of travel, "%") or a model control: angle controls (pitch_0, pitch_1s,
// theta_0TR, i_TS1, ...: core/input_units.h) take degrees, "deg", or radians, "rad"; the others (torque, gust_x, ...)
// take the case's units. Bare numbers are inches, degrees or case units. Times in seconds, with
// an optional "s".
#pragma once

#include "core/input_units.h"
#include "core/mixer.h"

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace rotorad::sim {

struct InputSignal {
  std::string name;                       // as given
  bool pilot = false;                     // a mixer input (value in inches) or a model control (value in rad)
  std::string description;                // normalised, for metadata
  std::function<double(double t)> value;  // inches or rad
  double peak = 0.0;                      // largest |value|: within the stick's travel, angles within 90 deg
  // Times where the value jumps or its slope does (step, pulse and doublet edges, ramp and
  // sweep ends, the first and last sample of a series): the integration restarts there.
  std::vector<double> breaks;
};

// The breaks of all signals, sorted and without repeats.
std::vector<double> input_breaks(const std::vector<InputSignal>& signals);

// Throws InvalidInput with the specification and the reason (unknown names or kinds,
// malformed numbers, pilot inputs beyond the stick's whole travel, angles beyond 90 deg).
InputSignal parse_input(const std::string& spec, const MixerParameters& mixer,
                        const std::vector<std::string>& control_names);

// The deltas of the model controls at time t (the order of control_names) from a set of signals:
// pilot inputs go through the mixer gain.
Eigen::VectorXd control_deltas(const std::vector<InputSignal>& signals, const MixerParameters& mixer,
                               const std::vector<std::string>& control_names, double t);

}  // namespace rotorad::sim
