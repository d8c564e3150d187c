#include "core/mixer.h"

#include "core/units.h"

#include <cmath>

#include <Eigen/LU>

namespace rotorad {

Eigen::VectorXd mixer_inches(const MixerParameters& m, const Eigen::VectorXd& controls) {
  return m.gain.fullPivLu().solve(controls - m.bias);
}

Eigen::VectorXd mixer_percent(const MixerParameters& m, const Eigen::VectorXd& controls) {
  return 100.0 * mixer_inches(m, controls).cwiseQuotient(m.travel);
}

Eigen::VectorXd mixer_controls(const MixerParameters& m, const Eigen::VectorXd& inches) {
  return m.bias + m.gain * inches;
}

// GCC 12 with -march=native (AVX-512) reports -Warray-bounds inside Eigen's 512-bit packet load
// for this function's 4 x 4 products (a "__m512d partly outside" a Vector4d), a false positive of
// its analysis of inlined fixed-size Eigen kernels; silenced for this function only, so the
// warning still shows everywhere else.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif
void compose_genhel_rigging(const GenHelRigging& r, const Eigen::Vector4d& travel, MixerParameters& m) {
  const double kc = r.KXCTH0, ka = r.KXAA1S, kb = r.KXBB1S, kp = r.KXPTHR;
  const double bc = r.BIAS_C, ba = r.BIAS_A, bb = r.BIAS_B, bp = r.BIAS_P;
  const double mac = r.MIX_AC, mbc = r.MIX_BC, mbp = r.MIX_BP;
  const double dsp = r.swashplate_phase_deg;
  // GenHel X at the centre of rotorad's travel, with the other inputs where the travel reference
  // says, per cyclic or pedal input (the collective's origin depends on no other input)
  const double xc_mid = (r.centre_THETA0 - bc) / kc;
  auto xc_ref = [&](bool centred) { return centred ? xc_mid : xc_mid - 0.5 * travel(2); };
  const double xa_mid = (r.centre_A1S - ba - mac * kc * xc_ref(r.centred_lateral)) / ka;
  const double xp_mid = (r.centre_THETTR - bp - kc * xc_ref(r.centred_pedal)) / kp;
  const double xp_ref = r.centred_longitudinal ? xp_mid : 0.0;
  const double xb_mid = (r.centre_B1S - bb - mbc * kc * xc_ref(r.centred_longitudinal) - mbp * kp * xp_ref) / kb;
  // dX/d(rotorad inches) and X at zero rotorad inches, per input (longitudinal: + aft)
  const Eigen::Vector4d sense(-1.0, 1.0, 1.0, 1.0);
  const Eigen::Vector4d mid(xb_mid, xa_mid, xc_mid, xp_mid);
  const Eigen::Vector4d x0 = mid - sense.cwiseProduct(0.5 * travel);
  // rows THETA0, THETTR, A1S, B1S against columns XB, XA, XC, XP, then the biases (deg)
  Eigen::Matrix4d G;
  G << 0, 0, kc, 0,        //
      0, 0, kc, kp,        //
      0, ka, mac * kc, 0,  //
      kb, 0, mbc * kc, mbp * kp;
  const Eigen::Vector4d bias0(bc, bp, ba, bb);
  const Eigen::Matrix4d gain_X = G * sense.asDiagonal();  // per rotorad inch
  const Eigen::Vector4d bias_X = bias0 + G * x0;
  // cyclic at the swashplate phase: theta_1c = -A1S cos DSP - B1S sin DSP, theta_1s = A1S sin DSP - B1S cos DSP
  const double cd = std::cos(dsp * units::kRadPerDeg), sd = std::sin(dsp * units::kRadPerDeg);
  Eigen::Matrix4d out;  // pitch_0, theta_0TR, pitch_1c, pitch_1s from THETA0, THETTR, A1S, B1S
  out << 1, 0, 0, 0,    //
      0, 1, 0, 0,       //
      0, 0, -cd, -sd,   //
      0, 0, sd, -cd;
  m.controls = {"pitch_0", "theta_0TR", "pitch_1c", "pitch_1s"};
  m.gain = units::kRadPerDeg * out * gain_X;
  m.bias = units::kRadPerDeg * out * bias_X;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace rotorad
