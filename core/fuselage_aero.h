// Fuselage aerodynamics (seed eq. 30-34): the default equivalent-drag-area model and a
// table-driven model in the GenHel form used by the UH-60A case.
#pragma once

#include "core/curves.h"
#include "core/units.h"
#include "core/model.h"
#include "core/parameters.h"
#include "core/scalar.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rotorad {

// Piecewise-linear interpolation y(x) on strictly increasing breakpoints; clamped at the ends.
// The bracketing interval is chosen on the value, so AD derivatives are the local slope.
template <typename T>
T interpolate_linear(const std::vector<double>& xs, const std::vector<double>& ys, const T& x) {
  const double xv = value_of(x);
  if (xv <= xs.front()) return T(ys.front()) + T(0.0) * x;
  if (xv >= xs.back()) return T(ys.back()) + T(0.0) * x;
  const auto it = std::upper_bound(xs.begin(), xs.end(), xv);
  const size_t i = static_cast<size_t>(it - xs.begin()) - 1;
  const double slope = (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]);
  return ys[i] + slope * (x - xs[i]);
}

// Default model: all coefficients zero except C_D = 1, so S_f is the equivalent drag area and
// the force is q S_f along the air velocity relative to point a (eq. 33 with C_Df = 1).
struct DragAreaFuselageAero {
  double drag_area = 0.0;

  template <typename T>
  FuselageAeroLoads<T> operator()(const Vec3<T>& air_velocity_F, double rho) const {
    const T speed = safe_sqrt(T(air_velocity_F.squaredNorm()));
    FuselageAeroLoads<T> out;
    out.force_F = (0.5 * rho * drag_area) * speed * air_velocity_F;
    out.moment_F = Vec3<T>::Zero();
    return out;
  }
};

// GenHel-style tables of force/q (area) and moment/q (volume) at the reference point:
//   D/q = D(alpha) + D(|beta|), L/q = L(alpha) + L(beta), Y/q(beta), R/q(beta),
//   M/q = M(alpha) + M(|beta|), N/q(beta), angles in degrees,
// with alpha = atan2(w, u) and beta = asin(v / V) of the body velocity relative to the air,
// resolved in wind axes: F = -D x_W - Y y_W - L z_W, moment = R x_W + M y_W + N z_W.
// The tabulated side force is read as positive to the left for air from the right (its sign
// matches the tabulated rolling and yawing moments only that way; docs/model.md). Beyond
// |alpha| = 90 deg (rearward flight) the alpha tables are mirrored about 90 deg.
// Interpolation is monotone piecewise cubic (C1, through every table value) rather than
// linear: linear tables put slope jumps at alpha = 0 and beta = 0, exactly where symmetric
// trims sit, and make their Jacobians one-sided; the |beta| tables are mirrored to -90 deg so
// that they are smooth (zero slope) at beta = 0.
struct TableFuselageAero {
  MonotoneCubic drag_alpha, drag_beta, lift_alpha, lift_beta, side_beta, roll_beta, pitch_alpha, pitch_beta, yaw_beta;
  bool against_psi = false;  // FuselageTableAero::lateral_tables_against_psi

  TableFuselageAero() = default;
  explicit TableFuselageAero(const FuselageTableAero& t) : against_psi(t.lateral_tables_against_psi) {
    auto mirrored = [](const std::vector<double>& abs_x, const std::vector<double>& y) {
      std::vector<double> x2, y2;
      for (size_t i = abs_x.size(); i-- > 1;) x2.push_back(-abs_x[i]), y2.push_back(y[i]);
      if (abs_x.front() > 0.0) x2.push_back(-abs_x.front()), y2.push_back(y.front());
      for (size_t i = 0; i < abs_x.size(); ++i) x2.push_back(abs_x[i]), y2.push_back(y[i]);
      return MonotoneCubic(x2, y2);
    };
    drag_alpha = MonotoneCubic(t.alpha_deg, t.drag_alpha);
    lift_alpha = MonotoneCubic(t.alpha_deg, t.lift_alpha);
    pitch_alpha = MonotoneCubic(t.alpha_deg, t.pitch_alpha);
    drag_beta = mirrored(t.abs_beta_deg, t.drag_abs_beta);
    pitch_beta = mirrored(t.abs_beta_deg, t.pitch_abs_beta);
    lift_beta = MonotoneCubic(t.beta_deg, t.lift_beta);
    side_beta = MonotoneCubic(t.beta_deg, t.side_beta);
    roll_beta = MonotoneCubic(t.beta_deg, t.roll_beta);
    yaw_beta = MonotoneCubic(t.beta_deg, t.yaw_beta);
  }

  template <typename T>
  FuselageAeroLoads<T> operator()(const Vec3<T>& air_velocity_F, double rho) const {
    using std::asin;
    using std::cos;
    using std::sin;
    using std::sqrt;
    FuselageAeroLoads<T> out;
    out.force_F = Vec3<T>::Zero();
    out.moment_F = Vec3<T>::Zero();
    const Vec3<T> u = -air_velocity_F;  // body velocity relative to the air
    const T v2 = u.squaredNorm();
    if (value_of(v2) <= 0.0) return out;
    const T speed = sqrt(v2);
    const T alpha = atan2_t(u(2), u(0));
    const T beta = asin(T(u(1) / speed));
    T alpha_table = alpha * units::kDegPerRad;
    if (value_of(alpha_table) > 90.0) alpha_table = 180.0 - alpha_table;
    if (value_of(alpha_table) < -90.0) alpha_table = -180.0 - alpha_table;
    const T beta_deg = beta * units::kDegPerRad;
    // the lateral tables' angle: beta, or the tunnel's yaw angle psi = -beta (|beta| tables alike)
    const T lateral_deg = against_psi ? T(-beta_deg) : beta_deg;
    const T q = 0.5 * rho * v2;
    const T D = q * (drag_alpha(alpha_table) + drag_beta(beta_deg));
    const T L = q * (lift_alpha(alpha_table) + lift_beta(lateral_deg));
    // side force positive along y_W as read against psi, to the left as read against beta
    const T Y = against_psi ? T(-q * side_beta(lateral_deg)) : T(q * side_beta(beta_deg));
    const T R = q * roll_beta(lateral_deg);
    const T M = q * (pitch_alpha(alpha_table) + pitch_beta(beta_deg));
    const T N = q * yaw_beta(lateral_deg);
    const T ca = cos(alpha), sa = sin(alpha), cb = cos(beta), sb = sin(beta);
    Vec3<T> x_W, y_W, z_W;
    x_W << ca * cb, sb, sa * cb;
    y_W << -ca * sb, cb, -sa * sb;
    z_W << -sa, T(0.0), ca;
    out.force_F = -D * x_W - Y * y_W - L * z_W;
    out.moment_F = R * x_W + M * y_W + N * z_W;
    return out;
  }
};

}  // namespace rotorad
