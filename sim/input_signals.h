// Control inputs for simulations, as perturbations about trim: step, pulse, doublet, ramp,
// frequency sweep, or a sampled time series (flight-test inputs). An InputSpec says what the user
// asked for (io/input_spec.h reads it from the command line's `--input` text and a series from
// its CSV file); make_input_signal gives it its meaning for a case and a simulation: the input's
// unit, the mixer's travel and the controls it may drive.
//
// NAME is a pilot input of the case's mixer (longitudinal, lateral, collective, pedal: amplitudes
// in inches or percent of travel) or a model control: angle controls (pitch_0, pitch_1s,
// theta_0TR, i_TS1, ...: core/input_units.h) take degrees or radians; the others (torque,
// gust_x, ...) take the case's units. Amplitudes without a unit are inches, degrees or case units.
#pragma once

#include "core/enum_names.h"
#include "core/input_units.h"
#include "core/mixer.h"

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace rotorad::sim {

enum class InputShape {
  kStep,     // amplitude from start on
  kPulse,    // amplitude from start to start + width
  kDoublet,  // +amplitude for width, then -amplitude for width
  kRamp,     // linear from 0 at start to amplitude at start + width, then held
  kSweep,    // amplitude sin(phase), the frequency rising linearly from f0 to f1 Hz over width
  kSamples,  // a time series, linearly interpolated: zero before the first sample, held after the last
};

enum class AmplitudeUnit { kDefault, kInches, kPercent, kDegrees, kRadians };

struct InputSpec {
  std::string text;  // as given, for messages and the result's metadata
  std::string name;
  InputShape shape = InputShape::kStep;
  double amplitude = 0.0;
  AmplitudeUnit unit = AmplitudeUnit::kDefault;
  double start = 0.0, width = 0.0;  // s
  double f0 = 0.0, f1 = 0.0;        // Hz (kSweep)
  // kSamples: (time s, value in the input's default unit: inches, degrees or case units), times
  // increasing, values finite; and where they came from.
  std::vector<std::pair<double, double>> samples;
  std::string samples_source;
};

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

// The signal of a spec for a case's mixer and a simulation's controls. Throws InvalidInput with
// the spec's text and the reason: a name that is neither a pilot input nor one of
// control_names, a unit the input does not take, a pilot input beyond the stick's whole travel,
// an angle beyond 90 deg, a shape's times or frequencies out of range.
InputSignal make_input_signal(const InputSpec& spec, const MixerParameters& mixer,
                              const std::vector<std::string>& control_names);

// The breaks of all signals, sorted and without repeats.
std::vector<double> input_breaks(const std::vector<InputSignal>& signals);

// The deltas of the model controls at time t (the order of control_names) from a set of signals:
// pilot inputs go through the mixer gain.
Eigen::VectorXd control_deltas(const std::vector<InputSignal>& signals, const MixerParameters& mixer,
                               const std::vector<std::string>& control_names, double t);

}  // namespace rotorad::sim

namespace rotorad {

// The shapes as the `--input` grammar names them (NAME:KIND:...).
template <>
struct EnumNames<sim::InputShape> {
  static constexpr const char* option = "input";
  static constexpr std::array<EnumName<sim::InputShape>, 6> names{{{sim::InputShape::kStep, "step"},
                                                                   {sim::InputShape::kPulse, "pulse"},
                                                                   {sim::InputShape::kDoublet, "doublet"},
                                                                   {sim::InputShape::kRamp, "ramp"},
                                                                   {sim::InputShape::kSweep, "sweep"},
                                                                   {sim::InputShape::kSamples, "csv"}}};
};

}  // namespace rotorad
