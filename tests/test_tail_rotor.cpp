// Tail rotor (core/tail_rotor.h): hover momentum/blade-element theory, thrust versus collective,
// the delta-3 sign, the blockage factor, the wind-axis closed forms and an independent
// brute-force blade-element integration, the frame conventions of eq. 147-148, AD derivatives
// against central differences, non-convergence reporting and robustness (no NaN).
#include "core/tail_rotor.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <functional>

using namespace rotorad;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 0.002377;  // slug/ft^3

TailRotorParameters uh60() { return TailRotorParameters{}; }  // seed Table 10 defaults

TailRotorParameters tight(TailRotorParameters p) {
  p.tolerance = 1e-13;
  p.max_iterations = 200;
  return p;
}

TailRotorResult<double> solve(const TailRotorParameters& p, const Eigen::Vector3d& v, double theta, double rho = kRho) {
  return tail_rotor_loads<double>(p, v, theta, rho);
}

struct Derived {  // nondimensional constants, computed here independently of the header
  double sigma, a, eps, B, th1, K1, gamma, nu2, tip_speed, qA;
};

Derived derived(const TailRotorParameters& p, double rho = kRho) {
  Derived d;
  const double chord = 2.0 * p.semichord;
  d.sigma = p.blade_count * chord / (kPi * p.radius);
  d.a = p.lift_slope;
  d.eps = p.hinge_offset / p.radius;
  d.B = p.tip_loss;
  d.th1 = p.twist * p.radius;
  d.K1 = p.tan_delta3;
  d.gamma = rho * p.lift_slope * chord * std::pow(p.radius, 4) / p.blade_flap_inertia;
  d.nu2 = 1.0 + p.hinge_offset * p.blade_mass * p.blade_cg / p.blade_flap_inertia +
          p.flap_spring / (p.blade_flap_inertia * p.omega * p.omega);
  d.tip_speed = p.omega * p.radius;
  d.qA = rho * kPi * p.radius * p.radius * d.tip_speed * d.tip_speed;
  return d;
}

// Hover: uniform inflow, coning a0 with delta-3 (theta_eff = theta_0 - K1 a0), momentum
// lambda = sqrt(C_T / 2); solved by bisection on lambda (C_T > 0).
struct HoverSolution {
  double lambda, a0, ct;
};

HoverSolution hover_closed_form(const TailRotorParameters& p, double theta0) {
  const Derived d = derived(p);
  const double e = d.eps, B = d.B;
  const auto D = [&](int n) { return std::pow(B, n) - std::pow(e, n); };
  const double m2 = D(3) / 3 - e * D(2) / 2;  // Int (x - eps) x dx
  const double m3 = D(4) / 4 - e * D(3) / 3;  // Int (x - eps) x^2 dx
  const double m4 = D(5) / 5 - e * D(4) / 4;  // Int (x - eps) x^3 dx
  const double G = d.gamma / (2.0 * d.nu2);
  const auto a0_of = [&](double lam) { return G * (theta0 * m3 + d.th1 * m4 - lam * m2) / (1.0 + G * d.K1 * m3); };
  const auto ct_of = [&](double lam) {
    const double th = theta0 - d.K1 * a0_of(lam);
    return 0.5 * d.sigma * d.a * (th * D(3) / 3 + d.th1 * D(4) / 4 - lam * D(2) / 2);
  };
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid * mid - ct_of(mid) / 2 > 0)
      hi = mid;
    else
      lo = mid;
  }
  const double lam = 0.5 * (lo + hi);
  return {lam, a0_of(lam), ct_of(lam)};
}

