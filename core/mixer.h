// Pilot control mixer: an affine map from the pilot's controls (stick and pedal positions, in
// inches from the aft / left / down end of travel) to model control inputs (blade collective and
// cyclic in nonrotating components, tail-rotor collective), all angles in radians:
//
//   controls = bias + gain * inches,        percent of travel = 100 * inches / travel.
//
// The seed takes its UH-60A mixer from other reports and reports trim controls in percent of
// travel (10 in for the sticks, 5.38 in for the pedals). The case file either gives gain and
// bias directly or the GEN HEL chain of the notional UH-60A data, composed once at load
// (io/case_file.cpp, docs/case-format.md).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace rotorad {

struct MixerParameters {
  std::vector<std::string> inputs;    // pilot control names, e.g. longitudinal, lateral, collective, pedal
  Eigen::VectorXd travel;             // full travel of each input, in inches
  std::vector<std::string> controls;  // model control names (trim unknown names): pitch_0, pitch_1s, ..., theta_0TR
  Eigen::MatrixXd gain;               // rad per inch, controls x inputs
  Eigen::VectorXd bias;               // rad, the controls with every input at zero inches

  bool empty() const { return inputs.empty(); }
};

// Pilot inputs (inches) that produce the given control values (square, invertible mixers; the
// loader checks both).
Eigen::VectorXd mixer_inches(const MixerParameters& m, const Eigen::VectorXd& controls);
Eigen::VectorXd mixer_percent(const MixerParameters& m, const Eigen::VectorXd& controls);
Eigen::VectorXd mixer_controls(const MixerParameters& m, const Eigen::VectorXd& inches);

}  // namespace rotorad
