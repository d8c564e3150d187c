// Flat-wake main-rotor downwash: the time-averaged vortex system of core/flat_wake.h integrated
// by the Biot-Savart law, v(P) = 1/(4 pi) int omega(X) x (P - X) / |P - X|^3 dX.
#include "core/flat_wake.h"

#include "core/case_error.h"
#include "core/units.h"
#include "core/quadrature.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorad {
namespace {

using units::kPi;

// Composite Gauss-Legendre rule on [a, b].
void composite_rule(double a, double b, int panels, int order, std::vector<double>& x, std::vector<double>& w) {
  std::vector<double> gx, gw;
  gauss_legendre(order, gx, gw);
  x.clear();
  w.clear();
  const double h = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double c = a + (p + 0.5) * h;
    for (int k = 0; k < order; ++k) {
      x.push_back(c + 0.5 * h * gx[k]);
      w.push_back(0.5 * h * gw[k]);
    }
  }
}

void check_options(const FlatWakeOptions& opt) {
  auto fail = [](const std::string& what) { throw InvalidInput("flat wake: " + what); };
  if (opt.n_r < 1 || opt.r_panels < 1 || opt.n_psi < 1 || opt.psi_panels < 1)
    fail("quadrature orders and panel counts must be >= 1");
  if (!(opt.gap > 0.0) || !std::isfinite(opt.gap)) fail("gap must be finite and > 0");
  if (!(opt.r_root >= 0.0 && opt.r_root < 1.0)) fail("r_root must lie in [0, 1)");
}

double shape(double r, FlatWakeLoading loading) {
  return loading == FlatWakeLoading::kUniform ? 1.0 : r * r * (1.0 - r);
}
double shape_slope(double r, FlatWakeLoading loading) {
  return loading == FlatWakeLoading::kUniform ? 0.0 : 2.0 * r - 3.0 * r * r;
}

// Both parts for circulation amplitude gamma0 at a point off the wake plane (|z| >= gap > 0).
FlatWakeParts integrate(const Eigen::Vector3d& p, double gamma0, const FlatWakeOptions& opt) {
  std::vector<double> rx, rw, sx, sw;
  composite_rule(opt.r_root, 1.0, opt.r_panels, opt.n_r, rx, rw);
  composite_rule(0.0, 2.0 * kPi, opt.psi_panels, opt.n_psi, sx, sw);
  const double k = 1.0 / (8.0 * kPi * kPi);  // 1/(2 pi) per radian times Biot-Savart 1/(4 pi)

  Eigen::Vector3d rot = Eigen::Vector3d::Zero();
  Eigen::Vector3d conv = Eigen::Vector3d::Zero();

  // Streak of weight wt from the disk point at (r, psi) downstream along +x with the vorticity
  // vector wt [x_V + (r/mu) (sin psi, cos psi, 0)] per unit length. With d = P - X0,
  //   int_0^inf (d - s x_V) / |d - s x_V|^3 ds = I = (-1/|d|, dy g, dz g),
  //   g = (1 + dx/|d|) / rho^2 = 1 / (|d| (|d| - dx)),  rho^2 = dy^2 + dz^2 >= gap^2.
  auto streak = [&](double r, double c, double s, double wt) {
    const double dx = p.x() - r * c, dy = p.y() + r * s, dz = p.z();
    const double rho2 = dy * dy + dz * dz;
    const double d = std::sqrt(dx * dx + rho2);
    const double dm = dx > 0.0 ? rho2 / (d + dx) : d - dx;  // |d| - dx without cancellation
    const double g = 1.0 / (d * dm);
    const Eigen::Vector3d I(-1.0 / d, dy * g, dz * g);
    rot += wt * Eigen::Vector3d(0.0, -I.z(), I.y());           // x_V x I
    conv += wt * Eigen::Vector3d(r * s, r * c, 0.0).cross(I);  // (mu-scaled part) x I
  };

  const double g_root = gamma0 * shape(opt.r_root, opt.loading);
  const double g_tip = gamma0 * shape(1.0, opt.loading);
  for (std::size_t j = 0; j < sx.size(); ++j) {
    const double c = std::cos(sx[j]), s = std::sin(sx[j]);
    const Eigen::Vector3d e(c, -s, 0.0);  // blade direction at azimuth psi (CCW from above)
    for (std::size_t i = 0; i < rx.size(); ++i) {
      const double r = rx[i];
      const double wq = rw[i] * sw[j] * k;
      // bound: radial vorticity Gamma(r)/(2 pi) e per radian (rotational part)
      const Eigen::Vector3d d = p - r * e;
      const double dn = d.norm();
      rot += (wq * gamma0 * shape(r, opt.loading) / (dn * dn * dn)) * e.cross(d);
      // trailed: weight -Gamma'(r)/(2 pi) per radian
      const double slope = shape_slope(r, opt.loading);
      if (slope != 0.0) streak(r, c, s, -wq * gamma0 * slope);
    }
    // concentrated trailers where Gamma jumps: -Gamma(r_root) at the root, +Gamma(1) at the tip
    if (g_root != 0.0) streak(opt.r_root, c, s, -sw[j] * k * g_root);
    if (g_tip != 0.0) streak(1.0, c, s, sw[j] * k * g_tip);
  }
  return {rot, conv};
}

FlatWakeParts parts(const Eigen::Vector3d& p, double gamma0, const FlatWakeOptions& opt) {
  check_options(opt);
  if (!p.allFinite()) throw InvalidInput("flat wake: point must be finite");
  if (std::abs(p.z()) >= opt.gap) return integrate(p, gamma0, opt);
  // Inside the layer |z| < gap: from the value at +gap, v_z even and v_x, v_y odd in z.
  FlatWakeParts q = integrate(Eigen::Vector3d(p.x(), p.y(), opt.gap), gamma0, opt);
  const double f = p.z() / opt.gap;
  for (Eigen::Vector3d* v : {&q.rotational, &q.convected}) {
    v->x() *= f;
    v->y() *= f;
  }
  return q;
}

}  // namespace

double flat_wake_gamma0(double ct, FlatWakeLoading loading) {
  return (loading == FlatWakeLoading::kUniform ? 2.0 : 20.0) * kPi * ct;
}

double flat_wake_circulation(double r, double gamma0, const FlatWakeOptions& opt) {
  if (r < opt.r_root || r > 1.0) return 0.0;
  return gamma0 * shape(r, opt.loading);
}

FlatWakeParts flat_wake_parts_per_ct(const Eigen::Vector3d& p_over_R, const FlatWakeOptions& opt) {
  return parts(p_over_R, flat_wake_gamma0(1.0, opt.loading), opt);
}

Eigen::Vector3d flat_wake_velocity(const Eigen::Vector3d& p_over_R, double gamma0, const FlatWakeOptions& opt) {
  if (!(opt.mu > 0.0) || !std::isfinite(opt.mu))
    throw InvalidInput("flat wake: mu must be finite and > 0 (edgewise flow)");
  const FlatWakeParts q = parts(p_over_R, gamma0, opt);
  return q.rotational + q.convected / opt.mu;
}

Eigen::Vector3d flat_wake_velocity_per_ct(const Eigen::Vector3d& p_over_R, const FlatWakeOptions& opt) {
  return flat_wake_velocity(p_over_R, flat_wake_gamma0(1.0, opt.loading), opt);
}

}  // namespace rotorad