// Wind-axis closed forms (mu_y = 0), as derived in the header comment: C_T / (sigma a / 2) and
// the residuals of the mean, cos and sin flap equations.
std::array<double, 4> wind_closed_forms(const Derived& d, double mu, double lam, double t0, double a0, double a1,
                                        double b1) {
  const double e = d.eps, B = d.B, k1 = d.K1, G = d.gamma, n2 = d.nu2, t1 = d.th1;
  const double D1 = B - e, D2 = B * B - e * e, D3 = B * B * B - e * e * e, D4 = std::pow(B, 4) - std::pow(e, 4);
  const double b2 = (B - e) * (B - e), te = t0 - k1 * a0, mu2 = mu * mu;
  const double ct = te * (D3 / 3 + mu2 * D1 / 2) + t1 * (D4 / 4 + mu2 * D2 / 4) - lam * D2 / 2 +
                    mu * (e * (B - e) * a1 + k1 * D2 * b1) / 2;
  const double E0 =
      n2 * a0 -
      G * (te * b2 * (3 * B * B + 2 * B * e + e * e + 3 * mu2) / 24 +
           t1 * b2 * (12 * B * B * B + 9 * B * B * e + 6 * B * e * e + 3 * e * e * e + mu2 * (10 * B + 5 * e)) / 120 -
           lam * b2 * (2 * B + e) / 12 + mu * b2 * (3 * e * a1 + 2 * k1 * (2 * B + e) * b1) / 24);
  const double Ec =
      (n2 - 1) * a1 -
      (G * b2 * (mu * (2 * B + e) * a0 / 3 - (6 * B * B - 4 * B * e - 2 * e * e + 3 * mu2) * b1 / 12) / 4 -
       G * k1 * a1 * (6 * std::pow(B, 4) - 8 * B * B * B * e + 2 * std::pow(e, 4) + 3 * mu2 * b2) / 48);
  const double Es =
      (n2 - 1) * b1 - (G * b2 *
                           ((6 * B * B - 4 * B * e - 2 * e * e - 3 * mu2) * a1 / 12 - 2 * mu * (2 * B + e) * te / 3 -
                            mu * (3 * B * B + 2 * B * e + e * e) * t1 / 3 + mu * lam) /
                           4 -
                       G * k1 * b1 * (6 * std::pow(B, 4) - 8 * B * B * B * e + 2 * std::pow(e, 4) + 9 * mu2 * b2) / 48);
  return {ct, E0, Ec, Es};
}

// Brute-force dimensional blade-element integration in wind axes (x forward, y right, z down),
// from element vectors, with the model's inflow and flapping: 64 azimuths, 5-point Gauss on the
// span. The hub moment uses the other form, Int r dL - (I_b + e S_b)(beta_tt + Omega^2 beta).
struct BruteLoads {
  Eigen::Vector3d force, moment;  // wind axes
};

