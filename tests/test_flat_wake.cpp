// Flat-wake main-rotor downwash (core/flat_wake.h): normalisation, proportionality to C_T,
// decay upstream and to the side, the z and y (anti)symmetries, the time-averaged vortex system
// against a brute-force sum over many blades with cycloidal trailers, momentum theory (uniform
// disk: hub value C_T/(2 mu), twice that far downstream; Baskin loading: thrust-weighted mean =
// kappa C_T/(2 mu) with kappa from the Glauert series of the equivalent span loading), and
// finiteness on and around the wake layer.
#include "core/case_error.h"
#include "core/flat_wake.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace rotorad;
using V3 = Eigen::Vector3d;

namespace {

constexpr double kPi = 3.14159265358979323846;

void gauss(int n, std::vector<double>& x, std::vector<double>& w) {  // on [-1, 1]
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1, p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

// Straight vortex segment A -> B of circulation G (Biot-Savart, closed form).
V3 segment(const V3& P, const V3& A, const V3& B, double G) {
  const V3 r1 = P - A, r2 = P - B, r0 = B - A;
  const V3 c = r1.cross(r2);
  const double c2 = c.squaredNorm();
  if (c2 < 1e-24) return V3::Zero();
  return G / (4.0 * kPi) * c / c2 * r0.dot(r1 / r1.norm() - r2 / r2.norm());
}

// Independent model: nb blades (equally spaced phases), each a radial bound line of circulation
// Gamma(r)/nb in steps, trailing the steps along its cycloid r e(psi0 - tau) + mu tau x_V
// (counter-clockwise rotor, Omega = 1), truncated at L downstream. Per unit C_T.
V3 brute_force(const V3& P, double mu, int nb, int nr, double L, int seg_per_rev) {
  const double g0 = 20.0 * kPi;
  auto gam = [&](int i) {  // step value on radial interval i
    if (i < 0 || i >= nr) return 0.0;
    const double r = (i + 0.5) / nr;
    return g0 * r * r * (1.0 - r) / nb;
  };
  V3 v = V3::Zero();
  for (int b = 0; b < nb; ++b) {
    const double p0 = 2.0 * kPi * b / nb;
    const V3 e(std::cos(p0), -std::sin(p0), 0.0);
    for (int i = 0; i < nr; ++i) v += segment(P, (double(i) / nr) * e, (double(i + 1) / nr) * e, gam(i));
    for (int i = 0; i <= nr; ++i) {
      const double G = gam(i - 1) - gam(i);  // circulation lost at r_i leaves along the trailer
      if (G == 0.0) continue;
      const double r = double(i) / nr, tmax = L / mu;
      const int ns = int(tmax / (2.0 * kPi) * seg_per_rev) + 1;
      V3 A = r * e;
      for (int s = 1; s <= ns; ++s) {
        const double t = tmax * s / ns;
        const V3 B(r * std::cos(p0 - t) + mu * t, -r * std::sin(p0 - t), 0.0);
        v += segment(P, A, B, G);
        A = B;
      }
    }
  }
  return v;
}

V3 at_psi(double r, double psi_deg, double z) {  // psi from aft, counter-clockwise from above
  const double p = psi_deg * kPi / 180.0;
  return V3(r * std::cos(p), -r * std::sin(p), z);
}

}  // namespace

TEST_CASE("flat wake: Gamma_0 = 20 pi C_T is the Joukowsky thrust", "[flat_wake]") {
  std::vector<double> x, w;
  gauss(10, x, w);
  for (const auto loading : {FlatWakeLoading::kBaskin, FlatWakeLoading::kUniform}) {
    FlatWakeOptions opt;
    opt.loading = loading;
    for (const double ct : {0.006, 0.0113}) {
      const double g0 = flat_wake_gamma0(ct, loading);
      double s = 0.0;  // C_T = (1/pi) int_0^1 Gamma r dr (= 1/(2 pi^2) int int Gamma r dr dpsi)
      for (int k = 0; k < 10; ++k) {
        const double r = 0.5 + 0.5 * x[k];
        s += 0.5 * w[k] * flat_wake_circulation(r, g0, opt) * r;
      }
      CHECK(s / kPi == Approx(ct).epsilon(1e-13));
    }
  }
  CHECK(flat_wake_gamma0(0.006) == Approx(20.0 * kPi * 0.006));
  CHECK(flat_wake_circulation(2.0 / 3.0, 1.0, FlatWakeOptions{}) == Approx(4.0 / 27.0));
}

TEST_CASE("flat wake: velocity is proportional to C_T and splits as rot + conv/mu", "[flat_wake]") {
  FlatWakeOptions opt;
  opt.mu = 0.25;
  for (const V3& p : {V3(0.3, -0.4, 0.12), V3(2.5, 0.7, -0.3), V3(-0.8, 1.1, 0.02)}) {
    const V3 per_ct = flat_wake_velocity_per_ct(p, opt);
    for (const double ct : {0.006, 0.009}) {
      const V3 v = flat_wake_velocity(p, flat_wake_gamma0(ct), opt);
      CHECK((v / ct - per_ct).norm() < 1e-12 * per_ct.norm());
    }
    const FlatWakeParts q = flat_wake_parts_per_ct(p, opt);
    for (const double mu : {0.15, 0.4}) {
      opt.mu = mu;
      CHECK((flat_wake_velocity_per_ct(p, opt) - (q.rotational + q.convected / mu)).norm() < 1e-12 * per_ct.norm());
    }
    opt.mu = 0.25;
    CHECK(q.convected.norm() > 0.0);
    CHECK(q.rotational.norm() > 0.0);
  }
}

TEST_CASE("flat wake: decays far upstream and far to the side", "[flat_wake]") {
  FlatWakeOptions opt;
  opt.mu = 0.2;
  const double ref = flat_wake_velocity_per_ct(V3(0.5, 0.0, 0.1), opt).norm();
  REQUIRE(ref > 1.0);
  double prev = ref;
  for (const double x : {-3.0, -10.0, -40.0}) {  // bound vorticity: dipole-like, ~1/x^2
    const double v = flat_wake_velocity_per_ct(V3(x, 0.2, 0.1), opt).norm();
    CHECK(v < 0.5 * prev);
    prev = v;
  }
  CHECK(prev < 2e-3 * ref);
  for (const double side : {-1.0, 1.0}) {  // trailing sheet seen from the side: ~1/y^2
    prev = ref;
    for (const double y : {3.0, 10.0, 40.0}) {
      const double v = flat_wake_velocity_per_ct(V3(0.5, side * y, 0.1), opt).norm();
      CHECK(v < 0.5 * prev);
      prev = v;
    }
    CHECK(prev < 2e-3 * ref);
  }
}

TEST_CASE("flat wake: z -> -z makes v_z even and v_x, v_y odd", "[flat_wake]") {
  FlatWakeOptions opt;
  opt.mu = 0.3;
  for (const V3& p : {V3(0.3, -0.5, 0.2), V3(1.7, 0.4, 0.07), V3(-0.6, -0.9, 0.5), V3(0.5, 0.5, 0.03)}) {
    const V3 a = flat_wake_velocity_per_ct(p, opt);
    const V3 b = flat_wake_velocity_per_ct(V3(p.x(), p.y(), -p.z()), opt);
    const double tol = 1e-12 * a.norm();
    CHECK(std::abs(a.z() - b.z()) < tol);
    CHECK(std::abs(a.x() + b.x()) < tol);
    CHECK(std::abs(a.y() + b.y()) < tol);
    CHECK(std::abs(a.x()) + std::abs(a.y()) > 1e-3);  // the odd part is not trivially zero
  }
}

TEST_CASE("flat wake: y -> -y parities of the rotational and convected parts", "[flat_wake]") {
  // convected (1/mu) part: v_x, v_z even, v_y odd in y; rotational part: v_x, v_z odd, v_y even
  // (mirroring y reverses the rotation). In Baskin's axes (x, up, lateral) these are the
  // (vertical, lateral) parities (O,E), (E,E), (O,O) and (O,O), (E,O), (O,E) of the seed's Table 2.
  const FlatWakeOptions opt;
  for (const V3& p : {V3(0.3, -0.5, 0.2), V3(1.7, 0.4, -0.07), V3(-0.6, -0.9, 0.5)}) {
    const FlatWakeParts a = flat_wake_parts_per_ct(p, opt);
    const FlatWakeParts b = flat_wake_parts_per_ct(V3(p.x(), -p.y(), p.z()), opt);
    const double tc = 1e-11 * a.convected.norm(), tr = 1e-11 * a.rotational.norm();
    CHECK(std::abs(a.convected.x() - b.convected.x()) < tc);
    CHECK(std::abs(a.convected.y() + b.convected.y()) < tc);
    CHECK(std::abs(a.convected.z() - b.convected.z()) < tc);
    CHECK(std::abs(a.rotational.x() + b.rotational.x()) < tr);
    CHECK(std::abs(a.rotational.y() - b.rotational.y()) < tr);
    CHECK(std::abs(a.rotational.z() + b.rotational.z()) < tr);
    CHECK(std::abs(a.rotational.z()) > 1e-3);  // the total has no lateral symmetry
  }
}

TEST_CASE("flat wake: matches a brute-force average of cycloidal blade wakes", "[flat_wake]") {
  // Checks the reduction of the time-averaged cycloids to straight streaks, the vorticity
  // directions and the rotation sense, independently of the streak closed form.
  const double mu = 0.3;
  FlatWakeOptions opt;
  opt.mu = mu;
  opt.r_panels = 8;
  opt.psi_panels = 48;
  for (const V3& p : {V3(0.5, -0.7, 0.15), V3(-0.6, 0.5, -0.2), V3(1.5, 0.8, 0.3)}) {
    const V3 a = flat_wake_velocity_per_ct(p, opt);
    const V3 b = brute_force(p, mu, 60, 40, 40.0, 72);
    INFO("p = " << p.transpose() << "  model " << a.transpose() << "  brute " << b.transpose());
    CHECK((a - b).norm() < 5e-3 * a.norm());
  }
}

TEST_CASE("flat wake: uniform disk gives momentum theory at the hub and twice it downstream", "[flat_wake]") {
  FlatWakeOptions opt;
  opt.loading = FlatWakeLoading::kUniform;
  opt.gap = 0.005;
  opt.r_panels = 8;
  opt.psi_panels = 96;
  for (const double mu : {0.15, 0.3}) {
    opt.mu = mu;
    const double vm = flat_wake_momentum_downwash_per_ct(mu);  // C_T / (2 mu) per C_T
    const double hub = flat_wake_velocity_per_ct(V3(0.0, 0.0, 0.01), opt).z();
    const double far = flat_wake_velocity_per_ct(V3(200.0, 0.0, 0.01), opt).z();
    CHECK(hub == Approx(vm).epsilon(0.02));          // exact as z -> 0 (Coleman's skewed cylinder)
    CHECK(far == Approx(2.0 * hub).epsilon(0.005));  // fully developed wake
  }
}

TEST_CASE("flat wake: Baskin loading, factor 2 downstream and the induced-power mean", "[flat_wake]") {
  FlatWakeOptions opt;
  opt.mu = 0.2;
  // Fore-aft symmetric loading: the convected part at x = 0 is exactly half of its value far
  // downstream at the same (y, z); the rotational part vanishes on the axis.
  for (const V3& p : {V3(0.0, 0.0, 0.1), V3(0.0, 0.5, 0.1), V3(0.0, -0.8, 0.3)}) {
    const double near = flat_wake_parts_per_ct(p, opt).convected.z();
    const double far = flat_wake_parts_per_ct(V3(200.0, p.y(), p.z()), opt).convected.z();
    CHECK(far == Approx(2.0 * near).epsilon(0.005));
  }
  const double hub = flat_wake_velocity_per_ct(V3(0.0, 0.0, 0.1), opt).z();
  CHECK(flat_wake_velocity_per_ct(V3(200.0, 0.0, 0.1), opt).z() == Approx(2.0 * hub).epsilon(0.005));
  // Gamma(0) = 0: no load at the hub, so the hub downwash tends to 0 as z -> 0 (Coleman's hub
  // value for each uniformly loaded sub-disk, summed): it is 0.35 C_T/(2 mu) at z = 0.1 R.
  CHECK(hub > 0.2 * flat_wake_momentum_downwash_per_ct(opt.mu));
  CHECK(hub < 0.5 * flat_wake_momentum_downwash_per_ct(opt.mu));

  // Momentum: mean downwash over the disk weighted by the thrust density (induced power / T)
  // = kappa C_T / (2 mu), kappa = sum n A_n^2 / A_1^2 from the Glauert series of the equivalent
  // span loading l(y) = int Gamma dx (Trefftz plane; Munk's stagger theorem).
  std::vector<double> x, w;
  gauss(24, x, w);
  auto ell = [&](double y) {
    const double h = std::sqrt(std::max(0.0, 1.0 - y * y));
    double s = 0.0;
    for (int k = 0; k < 24; ++k) {
      const double xx = h * x[k], r = std::sqrt(xx * xx + y * y);
      s += w[k] * h * r * r * (1.0 - r);
    }
    return s;
  };
  std::vector<double> A(30, 0.0);
  const int nt = 200;
  for (int n = 1; n < 30; n += 2) {
    for (int j = 0; j < nt; ++j) {
      const double th = kPi * (j + 0.5) / nt;
      A[n] += 2.0 / nt * ell(std::cos(th)) * std::sin(n * th);
    }
  }
  double sum = 0.0;
  for (int n = 1; n < 30; ++n) sum += n * A[n] * A[n];
  const double kappa = sum / (A[1] * A[1]);
  CHECK(kappa == Approx(1.1905).epsilon(1e-3));

  // thrust-weighted disk mean at z = 0.04 and 0.02, Richardson-extrapolated to the disk
  auto mean_at = [&](double z) {
    FlatWakeOptions o = opt;
    o.gap = 0.5 * z;
    o.r_panels = int(std::ceil(0.16 / z));
    o.psi_panels = int(std::ceil(0.96 / z));
    std::vector<double> rx, rw;
    gauss(12, rx, rw);
    const int np = 24;
    double num = 0.0, den = 0.0;
    for (int i = 0; i < 12; ++i) {
      const double r = 0.5 + 0.5 * rx[i], g = r * r * (1.0 - r);
      for (int j = 0; j < np; ++j)
        num += rw[i] * r * g * flat_wake_velocity_per_ct(at_psi(r, 360.0 * (j + 0.5) / np, z), o).z(),
            den += rw[i] * r * g;
    }
    return num / den;
  };
  const double m = 2.0 * mean_at(0.02) - mean_at(0.04);
  CHECK(m == Approx(kappa * flat_wake_momentum_downwash_per_ct(opt.mu)).epsilon(0.01));
}

TEST_CASE("flat wake: the vortex system is closed (curl-free velocity off the sheet)", "[flat_wake]") {
  // A missing root or tip vortex, or trailers inconsistent with Gamma'(r), leaves the vorticity
  // non-solenoidal and the Biot-Savart velocity rotational outside the sheet.
  struct Case {
    FlatWakeLoading loading;
    double r_root;
  };
  for (const Case& c : {Case{FlatWakeLoading::kBaskin, 0.0}, Case{FlatWakeLoading::kBaskin, 0.3},
                        Case{FlatWakeLoading::kUniform, 0.0}, Case{FlatWakeLoading::kUniform, 0.3}}) {
    FlatWakeOptions opt;
    opt.loading = c.loading;
    opt.r_root = c.r_root;
    opt.mu = 0.25;
    for (const V3& p : {V3(0.2, -0.3, 0.35), V3(1.6, 0.5, -0.4)}) {
      const double h = 1e-4;
      Eigen::Matrix3d J;  // J(i, j) = d v_i / d p_j
      for (int j = 0; j < 3; ++j) {
        V3 dp = V3::Zero();
        dp(j) = h;
        J.col(j) = (flat_wake_velocity_per_ct(p + dp, opt) - flat_wake_velocity_per_ct(p - dp, opt)) / (2 * h);
      }
      const V3 curl(J(2, 1) - J(1, 2), J(0, 2) - J(2, 0), J(1, 0) - J(0, 1));
      INFO("r_root " << c.r_root << " p " << p.transpose() << " curl " << curl.transpose());
      CHECK(curl.norm() < 1e-5 * J.norm());
      CHECK(std::abs(J.trace()) < 1e-5 * J.norm());  // and divergence-free (Biot-Savart)
    }
  }
}

TEST_CASE("flat wake: finite everywhere, continuous through the layer edge", "[flat_wake]") {
  FlatWakeOptions opt;
  opt.mu = 0.15;
  opt.r_panels = 2;
  opt.psi_panels = 12;
  for (const double r_root : {0.0, 0.0466}) {
    opt.r_root = r_root;
    for (const double x : {-2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 6.0})
      for (const double y : {-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5})
        for (const double z : {-0.5, -0.05, -1e-3, 0.0, 1e-3, 0.05, 0.5}) {
          const V3 v = flat_wake_velocity_per_ct(V3(x, y, z), opt);
          INFO("p = " << x << " " << y << " " << z);
          CHECK(v.allFinite());
        }
    for (const double t : {0.0, 0.5, 1.0}) CHECK(flat_wake_velocity_per_ct(at_psi(t, 30.0, 0.0), opt).allFinite());
  }
  opt.r_root = 0.0;
  for (const V3& p : {V3(0.0, 0.0, 1.0), V3(0.7, -0.3, 1.0), V3(3.0, 0.9, -1.0)}) {
    const V3 in = flat_wake_velocity_per_ct(V3(p.x(), p.y(), p.z() * opt.gap * (1.0 - 1e-9)), opt);
    const V3 out = flat_wake_velocity_per_ct(V3(p.x(), p.y(), p.z() * opt.gap * (1.0 + 1e-9)), opt);
    CHECK((in - out).norm() < 1e-6 * out.norm());
  }
  // in the layer: v_z constant, in-plane parts linear in z through 0
  const V3 mid = flat_wake_velocity_per_ct(V3(0.7, -0.3, 0.0), opt);
  const V3 edge = flat_wake_velocity_per_ct(V3(0.7, -0.3, opt.gap), opt);
  CHECK(mid.z() == Approx(edge.z()));
  CHECK(mid.head<2>().norm() == Approx(0.0).margin(1e-14));
  const V3 inside = flat_wake_velocity_per_ct(V3(0.7, -0.3, -0.2 * opt.gap), opt);
  CHECK(inside.z() == Approx(edge.z()));
  CHECK((inside.head<2>() + 0.2 * edge.head<2>()).norm() < 1e-12 * edge.norm());
}

TEST_CASE("flat wake: invalid options are rejected as the library's input error", "[flat_wake]") {
  FlatWakeOptions opt;
  const V3 p(0.5, 0.2, 0.1);
  opt.mu = 0.0;
  CHECK_THROWS_AS(flat_wake_velocity_per_ct(p, opt), InvalidInput);
  opt = FlatWakeOptions{};
  opt.gap = 0.0;
  CHECK_THROWS_AS(flat_wake_velocity_per_ct(p, opt), InvalidInput);
  opt = FlatWakeOptions{};
  opt.n_r = 0;
  CHECK_THROWS_AS(flat_wake_velocity_per_ct(p, opt), InvalidInput);
  opt = FlatWakeOptions{};
  CHECK_THROWS_AS(flat_wake_velocity_per_ct(V3(NAN, 0.0, 0.1), opt), InvalidInput);
}
