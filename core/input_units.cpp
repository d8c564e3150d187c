#include "core/input_units.h"

namespace rotorad {

InputQuantity input_quantity(const Layout& L, int i) {
  if (i < 0 || i >= L.size_x()) return InputQuantity::kOther;
  if (i < L.rd()) return InputQuantity::kAngle;  // blade flap, lag, torsion
  if (i < L.rdd()) return InputQuantity::kAngularRate;
  if (i < L.f()) return InputQuantity::kOther;  // blade accelerations
  if (i < L.fd()) {                             // theta_x..z, R_m, psi
    const int k = i - L.f();
    return k <= kThetaZ || k == kPsi ? InputQuantity::kAngle : InputQuantity::kOther;
  }
  if (i < L.fdd()) {
    const int k = i - L.fd();
    return k <= kThetaZ || k == kPsi ? InputQuantity::kAngularRate : InputQuantity::kOther;
  }
  if (i < L.theta()) return InputQuantity::kOther;  // accelerations, inflow
  if (i < L.u()) {                                  // blade controls by type
    const int type = (i - L.theta()) / L.nb;
    return type == kPitch ? InputQuantity::kAngle : InputQuantity::kOther;
  }
  const int k = i - L.u();
  return k == kTailRotorCollective || k >= kTailSurface0 ? InputQuantity::kAngle : InputQuantity::kOther;
}

InputQuantity input_quantity(const std::string& name) {
  const auto ends_with = [](const std::string& s, const std::string& t) {
    return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
  };
  const auto starts_with = [](const std::string& s, const std::string& t) { return s.rfind(t, 0) == 0; };
  if (ends_with(name, "_ddot")) return InputQuantity::kOther;
  const bool rate = ends_with(name, "_dot");
  const std::string base = rate ? name.substr(0, name.size() - 4) : name;
  const bool angle = !starts_with(base, "flap_moment") && !starts_with(base, "lag_moment") &&
                     (starts_with(base, "flap_") || starts_with(base, "lag_") || starts_with(base, "torsion_") ||
                      starts_with(base, "pitch_") || base == "theta_x" || base == "theta_y" || base == "theta_z" ||
                      base == "psi" || base == "theta_0TR" || starts_with(base, "i_TS"));
  if (!angle) return InputQuantity::kOther;
  return rate ? InputQuantity::kAngularRate : InputQuantity::kAngle;
}

}  // namespace rotorad