BruteLoads brute_force(const TailRotorParameters& p, double rho, double V, double lam, double theta0, double a0,
                       double a1, double b1) {
  const double W = p.omega, R = p.radius, e = p.hinge_offset, c = 2 * p.semichord, a = p.lift_slope;
  const double Sb = p.blade_mass * p.blade_cg;
  const std::array<double, 5> xg{0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
  const std::array<double, 5> wg{0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                                 0.2369268850561891};
  const int N = 64;
  BruteLoads out{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const Eigen::Vector3d up(0, 0, -1), hub_motion(V, 0, 0);
  const Eigen::Vector3d air = -hub_motion + Eigen::Vector3d(0, 0, lam * W * R);  // rel. hub
  for (int j = 0; j < N; ++j) {
    const double psi = 2 * kPi * j / N, cp = std::cos(psi), sp = std::sin(psi);
    const double beta = a0 - a1 * cp - b1 * sp;
    const double beta_dot = W * (a1 * sp - b1 * cp), beta_ddot = W * W * (a1 * cp + b1 * sp);
    const Eigen::Vector3d er(-cp, sp, 0), et(sp, cp, 0);
    const Eigen::Vector3d n = up - beta * er;  // flapped blade normal (small angle)
    double lift_moment = 0;
    const auto element = [&](double r, double w, bool lifting) {
      const Eigen::Vector3d v_el = W * r * et + (r - e) * beta_dot * up;
      const Eigen::Vector3d rel = air - v_el;
      const double UT = -rel.dot(et), UP = -rel.dot(n);
      const double th = theta0 + p.twist * r - p.tan_delta3 * beta;
      const double aUT = th * UT - UP;  // alpha * U_T
      const double dL = lifting ? 0.5 * rho * c * a * aUT * UT : 0.0;
      const double dD =
          0.5 * rho * c *
          ((lifting ? a * aUT * UP : 0.0) + p.drag_d0 * UT * UT + p.drag_d1 * aUT * UT + p.drag_d2 * aUT * aUT);
      const Eigen::Vector3d dF = dL * n - dD * et;
      out.force += w * dF;
      out.moment += w * (r * er).cross(-dD * et);  // torque of the drag
      lift_moment += w * r * dL;
    };
    const double rB = p.tip_loss * R;
    for (int i = 0; i < 5; ++i) {  // lifting part e..BR and the tip e-free part BR..R
      element(0.5 * (rB + e) + 0.5 * (rB - e) * xg[i], 0.5 * (rB - e) * wg[i], true);
      element(0.5 * (R + rB) + 0.5 * (R - rB) * xg[i], 0.5 * (R - rB) * wg[i], false);
    }
    const double m_flap = lift_moment - (p.blade_flap_inertia + e * Sb) * (beta_ddot + W * W * beta);
    out.moment += m_flap * er.cross(up);
  }
  out.force *= double(p.blade_count) / N;
  out.moment *= double(p.blade_count) / N;
  return out;
}

// AD (AutoDiffN<8>) Jacobian of (force_T, moment_T) w.r.t. (V_x, V_y, V_z, theta_0).
template <typename AD>
Eigen::Matrix<double, 6, 4> ad_jacobian(const TailRotorParameters& p, const Eigen::Vector3d& v, double theta, int nder,
                                        bool* converged = nullptr) {
  Vec3<AD> va;
  for (int i = 0; i < 3; ++i) va(i) = AD(v(i), nder, i);
  const AD th(theta, nder, 3);
  const auto r = tail_rotor_loads<AD>(p, va, th, kRho);
  if (converged) *converged = r.converged;
  Eigen::Matrix<double, 6, 4> J;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      J(i, j) = r.force_T(i).derivatives()(j);
      J(3 + i, j) = r.moment_T(i).derivatives()(j);
    }
  return J;
}

Eigen::Matrix<double, 6, 4> cd_jacobian(const TailRotorParameters& p, const Eigen::Vector3d& v, double theta) {
  Eigen::Matrix<double, 6, 4> J;
  const auto outputs = [&](const Eigen::Vector3d& vv, double th) {
    const auto r = solve(p, vv, th);
    Eigen::Matrix<double, 6, 1> y;
    y << r.force_T, r.moment_T;
    return y;
  };
  for (int j = 0; j < 4; ++j) {
    const double h = j < 3 ? 1e-3 : 1e-5;
    Eigen::Vector3d vp = v, vm = v;
    double tp = theta, tm = theta;
    if (j < 3)
      vp(j) += h, vm(j) -= h;
    else
      tp += h, tm -= h;
    J.col(j) = (outputs(vp, tp) - outputs(vm, tm)) / (2 * h);
  }
  return J;
}

// Relative comparison; entries far below the largest of their row (inputs scaled by 100 ft/s and
// 1 rad) are compared against 1e-3 of that row maximum instead (central-difference rounding).
void check_jacobians(const Eigen::Matrix<double, 6, 4>& ad, const Eigen::Matrix<double, 6, 4>& cd, double rel) {
  const Eigen::Vector4d scale(100.0, 100.0, 100.0, 1.0);
  for (int i = 0; i < 6; ++i) {
    const double row = (cd.row(i).transpose().cwiseAbs().cwiseProduct(scale)).maxCoeff();
    for (int j = 0; j < 4; ++j) {
      INFO("output " << i << " input " << j << ": AD " << ad(i, j) << " CD " << cd(i, j));
      CHECK(std::abs(ad(i, j) - cd(i, j)) * scale(j) <= rel * std::max(std::abs(cd(i, j)) * scale(j), 1e-3 * row));
    }
  }
}

bool all_finite(const TailRotorResult<double>& r) {
  return r.force_T.allFinite() && r.moment_T.allFinite() && std::isfinite(r.lambda) && std::isfinite(r.flap_a0) &&
         std::isfinite(r.flap_a1) && std::isfinite(r.flap_b1) && std::isfinite(r.mu) && std::isfinite(r.wind_azimuth) &&
         std::isfinite(r.residual);
}

}  // namespace

