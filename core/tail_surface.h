// Empennage surfaces (seed eq. 136-141).
//
// Frame S: F rotated about x by a_x (tip from horizontal) and then about y by a_y + i_TS
// (incidence plus input). With u the velocity of the surface relative to the air (the
// negative of eq. 136) resolved in S, the angle of attack is alpha_s = atan2(u_z, u_x) and
//   F_S = q S_TS q_loss S_R { [C_L sin a - C_D cos a] x_S + [-C_L cos a - C_D sin a] z_S }  (eq. 137)
// with q = rho |V_s|^2 / 2, the coefficients evaluated at alpha_z (eq. 138): alpha_s in
// forward flow (|alpha_s| <= 90 deg) and alpha_s -+ 180 deg in reverse flow, where S_R = 0.8.
// The seed's constant 0.8 would make the force jump at |alpha_s| = 90 deg, where the flow
// is normal to the surface and "forward" and "reverse" coincide; rotorad blends it,
// S_R = 1 - 0.2 cos^2(alpha_s) in reverse flow, continuous there and 0.8 in full reverse.
// The break-point curves of figures 14-15 are lost: C_L is the monotone cubic (PCHIP)
// through (0, 0), the three (alpha_Li, C_Li) and (90 deg, 0), odd in alpha; C_D the one
// through (0, C_D0), the four (alpha_Di, C_Di) and (90 deg, C_D5), even in alpha. Both are
// continuous in value and slope.
#pragma once

#include "core/curves.h"
#include "core/units.h"
#include "core/parameters.h"
#include "core/scalar.h"

#include <cmath>

namespace rotorad {

class TailSurfaceCoefficients {
 public:
  TailSurfaceCoefficients() = default;
  explicit TailSurfaceCoefficients(const TailSurfaceParameters& p) {
    constexpr double kHalfPi = 1.57079632679489661923;
    if (!p.table_alpha_deg.empty()) {
      std::vector<double> a;
      for (double d : p.table_alpha_deg) a.push_back(d * kHalfPi / 90.0);
      lift_full_ = MonotoneCubic(a, p.table_lift);
      drag_full_ = MonotoneCubic(a, p.table_drag);
      tabulated_ = true;
      return;
    }
    // odd lift: mirror the points so the slope at zero comes out of the data
    std::vector<double> la{-kHalfPi}, lv{0.0};
    for (int i = 2; i >= 0; --i) la.push_back(-p.lift_angles[i]), lv.push_back(-p.lift_values[i]);
    la.push_back(0.0), lv.push_back(0.0);
    for (int i = 0; i < 3; ++i) la.push_back(p.lift_angles[i]), lv.push_back(p.lift_values[i]);
    la.push_back(kHalfPi), lv.push_back(0.0);
    lift_full_ = MonotoneCubic(la, lv);
    std::vector<double> da{-kHalfPi}, dv{p.drag_values[5]};
    for (int i = 3; i >= 0; --i) da.push_back(-p.drag_angles[i]), dv.push_back(p.drag_values[i + 1]);
    da.push_back(0.0), dv.push_back(p.drag_values[0]);
    for (int i = 0; i < 4; ++i) da.push_back(p.drag_angles[i]), dv.push_back(p.drag_values[i + 1]);
    da.push_back(kHalfPi), dv.push_back(p.drag_values[5]);
    drag_full_ = MonotoneCubic(da, dv);
  }

  // Coefficients at alpha_z in [-90, 90] deg.
  template <typename T>
  T lift(const T& alpha) const {
    return lift_full_(alpha);
  }
  template <typename T>
  T drag(const T& alpha) const {
    return drag_full_(alpha);
  }

 private:
  MonotoneCubic lift_full_, drag_full_;
  bool tabulated_ = false;
};

// Dynamic-pressure ratio behind the fuselage (eq. 140-141): a Gaussian bump in the fuselage
// angle of attack and side-slip, largest (1 - C_TS) at (a_0TS, b_0TS).
template <typename T>
T tail_dynamic_pressure_ratio(const TailSurfaceParameters& p, const T& alpha_f, const T& beta_f) {
  using std::exp;
  const T da = (alpha_f - p.loss_alpha) / p.loss_alpha_width;
  const T db = (beta_f - p.loss_beta) / p.loss_beta_width;
  return 1.0 - p.loss_factor * exp(-(da * da + db * db));
}

// Force on the surface in S, from the air velocity relative to the surface in S (eq. 136).
// (area and density: double, or T where a sensitivity seeds them)
template <typename T, typename Area = double, typename Density = double>
Vec3<T> tail_surface_force_S(const TailSurfaceCoefficients& c, const Area& area, const Density& density,
                             const Vec3<T>& air_velocity_S, const T& q_ratio) {
  using std::cos;
  using std::sin;
  using units::kPi;
  const Vec3<T> u = -air_velocity_S;  // surface velocity relative to the air
  const T v2 = u.squaredNorm();
  Vec3<T> f = Vec3<T>::Zero();
  if (value_of(v2) <= 0.0) return f;
  const T alpha_s = atan2_t(u(2), u(0));
  T alpha_z = alpha_s;
  T reverse = T(1.0);
  const double av = value_of(alpha_s);
  if (av > 0.5 * kPi || av < -0.5 * kPi) {
    alpha_z = av > 0.0 ? T(alpha_s - kPi) : T(alpha_s + kPi);
    const T ca = cos(alpha_s);
    reverse = 1.0 - 0.2 * ca * ca;
  }
  const T q = 0.5 * density * v2 * area * q_ratio * reverse;
  const T cl = c.lift(alpha_z), cd = c.drag(alpha_z);
  const T sa = sin(alpha_s), ca = cos(alpha_s);
  f(0) = q * (cl * sa - cd * ca);
  f(2) = q * (-cl * ca - cd * sa);
  return f;
}

}  // namespace rotorad
