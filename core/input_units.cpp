#include "core/input_units.h"

#include <algorithm>

namespace rotorad {

InputQuantity input_quantity(const Layout& L, int i) {
  if (i < 0 || i >= L.size_x()) return InputQuantity::kOther;
  if (i < L.rd()) return InputQuantity::kAngle;                  // blade flap, lag, torsion
  if (i < L.rdd()) return InputQuantity::kAngularRate;
  if (i < L.f()) return InputQuantity::kOther;                   // blade accelerations
  if (i < L.fd()) {                                              // theta_x..z, R_m, psi
    const int k = i - L.f();
    return k <= kThetaZ || k == kPsi ? InputQuantity::kAngle : InputQuantity::kOther;
  }
  if (i < L.fdd()) {
    const int k = i - L.fd();
    return k <= kThetaZ || k == kPsi ? InputQuantity::kAngularRate : InputQuantity::kOther;
  }
  if (i < L.theta()) return InputQuantity::kOther;               // accelerations, inflow
  if (i < L.u()) {                                               // blade controls by type
    const int type = (i - L.theta()) / L.nb;
    return type == kPitch ? InputQuantity::kAngle : InputQuantity::kOther;
  }
  const int k = i - L.u();
  return k == kTailRotorCollective || k >= kTailSurface0 ? InputQuantity::kAngle : InputQuantity::kOther;
}

InputQuantity input_quantity(const Layout& L, const std::string& name) {
  // the blade blocks have the same size in both representations, so an index in either
  // name list is an index of the same block
  for (const bool nonrotating : {false, true}) {
    const auto names = layout_names(L, nonrotating, nonrotating, false).x;
    const auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) return input_quantity(L, static_cast<int>(it - names.begin()));
  }
  return InputQuantity::kOther;
}

}  // namespace rotorad