TEST_CASE("hover: inflow and thrust are momentum and blade-element theory", "[tail_rotor]") {
  SECTION("UH-60A tail rotor: hinge offset, delta-3 coning, tip loss, twist") {
    const TailRotorParameters p = tight(uh60());
    const Derived d = derived(p);
    for (const double theta : {0.3, 0.45, 0.6}) {
      const HoverSolution h = hover_closed_form(p, theta);
      const auto r = solve(p, Eigen::Vector3d::Zero(), theta);
      REQUIRE(r.converged);
      CHECK(r.lambda == Approx(h.lambda).epsilon(1e-9));
      CHECK(r.lambda == Approx(std::sqrt(value_of(r.thrust_coefficient) / 2)).epsilon(1e-9));
      CHECK(r.flap_a0 == Approx(h.a0).epsilon(1e-9));
      CHECK(r.thrust == Approx(d.qA * h.ct).epsilon(1e-9));
      CHECK(r.force_T.z() == Approx(-r.thrust * p.thrust_loss).epsilon(1e-12));
      // hover: no in-plane loads, no cyclic flapping
      CHECK(std::abs(r.force_T.x()) + std::abs(r.force_T.y()) <= 1e-9 * r.thrust);
      CHECK(std::abs(r.moment_T.x()) + std::abs(r.moment_T.y()) <= 1e-9 * r.thrust * p.radius);
      CHECK(std::abs(r.flap_a1_T) + std::abs(r.flap_b1_T) <= 1e-12);
    }
  }
  SECTION("classic untwisted/twisted blade without offset or delta-3, and the hover torque") {
    TailRotorParameters p = tight(uh60());
    p.hinge_offset = 0.0;
    p.tan_delta3 = 0.0;
    p.drag_d1 = p.drag_d2 = 0.0;
    const Derived d = derived(p);
    for (const double twist : {0.0, -0.05458}) {
      p.twist = twist;
      const double theta = 0.35, th1 = twist * p.radius, B = p.tip_loss;
      // C_T = (sigma a / 2)(theta_0 B^3 / 3 + theta_t B^4 / 4 - lambda B^2 / 2), lambda = sqrt(C_T/2)
      double lo = 0, hi = 1;
      for (int i = 0; i < 200; ++i) {
        const double lam = 0.5 * (lo + hi);
        const double ct = 0.5 * d.sigma * d.a * (theta * B * B * B / 3 + th1 * B * B * B * B / 4 - lam * B * B / 2);
        (lam * lam > ct / 2 ? hi : lo) = lam;
      }
      const double lam = 0.5 * (lo + hi);
      const double ct = 2 * lam * lam;
      const auto r = solve(p, Eigen::Vector3d::Zero(), theta);
      CHECK(r.lambda == Approx(lam).epsilon(1e-9));
      CHECK(r.thrust_coefficient == Approx(ct).epsilon(1e-9));
      // C_Q = lambda C_T + sigma d0 / 8 (profile drag on the whole blade, induced on 0..B)
      const double cq = lam * ct + d.sigma * p.drag_d0 / 8;
      CHECK(r.torque == Approx(d.qA * p.radius * cq).epsilon(1e-9));
      CHECK(r.moment_T.z() == Approx(r.torque).epsilon(1e-15));
    }
  }
}

