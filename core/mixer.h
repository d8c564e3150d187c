// Pilot control mixer: an affine map from the pilot's controls (stick and pedal positions, in
// inches from the aft / left / down end of travel) to model control inputs (blade collective and
// cyclic in nonrotating components, tail-rotor collective), all angles in radians:
//
//   controls = bias + gain * inches,        percent of travel = 100 * inches / travel.
//
// The seed takes its UH-60A mixer from other reports and reports trim controls in percent of
// travel (10 in for the sticks, 5.38 in for the pedals). The case file either gives gain and
// bias directly or the GEN HEL chain of the notional UH-60A data, composed once at load
// (io/read_mixer.cpp, docs/case-format.md; the GenHel rigging below).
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

// GenHel's mechanical rigging (Howlett, NASA CR-166309, section 5.5; docs/model.md "GenHel
// rigging") in its own terms: in GenHel's inches X (XB longitudinal + aft, XA lateral + right,
// XC collective + up, XP pedal + right) and degrees,
//   THETA0 = KXCTH0 XC + BIAS_C,   THETTR = KXPTHR XP + KXCTH0 XC + BIAS_P,
//   A1S = KXAA1S XA + MIX_AC KXCTH0 XC + BIAS_A,
//   B1S = KXBB1S XB + MIX_BC KXCTH0 XC + MIX_BP KXPTHR XP + BIAS_B,
// with the cyclic theta = -A1S cos(psi + DSP) - B1S sin(psi + DSP) (psi from aft in the direction
// of rotation; DSP < 0 applies the input later in the rotation). The source gives no stick
// travels: each GenHel X is placed so that the centre of rotorad's travel gives the centre of the
// head travel limits, with the other inputs at the centres of their travels (centred) or with
// the collective full down and the pedal at GenHel's zero (the default), per mixed input.
struct GenHelRigging {
  double KXCTH0 = 0, KXAA1S = 0, KXBB1S = 0, KXPTHR = 0;  // deg per in, non-zero
  double BIAS_C = 0, BIAS_A = 0, BIAS_B = 0, BIAS_P = 0;  // deg
  double MIX_AC = 0, MIX_BC = 0, MIX_BP = 0;
  double swashplate_phase_deg = 0;  // DSP, within +-90 deg
  // the centres of the head travel limits, deg
  double centre_A1S = 0, centre_B1S = 0, centre_THETA0 = 0, centre_THETTR = 0;
  // the travel reference of the longitudinal, lateral and pedal inputs: centred, or (false)
  // the collective full down (and for B1S the pedal at X = 0)
  bool centred_longitudinal = false, centred_lateral = false, centred_pedal = false;
};

// The affine mixer of a rigging for the inputs longitudinal, lateral, collective and pedal with
// the given travels (in): controls pitch_0, theta_0TR, pitch_1c, pitch_1s, gain and bias in rad.
void compose_genhel_rigging(const GenHelRigging& rigging, const Eigen::Vector4d& travel, MixerParameters& m);

}  // namespace rotorad