TEST_CASE("thrust grows with collective; zero pitch, negative pitch", "[tail_rotor]") {
  const TailRotorParameters p = uh60();
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-150, 20, 10)}) {
    double previous = -1e300;
    for (double theta = -0.5; theta <= 0.8; theta += 0.05) {
      const auto r = solve(p, v, theta);
      REQUIRE(r.converged);
      REQUIRE(all_finite(r));
      CHECK(r.thrust > previous);
      previous = r.thrust;
    }
  }
  TailRotorParameters flat = uh60();
  flat.twist = 0.0;
  const double t_ref = solve(flat, Eigen::Vector3d::Zero(), 0.3).thrust;
  const auto zero = solve(flat, Eigen::Vector3d::Zero(), 0.0);
  CHECK(zero.converged);
  CHECK(std::abs(zero.thrust) <= 1e-9 * t_ref);
  CHECK(std::abs(zero.lambda) <= 1e-6);
  CHECK(zero.torque > 0.0);  // profile drag only
  const auto neg = solve(flat, Eigen::Vector3d::Zero(), -0.3);
  CHECK(neg.converged);
  CHECK(all_finite(neg));
  CHECK(neg.thrust < 0.0);
  CHECK(neg.lambda < 0.0);                            // the wake goes the other way
  CHECK(neg.thrust == Approx(-t_ref).epsilon(1e-9));  // the untwisted hovering rotor is odd in pitch
  CHECK(neg.force_T.z() > 0.0);
  const auto neg_ff = solve(uh60(), Eigen::Vector3d(-200, 0, 0), -0.2);
  CHECK(neg_ff.converged);
  CHECK(all_finite(neg_ff));
  CHECK(neg_ff.thrust < 0.0);
}

TEST_CASE("delta-3: flapping up lowers the pitch", "[tail_rotor]") {
  TailRotorParameters p0 = uh60(), p7 = uh60();
  p0.tan_delta3 = 0.0;
  p7.tan_delta3 = 0.7;
  for (const Eigen::Vector3d& v :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-150, 0, 0), Eigen::Vector3d(-60, -200, 5)}) {
    const auto r0 = solve(p0, v, 0.45), r7 = solve(p7, v, 0.45);
    REQUIRE(r0.converged);
    REQUIRE(r7.converged);
    CHECK(r0.flap_a0 > 0.0);
    CHECK(r7.flap_a0 < r0.flap_a0);  // coning lowers the pitch: less coning, less thrust
    CHECK(r7.thrust < r0.thrust);
    if (v.norm() > 0) {  // the coupling stiffens the flapping: smaller cyclic response
      CHECK(std::hypot(r7.flap_a1, r7.flap_b1) < std::hypot(r0.flap_a1, r0.flap_b1));
      CHECK(r0.flap_a1 > 0.0);  // blow-back without the coupling
    }
  }
  // with delta-3 the pitch is theta_0 - K1 a0: the same thrust as a K1 = 0 rotor at that pitch,
  // in hover where the coning is the only flapping
  const auto r7 = solve(tight(p7), Eigen::Vector3d::Zero(), 0.45);
  const auto r0 = solve(tight(p0), Eigen::Vector3d::Zero(), 0.45 - 0.7 * r7.flap_a0);
  CHECK(r0.thrust == Approx(r7.thrust).epsilon(1e-9));
}

TEST_CASE("blockage factor (eq. 150-151)", "[tail_rotor]") {
  const TailRotorParameters p = uh60();  // TR_loss 0.7, TR_brk 0.8
  CHECK(tail_rotor_blockage(p, 0.0) == Approx(0.7).epsilon(1e-15));
  CHECK(tail_rotor_blockage(p, 0.4) == Approx(0.85).epsilon(1e-15));
  CHECK(tail_rotor_blockage(p, 0.8) == Approx(1.0).epsilon(1e-15));
  CHECK(tail_rotor_blockage(p, 0.9) == 1.0);
  CHECK(tail_rotor_blockage(p, 2.0) == 1.0);
  const double tip_speed = p.omega * p.radius;
  const auto r = solve(p, Eigen::Vector3d(-0.4 * tip_speed, 0, 0), 0.4);
  CHECK(r.mu == Approx(0.4));
  CHECK(r.blockage == Approx(0.85));
  CHECK(r.force_T.z() == Approx(-0.85 * r.thrust).epsilon(1e-12));
}

TEST_CASE("wind-axis closed forms and a brute-force blade-element integration", "[tail_rotor]") {
  TailRotorParameters p = tight(uh60());
  p.drag_d0 = 0.0087, p.drag_d1 = -0.0216, p.drag_d2 = 0.4;  // notional drag polar
  const Derived d = derived(p);
  for (const double V : {60.0, 150.0, 250.0}) {
    const Eigen::Vector3d v(-V, 0, 12);  // hub flies along +x_T: wind axes = T axes
    const double theta = 0.42;
    const auto r = solve(p, v, theta);
    REQUIRE(r.converged);
    CHECK(r.wind_azimuth == 0.0);
    const double mu = V / d.tip_speed;
    CHECK(r.mu == Approx(mu).epsilon(1e-14));
    CHECK(r.mu_z == Approx(12 / d.tip_speed).epsilon(1e-14));
    const auto cf = wind_closed_forms(d, mu, r.lambda, theta, r.flap_a0, r.flap_a1, r.flap_b1);
    CHECK(r.thrust_coefficient == Approx(0.5 * d.sigma * d.a * cf[0]).epsilon(1e-12));
    for (int i = 1; i < 4; ++i) CHECK(std::abs(cf[i]) <= 1e-13);
    // momentum (eq. 144)
    CHECK(r.lambda == Approx(r.mu_z + r.thrust_coefficient / (2 * std::hypot(mu, r.lambda))).epsilon(1e-10));
    const BruteLoads b = brute_force(p, kRho, V, r.lambda, theta, r.flap_a0, r.flap_a1, r.flap_b1);
    const double fs = r.thrust, ms = r.thrust * p.radius;
    CHECK(std::abs(-b.force.z() - r.thrust) <= 1e-10 * fs);
    CHECK(std::abs(-b.force.x() - r.h_force) <= 1e-10 * fs);
    CHECK(std::abs(b.force.y() - r.y_force) <= 1e-10 * fs);
    CHECK(std::abs(b.moment.z() - r.torque) <= 1e-10 * ms);
    CHECK(std::abs(b.moment.x() - r.roll_moment) <= 1e-10 * ms);
    CHECK(std::abs(b.moment.y() - r.pitch_moment) <= 1e-10 * ms);
    CHECK(r.h_force > 0.0);  // rearward
    CHECK(r.torque > 0.0);
  }
}

TEST_CASE("classic limit: central hinge, no spring, no delta-3, full blade", "[tail_rotor]") {
  TailRotorParameters p = tight(uh60());
  p.hinge_offset = 0.0, p.flap_spring = 0.0, p.tan_delta3 = 0.0, p.tip_loss = 1.0;
  const Derived d = derived(p);
  REQUIRE(d.nu2 == 1.0);
  const double V = 150, theta = 0.45, mu = V / d.tip_speed;
  const auto r = solve(p, Eigen::Vector3d(-V, 0, 0), theta);
  const double lam = r.lambda, g = d.gamma;
  CHECK(r.flap_a0 ==
        Approx(g * (theta * (1 + mu * mu) / 8 + d.th1 * (1.0 / 10 + mu * mu / 12) - lam / 6)).epsilon(1e-10));
  CHECK(r.flap_a1 == Approx(2 * mu * (4 * theta / 3 + d.th1 - lam) / (1 - mu * mu / 2)).epsilon(1e-10));
  CHECK(r.flap_b1 == Approx(4.0 / 3 * mu * r.flap_a0 / (1 + mu * mu / 2)).epsilon(1e-10));
  // centrally hinged, no spring: no hub moment
  CHECK(std::abs(r.moment_T.x()) + std::abs(r.moment_T.y()) <= 1e-10 * r.thrust * p.radius);
}

TEST_CASE("frames: eq. 147-148 and rotation of the wind about the shaft", "[tail_rotor]") {
  const TailRotorParameters p = tight(uh60());
  const auto base = solve(p, Eigen::Vector3d(-180, 0, 6), 0.45);
  // eq. 147-148 with beta_r = 0: F = (-H, Y, -T f_blk), M = (L, M, Q)
  CHECK(base.force_T.x() == Approx(-base.h_force));
  CHECK(base.force_T.y() == Approx(base.y_force));
  CHECK(base.moment_T.x() == Approx(base.roll_moment));
  CHECK(base.moment_T.y() == Approx(base.pitch_moment));
  CHECK(base.moment_T.z() == Approx(base.torque));
  for (const double br : {0.7, 2.0, -2.6}) {
    const double cb = std::cos(br), sb = std::sin(br);
    // the hub flies along x_W = (cos br, sin br): air velocity -180 x_W
    const auto r = solve(p, Eigen::Vector3d(-180 * cb, -180 * sb, 6), 0.45);
    CHECK(r.wind_azimuth == Approx(br));
    const double H = base.h_force, Y = base.y_force, L = base.roll_moment, M = base.pitch_moment;
    const double fs = base.thrust, ms = base.thrust * p.radius;
    CHECK(std::abs(r.force_T.x() - (-H * cb - Y * sb)) <= 1e-10 * fs);
    CHECK(std::abs(r.force_T.y() - (-H * sb + Y * cb)) <= 1e-10 * fs);
    CHECK(std::abs(r.force_T.z() - base.force_T.z()) <= 1e-10 * fs);
    CHECK(std::abs(r.moment_T.x() - (L * cb - M * sb)) <= 1e-10 * ms);
    CHECK(std::abs(r.moment_T.y() - (L * sb + M * cb)) <= 1e-10 * ms);
    CHECK(std::abs(r.moment_T.z() - base.moment_T.z()) <= 1e-10 * ms);
    CHECK(r.flap_a1 == Approx(base.flap_a1).epsilon(1e-9));
    CHECK(r.flap_b1 == Approx(base.flap_b1).epsilon(1e-9));
    CHECK(r.flap_a0 == Approx(base.flap_a0).epsilon(1e-12));
  }
  // the advancing side is +y_W: more dynamic pressure there, and the blades turn about -z_T
  // (the torque of the drag is along +z_T)
  CHECK(base.torque > 0.0);
}

TEST_CASE("AD derivatives match central differences of the converged solution", "[tail_rotor][ad]") {
  const std::array<Eigen::Vector3d, 4> cases{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-150, 20, 8),
                                             Eigen::Vector3d(10, 60, -20), Eigen::Vector3d(0, 0, 25)};
  const std::array<double, 4> thetas{0.4, 0.45, 0.3, 0.5};
  for (std::size_t c = 0; c < cases.size(); ++c) {
    INFO("case " << c);
    const TailRotorParameters pt = tight(uh60());
    const auto cd = cd_jacobian(pt, cases[c], thetas[c]);
    bool conv = false;
    const auto ad_tight = ad_jacobian<AutoDiffN<8>>(pt, cases[c], thetas[c], 8, &conv);
    CHECK(conv);
    check_jacobians(ad_tight, cd, 1e-6);
    // with the seed's loose tolerance the AD derivatives are still those of the converged
    // solution (implicit-function step), not of the iteration history
    const auto ad_loose = ad_jacobian<AutoDiffN<8>>(uh60(), cases[c], thetas[c], 8, &conv);
    CHECK(conv);
    check_jacobians(ad_loose, cd, 1e-6);
    // the other scalar types agree
    const auto ad16 = ad_jacobian<AutoDiffN<16>>(uh60(), cases[c], thetas[c], 16);
    const auto addyn = ad_jacobian<AutoDiffDynamic>(uh60(), cases[c], thetas[c], 4);
    CHECK((ad16 - ad_loose).norm() <= 1e-12 * ad_loose.norm());
    CHECK((addyn - ad_loose).norm() <= 1e-12 * ad_loose.norm());
  }
  // values of the AD solution equal the double solution
  const auto rd = solve(uh60(), cases[1], thetas[1]);
  Vec3<AutoDiffN<8>> va(AutoDiffN<8>(cases[1](0), 8, 0), AutoDiffN<8>(cases[1](1), 8, 1),
                        AutoDiffN<8>(cases[1](2), 8, 2));
  const auto ra = tail_rotor_loads<AutoDiffN<8>>(uh60(), va, AutoDiffN<8>(thetas[1], 8, 3), kRho);
  CHECK(ra.thrust.value() == Approx(rd.thrust).epsilon(1e-14));
  CHECK(ra.iterations == rd.iterations);
}

TEST_CASE("non-convergence is reported", "[tail_rotor]") {
  TailRotorParameters p = uh60();
  p.max_iterations = 1;
  // near zero thrust in hover the momentum balance is strongly nonlinear (lambda ~ sqrt(C_T))
  const auto r = solve(p, Eigen::Vector3d::Zero(), 0.2);
  CHECK_FALSE(r.converged);
  CHECK(r.residual > p.tolerance);
  CHECK(r.iterations == 1);
  CHECK(all_finite(r));
  p.max_iterations = 40;
  const auto ok = solve(p, Eigen::Vector3d::Zero(), 0.2);
  CHECK(ok.converged);
  CHECK(ok.iterations > 1);
  CHECK(ok.residual <= p.tolerance);
  // AD type: same flag, finite derivatives
  p.max_iterations = 1;
  Vec3<AutoDiffN<8>> va(AutoDiffN<8>(0.0, 8, 0), AutoDiffN<8>(0.0, 8, 1), AutoDiffN<8>(0.0, 8, 2));
  const auto ra = tail_rotor_loads<AutoDiffN<8>>(p, va, AutoDiffN<8>(0.2, 8, 3), kRho);
  CHECK_FALSE(ra.converged);
  CHECK(ra.force_T.z().derivatives().allFinite());
}

TEST_CASE("no NaN: hover, zero air, reverse inflow, edgewise flow, bad input", "[tail_rotor]") {
  const TailRotorParameters p = uh60();
  const double tip = p.omega * p.radius;
  const std::array<Eigen::Vector3d, 8> vs{
      Eigen::Vector3d(0, 0, 0),          Eigen::Vector3d(0, 0, -0.3 * tip),   // strong reverse flow: windmill
      Eigen::Vector3d(0, 0, 0.3 * tip),  Eigen::Vector3d(0, 0, -0.06 * tip),  // vortex-ring region
      Eigen::Vector3d(-0.6 * tip, 0, 0), Eigen::Vector3d(0.3 * tip, -0.3 * tip, -50),
      Eigen::Vector3d(1e-9, 0, 0),       Eigen::Vector3d(-0.9 * tip, 0, 0.1 * tip)};
  for (const auto& v : vs)
    for (const double theta : {-0.5, 0.0, 0.15, 0.5}) {
      INFO("v " << v.transpose() << " theta " << theta);
      const auto r = solve(p, v, theta);
      CHECK(r.converged);
      CHECK(all_finite(r));
      Vec3<AutoDiffN<8>> va(AutoDiffN<8>(v(0), 8, 0), AutoDiffN<8>(v(1), 8, 1), AutoDiffN<8>(v(2), 8, 2));
      const auto ra = tail_rotor_loads<AutoDiffN<8>>(p, va, AutoDiffN<8>(theta, 8, 3), kRho);
      for (int i = 0; i < 3; ++i) {
        CHECK(ra.force_T(i).derivatives().allFinite());
        CHECK(ra.moment_T(i).derivatives().allFinite());
      }
      CHECK(ra.lambda.derivatives().allFinite());
      CHECK(ra.mu.derivatives().allFinite());
    }
  // no air: no loads
  const auto vac = solve(p, Eigen::Vector3d(-100, 0, 0), 0.4, 0.0);
  CHECK(vac.converged);
  CHECK(vac.force_T.norm() == 0.0);
  // invalid parameters and inputs: reported, not thrown, NaN loads (never a plausible zero)
  TailRotorParameters bad = p;
  bad.radius = -1;
  const auto rb = solve(bad, Eigen::Vector3d::Zero(), 0.4);
  CHECK_FALSE(rb.converged);
  CHECK(rb.force_T.hasNaN());
  CHECK(rb.moment_T.hasNaN());
  CHECK(std::isnan(rb.thrust));
  CHECK_FALSE(tail_rotor_parameters_valid(bad));
  CHECK(tail_rotor_parameters_valid(p));
  const auto rn = solve(p, Eigen::Vector3d(std::nan(""), 0, 0), 0.4);
  CHECK_FALSE(rn.converged);
  CHECK(rn.force_T.hasNaN());
  CHECK(std::isnan(rn.torque));
  const auto rneg = solve(p, Eigen::Vector3d::Zero(), 0.4, -1.0);
  CHECK_FALSE(rneg.converged);
  CHECK(rneg.force_T.hasNaN());
}
