// Tail rotor (seed eq. 142-151): a quasi-static flapping rotor of the Bailey type, as in
// Talbot, Tinling, Decker and Chen, NASA TM-84281 (1982), appendix C: rigid blades flapping
// about an offset hinge with a hinge spring, delta-3 pitch-flap coupling, linear twist, tip loss,
// uniform inflow from momentum theory, first-harmonic flapping (a0, a1, b1) in equilibrium, and
// thrust, H- and Y-force, torque and hub rolling and pitching moments in closed form.
//
// Appendix C itself was not available; everything below is derived here from blade-element
// theory with the usual small-angle assumptions, and reduces to Bailey's classic expressions for
// zero hinge offset (see the closed forms at the end of this comment).
//
// ---------------------------------------------------------------------------------------------
// Frames and signs
//
// T (tail-rotor frame, right handed): z_T along the shaft, the thrust along -z_T ("up" below
// means -z_T, the thrust side). The rotor turns about -z_T with speed Omega: counter-clockwise
// seen from the thrust side (looking along +z_T). The blade azimuth psi is measured from -x_T
// in that sense, so a blade at psi points along e_r = (-cos psi, sin psi, 0)_T and moves along
// e_t = (sin psi, cos psi, 0)_T. (For a tail rotor turning the other way, use the mirror image
// of this frame.)
//
// Input: V = air velocity relative to the hub, resolved in T (eq. 142). Nondimensional:
//   mu_x = -V_x / (Omega R), mu_y = -V_y / (Omega R)   (hub motion through the air, in plane)
//   mu = sqrt(mu_x^2 + mu_y^2) (eq. 143),  mu_z = V_z / (Omega R) = mu tan(alpha_r) (eq. 146),
// alpha_r = atan2(V_z, |V_xy|) the angle of the air flowing down through the disk.
// Wind frame W: x_W along the in-plane motion of the hub through the air, y_W = z_T x x_W,
// z_W = z_T, i.e. T turned by the side-slip angle beta_r = atan2(mu_y, mu_x) = atan2(-V_y, -V_x)
// about z_T (eq. 145; beta_r = 0 when the hub flies along +x_T). The advancing blade is at
// psi_W = 90 deg, on the +y_W side.
// Inflow lambda: total, positive DOWN through the rotor (along +z_T); TM-84281 uses positive up.
// Momentum (eq. 144): lambda = mu_z + C_T / (2 sqrt(mu^2 + lambda^2)).
// Flapping (positive up, toward the thrust side), wind axes:
//   beta(psi_W) = a0 - a1 cos psi_W - b1 sin psi_W
// so a1 > 0 tilts the disk back (away from x_W) and b1 > 0 tilts it toward +y_W (the advancing
// side). In T: beta(psi) = a0 - A1 cos psi - B1 sin psi, a1 = A1 cos beta_r - B1 sin beta_r,
// b1 = A1 sin beta_r + B1 cos beta_r.
// Loads on the hub: H along -x_W (rearward, the drag direction), Y along +y_W, T along -z_T,
// rolling moment L about x_W, pitching moment M about y_W (disk tilted back gives M > 0), and
// the aerodynamic torque Q about +z_T (it opposes the rotation, so Q > 0 for a driven rotor).
// With these definitions the force and moment on the hub are exactly the seed's eq. 147-148:
//   F_T = (-H cos beta_r - Y sin beta_r, -H sin beta_r + Y cos beta_r, -T f_blk)
//   M_T = ( L cos beta_r - M sin beta_r,  L sin beta_r + M cos beta_r,  Q)
// The blockage factor f_blk (eq. 150-151) multiplies the thrust in F_T only; the momentum
// balance uses the rotor's own C_T.
//
// ---------------------------------------------------------------------------------------------
// Blade element (x = r/R from the shaft, eps = e/R the hinge offset, B the tip-loss factor)
//
//   u_T = x + mu_x sin psi + mu_y cos psi                         (tangential, from ahead)
//   u_P = lambda + (x - eps) beta' + (mu_x cos psi - mu_y sin psi) beta   (normal, down)
//   theta = theta_0 + theta_1 x - K1 beta,  theta_1 = twist * R,  K1 = tan(delta3)
// (' = d/dpsi; theta_0 is the pitch at the shaft axis, the twist is linear in r; K1 > 0 lowers
// the pitch of a blade that flaps up.) Per unit span, in units of 1/2 rho c (Omega R)^2:
//   lift             a (theta u_T^2 - u_P u_T)                    for eps < x < B
//   in-plane drag    a (theta u_T - u_P) u_P                      for eps < x < B  (lift tilt)
//                  + c_d u_T^2 = d0 u_T^2 + d1 (theta u_T^2 - u_P u_T) + d2 (theta u_T - u_P)^2
//                                                                 for eps < x < 1  (profile,
//                    c_d = d0 + d1 alpha + d2 alpha^2, alpha = theta - u_P / u_T)
// The blade outboard of BR has profile drag and no lift (Bailey's tip loss); inboard of the
// hinge there is no blade. The lift acts along the flapped blade normal up - beta e_r and the
// drag along -e_t (no radial drag); reverse flow is not treated specially (valid for mu < ~0.5).
//
// Flap equation about the hinge (I_b about the hinge, S_b = M_b x_b, K_beta the hinge spring
// with restoring moment -K_beta beta), nondimensional by I_b Omega^2:
//   beta'' + nu^2 beta = (gamma / 2) Int_eps^B (x - eps)(theta u_T^2 - u_P u_T) dx
//   nu^2 = 1 + e S_b / I_b + K_beta / (I_b Omega^2),   gamma = rho a c R^4 / I_b
// Its mean, cos psi and sin psi harmonics are three linear equations in (a0, A1, B1), the
// seed's eq. 149 ([K] a - f = 0).
//
// Rotor loads: nb blades, averaged over psi (< > = (1/2pi) Int dpsi), sigma = nb c / (pi R):
//   C_T = (sigma a / 2) < Int_eps^B (theta u_T^2 - u_P u_T) dx >
//   (F_x, F_y) / (rho pi R^2 (Omega R)^2) = (sigma / 2) < -D e_t - a beta L e_r >
//   C_Q = Q / (rho pi R^2 (Omega R)^2 R) = (sigma / 2) < Int x (drag integrand) dx >
// with L and D the span integrals of the lift and drag integrands. The blade's hub moment:
// the hinge transmits the vertical shear S = Int dL - S_b beta_tt and the spring moment, so the
// moment about the hub centre is (e S + K_beta beta) along the flap axis e_r x up = -e_t, and
//   (M_x, M_y) = nb I_b Omega^2 < m_f (-e_t) >,
//   m_f = eps (gamma / 2) L - (e S_b / I_b) beta'' + K_beta / (I_b Omega^2) beta.
// (Equivalently Int r dL - (I_b + e S_b)(beta_tt + Omega^2 beta), by the flap equation.)
// The steady inertial forces of the blades cancel over the rotor, so H and Y are aerodynamic.
//
// Closed form: every integrand is a polynomial in x (degree <= 5) whose coefficients are
// trigonometric polynomials in psi of degree <= 5. The span integrals are taken exactly with the
// moments Int x^k dx; the azimuth mean of a trigonometric polynomial of degree < N equals the
// mean of its values at N equally spaced azimuths, so with N = 8 the code below gives the closed
// forms exactly (to rounding), for any wind direction and without dividing by mu, which keeps
// F_T and M_T polynomial in (mu_x, mu_y) and their derivatives exact through hover. In wind
// axes (mu_y = 0) the closed forms are, with D_n = B^n - eps^n:
//   C_T / (sigma a / 2) = (theta_0 - K1 a0) (D_3 / 3 + mu^2 D_1 / 2)
//                       + theta_1 (D_4 / 4 + mu^2 D_2 / 4) - lambda D_2 / 2
//                       + mu (eps (B - eps) a1 + K1 D_2 b1) / 2
//   mean:  nu^2 a0 = gamma [ (theta_0 - K1 a0)(B - eps)^2 (3B^2 + 2B eps + eps^2 + 3mu^2) / 24
//            + theta_1 (B - eps)^2 (12B^3 + 9B^2 eps + 6B eps^2 + 3eps^3 + mu^2 (10B + 5eps)) / 120
//            - lambda (B - eps)^2 (2B + eps) / 12 + mu (B - eps)^2 (3 eps a1 + 2 K1 (2B + eps) b1) / 24 ]
//   cos:   (nu^2 - 1) a1 = gamma (B - eps)^2 [ mu (2B + eps) a0 / 3
//            - (6B^2 - 4B eps - 2eps^2 + 3mu^2) b1 / 12 ] / 4
//            - gamma K1 a1 [6B^4 - 8B^3 eps + 2eps^4 + 3mu^2 (B - eps)^2] / 48
//   sin:   (nu^2 - 1) b1 = gamma (B - eps)^2 [ (6B^2 - 4B eps - 2eps^2 - 3mu^2) a1 / 12
//            - 2 mu (2B + eps) (theta_0 - K1 a0) / 3 - mu (3B^2 + 2B eps + eps^2) theta_1 / 3
//            + mu lambda ] / 4 - gamma K1 b1 [6B^4 - 8B^3 eps + 2eps^4 + 9mu^2 (B - eps)^2] / 48
// For eps = 0, K1 = 0, nu = 1 these are the textbook results (a0 = gamma (theta_0 (1 + mu^2) / 8
// + theta_1 (1 / 10 + mu^2 / 12) - lambda / 6) with B = 1, b1 = (4/3) mu a0 / (1 + mu^2 / 2),
// a1 = 2 mu (4 theta_0 / 3 + theta_1 - lambda) / (1 - mu^2 / 2)). H, Y, Q, L, M are longer
// (bilinear in the variables) and are only evaluated as the exact integrals.
//
// ---------------------------------------------------------------------------------------------
// Solution. The flap equations and C_T are affine in x = (lambda, a0, A1, B1); only the momentum
// balance is nonlinear. In double (value_of of the inputs): one evaluation with 4 forward
// derivatives gives the flap matrix [K] and C_T(x) exactly, the flapping is eliminated
// (a = alpha + beta lambda), and the scalar momentum residual
//   g(lambda) = lambda - mu_z - C_T(lambda) / (2 sqrt(mu^2 + lambda^2 + v_min^2))
// (v_min = 1e-6 keeps hover at zero thrust finite) is solved by Newton's method safeguarded by a
// bracket that always exists (|C_T / (2 sqrt(...))| <= |c0| / (2 |lambda|) + |c1| / 2).
// Convergence: |g| <= tolerance (EPSTR, in units of Omega R) within max_iterations (MAXTR) Newton
// steps; after convergence a few free polishing steps drive g to rounding. Then ONE Newton step
// of the full 4x4 system is taken in the scalar T from the converged x* (x = x* - J^-1 R(x*, p)
// with the exact double Jacobian J), so that AD derivatives are those of the converged solution
// (implicit-function theorem), not of the iteration history. Non-convergence is reported in the
// result (converged = false, the residual), never thrown.
//
// Defaults: the seed's Table 10 (UH-60A, ft-slug-s; twist -0.05458 rad/ft x 5.5 ft = -17.2 deg,
// as in the notional set), tip loss 0.92 from the notional set; drag d0 = C0TR = 0.01 with
// d1 = d2 = 0 (the notional polar is d0 0.0087, d1 -0.0216, d2 0.4). The seed's
// K_TR = -9920.8 is taken as the hinge spring with its sign: with e = 1 ft, x_b = 2 ft, I_b = 3 slug ft^2, Omega =
// 124.62 rad/s it gives nu^2 = 1 + 0.311 - 0.213 = 1.098 (nu = 1.048/rev), i.e. a negative spring that cancels part of
// the stiffening of the (uncertain) equivalent hinge offset; with the opposite sign nu = 1.23/rev. The seed's drag
// constants C0TR = 0.01, C1TR map to d0 and d2 (assumed).
#pragma once

#include "core/parameters.h"
#include "core/units.h"
#include "core/scalar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace rotorad {

// TailRotorParameters is declared in core/parameters.h (case data).

template <typename T>
struct TailRotorResult {
  Vec3<T> force_T;       // force on the hub, in T (eq. 147)
  Vec3<T> moment_T;      // moment on the hub about its centre, in T (eq. 148)
  T thrust;              // T_TR along -z_T, before the blockage factor
  T h_force;             // H (along -x_W)
  T y_force;             // Y (along +y_W)
  T roll_moment;         // L (about x_W)
  T pitch_moment;        // M (about y_W)
  T torque;              // Q (about +z_T)
  T thrust_coefficient;  // C_T = T / (rho pi R^2 (Omega R)^2)
  T blockage;            // f_blk
  T lambda;              // total inflow, positive down through the rotor (along +z_T)
  T lambda_induced;      // lambda - mu_z
  T mu;                  // advance ratio
  T mu_z;                // V_z / (Omega R) = mu tan(alpha_r)
  T wind_azimuth;        // beta_r
  T flap_a0;             // coning
  T flap_a1;             // longitudinal flapping in wind axes (back)
  T flap_b1;             // lateral flapping in wind axes (toward +y_W)
  T flap_a1_T;           // the same two in T axes (A1, B1)
  T flap_b1_T;
  double residual = 0.0;  // |momentum residual| (and flap residual) at the double solution
  int iterations = 0;     // Newton iterations used to reach the tolerance
  bool converged = false;
};

// Blockage factor (eq. 150-151): f_blk = (TR_loss - 1)(1 - mu / TR_brk) + 1 for mu <= TR_brk,
// 1 above: TR_loss of the thrust at mu = 0, rising linearly to all of it at TR_brk (continuous).
// (The form "(TR_loss - 1) mu / TR_brk + 1" would give 1 at mu = 0 and jump at TR_brk,
// contradicting the seed's definition of TR_loss; the OCR of eq. 150 shows the factor 1 - ...)
template <typename T>
T tail_rotor_blockage(const TailRotorParameters& p, const T& mu) {
  if (p.blockage_break > 0.0 && value_of(mu) <= p.blockage_break) {
    return (p.thrust_loss - 1.0) * (1.0 - mu / p.blockage_break) + 1.0;
  }
  return T(1.0) + 0.0 * mu;
}

// True when the parameters describe a rotor the model can evaluate.
inline bool tail_rotor_parameters_valid(const TailRotorParameters& p) {
  const auto fin = [](double v) { return std::isfinite(v); };
  if (p.blade_count < 1) return false;
  if (!(fin(p.radius) && p.radius > 0.0 && fin(p.omega) && p.omega > 0.0)) return false;
  if (!(fin(p.semichord) && p.semichord > 0.0 && fin(p.lift_slope))) return false;
  if (!(fin(p.blade_flap_inertia) && p.blade_flap_inertia > 0.0)) return false;
  if (!(fin(p.tip_loss) && p.tip_loss > 0.0 && p.tip_loss <= 1.0)) return false;
  if (!(fin(p.hinge_offset) && p.hinge_offset >= 0.0 && p.hinge_offset < p.tip_loss * p.radius)) return false;
  if (!(fin(p.twist) && fin(p.tan_delta3) && fin(p.drag_d0) && fin(p.drag_d1) && fin(p.drag_d2))) return false;
  if (!(fin(p.blade_mass) && fin(p.blade_cg) && fin(p.flap_spring))) return false;
  if (!(fin(p.thrust_loss) && fin(p.blockage_break) && p.blockage_break >= 0.0)) return false;
  if (!(fin(p.tolerance) && p.tolerance > 0.0 && p.max_iterations >= 0)) return false;
  return true;
}

namespace tail_rotor_detail {

inline constexpr int kAzimuths = 8;             // exact for trigonometric degree <= 7 (need 5)
inline constexpr double kVelocityFloor = 1e-6;  // v_min in the momentum denominator
using units::kPi;

struct Constants {
  double eps = 0, theta1 = 0, K1 = 0, a = 0, d0 = 0, d1 = 0, d2 = 0;
  double sigma = 0, lock = 0, nu2 = 1, es_ratio = 0, spring = 0;
  std::array<double, 8> lift_moment{};     // Int_eps^B x^k dx
  std::array<double, 8> profile_moment{};  // Int_eps^1 x^k dx
  std::array<double, kAzimuths> cos_psi{}, sin_psi{};
};

inline Constants make_constants(const TailRotorParameters& p, double rho) {
  Constants k;
  const double R = p.radius, chord = 2.0 * p.semichord;
  k.eps = p.hinge_offset / R;
  k.theta1 = p.twist * R;
  k.K1 = p.tan_delta3;
  k.a = p.lift_slope;
  k.d0 = p.drag_d0, k.d1 = p.drag_d1, k.d2 = p.drag_d2;
  k.sigma = p.blade_count * chord / (kPi * R);
  k.lock = tail_rotor_lock_number(p, rho);
  k.es_ratio = tail_rotor_offset_stiffening(p);
  k.spring = tail_rotor_spring_stiffening(p);
  k.nu2 = tail_rotor_flap_frequency_squared(p);
  double eb = k.eps, bb = p.tip_loss, e1 = 1.0;
  for (std::size_t n = 0; n < k.lift_moment.size(); ++n) {  // eb = eps^(n+1), bb = B^(n+1)
    k.lift_moment[n] = (bb - eb) / static_cast<double>(n + 1);
    k.profile_moment[n] = (e1 - eb) / static_cast<double>(n + 1);
    eb *= k.eps, bb *= p.tip_loss;
  }
  for (int j = 0; j < kAzimuths; ++j) {
    const double psi = 2.0 * kPi * j / kAzimuths;
    k.cos_psi[j] = std::cos(psi);
    k.sin_psi[j] = std::sin(psi);
  }
  return k;
}

// Polynomials in x as coefficient arrays (lowest first).
template <typename S, std::size_t N, std::size_t M>
std::array<S, N + M - 1> poly_mul(const std::array<S, N>& p, const std::array<S, M>& q) {
  std::array<S, N + M - 1> r;
  for (auto& v : r) v = S(0.0);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < M; ++j) r[i + j] += p[i] * q[j];
  return r;
}

// Int p(x) x^shift dx with the given moments.
template <typename S, std::size_t N>
S poly_integral(const std::array<S, N>& p, const std::array<double, 8>& moment, std::size_t shift = 0) {
  S r = S(0.0);
  for (std::size_t i = 0; i < N; ++i) r += p[i] * moment[i + shift];
  return r;
}

// Rotor-averaged blade-element sums (nondimensional, see the header comment):
//   ct = C_T / (sigma a / 2), (fx, fy) = F_xy / (sigma rho pi R^2 (Omega R)^2),
//   cq = C_Q / sigma, (e0, ec, es) = flap-equation harmonics, (mx, my) = M_xy / (nb I_b Omega^2).
template <typename S>
struct Sums {
  S ct, fx, fy, cq, e0, ec, es, mx, my;
};

// (half_lock = lock / 2: k's, or of type S where a sensitivity seeds the density)
template <typename S, typename HalfLock = double>
Sums<S> blade_element_sums(const Constants& k, const S& mu_x, const S& mu_y, const S& theta0, const S& lambda,
                           const S& a0, const S& A1, const S& B1, const HalfLock& half_lock) {
  Sums<S> sum{S(0.0), S(0.0), S(0.0), S(0.0), S(0.0), S(0.0), S(0.0), S(0.0), S(0.0)};
  for (int j = 0; j < kAzimuths; ++j) {
    const double c = k.cos_psi[j], s = k.sin_psi[j];
    const S w = mu_x * s + mu_y * c;    // u_T = x + w
    const S u_r = mu_x * c - mu_y * s;  // radial component of the hub motion (outward)
    const S beta = a0 - A1 * c - B1 * s;
    const S dbeta = A1 * s - B1 * c;
    const S ddbeta = A1 * c + B1 * s;
    const S t0 = theta0 - k.K1 * beta;                 // theta = t0 + theta1 x
    const S p0 = lambda - k.eps * dbeta + u_r * beta;  // u_P = p0 + dbeta x
    const std::array<S, 2> u_T{w, S(1.0)};
    const std::array<S, 2> u_P{p0, dbeta};
    // theta u_T - u_P (= alpha u_T)
    const std::array<S, 3> n{t0 * w - p0, t0 + k.theta1 * w - dbeta, S(k.theta1)};
    const auto lift = poly_mul(n, u_T);     // theta u_T^2 - u_P u_T
    const auto induced = poly_mul(n, u_P);  // (theta u_T - u_P) u_P
    const auto u_T2 = poly_mul(u_T, u_T);
    const auto n2 = poly_mul(n, n);
    std::array<S, 5> profile;  // c_d u_T^2
    for (std::size_t i = 0; i < 5; ++i) {
      profile[i] = k.d2 * n2[i];
      if (i < 3) profile[i] += k.d0 * u_T2[i];
      if (i < 4) profile[i] += k.d1 * lift[i];
    }
    const S L = poly_integral(lift, k.lift_moment);
    const S flap_moment = poly_integral(lift, k.lift_moment, 1) - k.eps * L;  // Int (x - eps) ...
    const S D = k.a * poly_integral(induced, k.lift_moment) + poly_integral(profile, k.profile_moment);
    const S DQ = k.a * poly_integral(induced, k.lift_moment, 1) + poly_integral(profile, k.profile_moment, 1);
    const S E = ddbeta + k.nu2 * beta - half_lock * flap_moment;
    const S m_f = k.eps * half_lock * L - k.es_ratio * ddbeta + k.spring * beta;
    const S lift_tilt = k.a * beta * L;  // radial component of the tilted lift (along -e_r)
    sum.ct += L;
    sum.fx += 0.5 * (-D * s + lift_tilt * c);
    sum.fy += 0.5 * (-D * c - lift_tilt * s);
    sum.cq += 0.5 * DQ;
    sum.e0 += E;
    sum.ec += 2.0 * c * E;
    sum.es += 2.0 * s * E;
    sum.mx += -s * m_f;
    sum.my += -c * m_f;
  }
  const double inv = 1.0 / kAzimuths;
  sum.ct *= inv, sum.fx *= inv, sum.fy *= inv, sum.cq *= inv;
  sum.e0 *= inv, sum.ec *= inv, sum.es *= inv, sum.mx *= inv, sum.my *= inv;
  return sum;
}

template <typename T>
TailRotorResult<T> zero_result(const T& zero) {
  TailRotorResult<T> r;
  r.force_T = Vec3<T>(zero, zero, zero);
  r.moment_T = Vec3<T>(zero, zero, zero);
  r.thrust = r.h_force = r.y_force = r.roll_moment = r.pitch_moment = r.torque = zero;
  r.thrust_coefficient = r.lambda = r.lambda_induced = r.mu = r.mu_z = r.wind_azimuth = zero;
  r.flap_a0 = r.flap_a1 = r.flap_b1 = r.flap_a1_T = r.flap_b1_T = zero;
  r.blockage = zero + 1.0;
  r.residual = std::numeric_limits<double>::infinity();
  r.iterations = 0;
  r.converged = false;
  return r;
}

// The result of a rotor that cannot be evaluated (invalid parameters, a non-finite input, a
// negative density, a singular flap system): every load and state NaN, so that the failure
// reaches the caller's finiteness checks instead of passing as a rotor with no loads.
template <typename T>
TailRotorResult<T> failed_result(const T& zero) {
  TailRotorResult<T> r = zero_result(T(zero + std::numeric_limits<double>::quiet_NaN()));
  r.blockage = r.thrust;
  return r;
}

}  // namespace tail_rotor_detail

// Loads of the tail rotor on its hub. air_velocity_T: velocity of the air relative to the hub,
// in T (downwash included, eq. 142); collective: theta_0 (rad, at the shaft axis); density:
// air density (double, or T where a sensitivity seeds it). Never throws; check `converged`.
// Invalid parameters, non-finite inputs or a negative density give NaN loads (not converged),
// never zero loads.
template <typename T, typename Density = double>
TailRotorResult<T> tail_rotor_loads(const TailRotorParameters& p, const Vec3<T>& air_velocity_T, const T& collective,
                                    const Density& density) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  namespace d = tail_rotor_detail;
  using AD4 = AutoDiffN<4>;
  using Mat4 = Eigen::Matrix<double, 4, 4>;
  const double air_density = value_of(density);

  const bool inputs_finite =
      std::isfinite(value_of(air_velocity_T.x())) && std::isfinite(value_of(air_velocity_T.y())) &&
      std::isfinite(value_of(air_velocity_T.z())) && std::isfinite(value_of(collective)) && std::isfinite(air_density);
  // zero with the inputs' derivative layout (a plain constant when an input is not finite)
  const T zero = inputs_finite ? T(0.0 * collective + 0.0 * air_velocity_T.x()) : T(0.0);
  if (!tail_rotor_parameters_valid(p) || !inputs_finite || !(air_density >= 0.0)) return d::failed_result(zero);
  TailRotorResult<T> out = d::zero_result(zero);

  const double tip_speed = p.omega * p.radius;
  const T mu_x = -air_velocity_T.x() / tip_speed;
  const T mu_y = -air_velocity_T.y() / tip_speed;
  const T mu_z = air_velocity_T.z() / tip_speed;
  const T mu2 = mu_x * mu_x + mu_y * mu_y;
  out.mu = safe_sqrt(mu2);
  out.mu_z = mu_z;
  out.wind_azimuth = atan2_t(mu_y, mu_x);
  out.blockage = tail_rotor_blockage(p, out.mu);
  if (air_density == 0.0) {  // no air, no loads; the blades rest at beta = 0
    out.lambda = mu_z;
    out.residual = 0.0;
    out.converged = true;
    return out;
  }

  const d::Constants k = d::make_constants(p, air_density);
  // The Lock number and the loads' scale are linear in the density: as T, a seeded density's
  // derivative enters both (density / air_density is 1 with the seed's derivative).
  const Density density_ratio = density / air_density;
  const Density half_lock = (0.5 * k.lock) * density_ratio;
  const double ct_factor = 0.5 * k.sigma * k.a;  // C_T = ct_factor * Sums::ct
  const double mux_v = value_of(mu_x), muy_v = value_of(mu_y), muz_v = value_of(mu_z);
  const double mu2_v = mux_v * mux_v + muy_v * muy_v;
  const double theta_v = value_of(collective);
  const double floor2 = d::kVelocityFloor * d::kVelocityFloor;

  // 1. The affine maps x -> flap residuals and x -> C_T, exactly, from one evaluation at x = 0.
  const d::Sums<AD4> s4 = d::blade_element_sums<AD4>(k, AD4(mux_v), AD4(muy_v), AD4(theta_v), AD4(0.0, 4, 0),
                                                     AD4(0.0, 4, 1), AD4(0.0, 4, 2), AD4(0.0, 4, 3), 0.5 * k.lock);
  Eigen::Matrix3d K;
  Eigen::Vector3d k_lambda, r_flap0;
  const AD4* rows[3] = {&s4.e0, &s4.ec, &s4.es};
  for (int i = 0; i < 3; ++i) {
    r_flap0(i) = rows[i]->value();
    k_lambda(i) = rows[i]->derivatives()(0);
    K.row(i) = rows[i]->derivatives().tail<3>().transpose();
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> K_lu(K);
  if (!K_lu.isInvertible()) return d::failed_result(zero);
  const Eigen::Vector3d flap_const = -K_lu.solve(r_flap0);   // a(lambda) = flap_const
  const Eigen::Vector3d flap_slope = -K_lu.solve(k_lambda);  //            + flap_slope lambda
  const Eigen::Vector4d ct_grad = ct_factor * s4.ct.derivatives();
  const double ct0 = ct_factor * s4.ct.value();
  const double c0 = ct0 + ct_grad.tail<3>().dot(flap_const);  // C_T(lambda) = c0 + c1 lambda
  const double c1 = ct_grad(0) + ct_grad.tail<3>().dot(flap_slope);

  // 2. Safeguarded Newton on the momentum residual g(lambda).
  const auto g_of = [&](double lam, double& dg) {
    const double sq = std::sqrt(mu2_v + lam * lam + floor2);
    const double ct = c0 + c1 * lam;
    dg = 1.0 - c1 / (2.0 * sq) + ct * lam / (2.0 * sq * sq * sq);
    return lam - muz_v - ct / (2.0 * sq);
  };
  const double bound = std::abs(muz_v) + 0.5 * std::abs(c1) + std::sqrt(0.5 * std::abs(c0)) + 1e-3;
  double lo = -bound, hi = bound;  // g(lo) < 0 < g(hi)
  const double ct_guess = c0 + c1 * muz_v;
  double lam = muz_v + ct_guess / (2.0 * std::sqrt(mu2_v + 0.5 * std::abs(ct_guess) + floor2));
  lam = std::min(std::max(lam, lo), hi);
  double dg = 0.0;
  double g = g_of(lam, dg);
  int iterations = 0;
  while (!(std::abs(g) <= p.tolerance) && iterations < p.max_iterations) {
    if (g < 0.0)
      lo = lam;
    else
      hi = lam;
    double next = lam - g / dg;
    if (!(dg > 0.0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    lam = next;
    g = g_of(lam, dg);
    ++iterations;
  }
  bool converged = std::abs(g) <= p.tolerance;
  if (converged) {  // polish to rounding (free: no blade-element evaluations)
    for (int i = 0; i < 4 && dg > 0.0; ++i) {
      double dg_next = 0.0;
      const double next = lam - g / dg;
      const double g_next = g_of(next, dg_next);
      if (!(std::abs(g_next) < std::abs(g))) break;
      lam = next, g = g_next, dg = dg_next;
    }
  }
  const Eigen::Vector3d flap = flap_const + flap_slope * lam;
  const Eigen::Vector3d flap_res = r_flap0 + k_lambda * lam + K * flap;
  out.residual = std::max(std::abs(g), flap_res.cwiseAbs().maxCoeff());
  out.iterations = iterations;

  // 3. Exact Jacobian at x* and one Newton step in T (implicit-function theorem).
  const double sq = std::sqrt(mu2_v + lam * lam + floor2);
  const double ct_star = c0 + c1 * lam;
  Mat4 J;
  J(0, 0) = 1.0 - ct_grad(0) / (2.0 * sq) + ct_star * lam / (2.0 * sq * sq * sq);
  for (int i = 0; i < 3; ++i) {
    J(0, 1 + i) = -ct_grad(1 + i) / (2.0 * sq);
    J(1 + i, 0) = k_lambda(i);
    J.block<1, 3>(1 + i, 1) = K.row(i);
  }
  const Eigen::FullPivLU<Mat4> J_lu(J);
  std::array<T, 4> x{T(lam) + zero, T(flap(0)) + zero, T(flap(1)) + zero, T(flap(2)) + zero};
  if (J_lu.isInvertible()) {
    const Mat4 J_inv = J_lu.inverse();
    // Each step with the fixed (double) Jacobian makes one more order of the derivatives exact:
    // one step for first derivatives, two for the second-order scalar (its tangents of the
    // Jacobian are second derivatives; a chord step's error is the product of the last two).
    constexpr int kChordSteps = is_second_order_v<T> ? 2 : 1;
    for (int step = 0; step < kChordSteps; ++step) {
      const d::Sums<T> sr = d::blade_element_sums<T>(k, mu_x, mu_y, collective, x[0], x[1], x[2], x[3], half_lock);
      const T ct_r = ct_factor * sr.ct;
      const std::array<T, 4> R{x[0] - mu_z - ct_r / (2.0 * sqrt(mu2 + x[0] * x[0] + floor2)), sr.e0, sr.ec, sr.es};
      std::array<T, 4> x_new = x;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) x_new[i] -= J_inv(i, j) * R[j];
      x = x_new;
    }
  } else {
    converged = false;  // singular Jacobian: the solution has no derivative here
  }
  out.converged = converged;

  // 4. Loads at the solution.
  const d::Sums<T> sl = d::blade_element_sums<T>(k, mu_x, mu_y, collective, x[0], x[1], x[2], x[3], half_lock);
  const Density qA = (air_density * d::kPi * p.radius * p.radius * tip_speed * tip_speed) * density_ratio;
  const double hub_moment_scale = p.blade_count * p.blade_flap_inertia * p.omega * p.omega;
  out.thrust_coefficient = ct_factor * sl.ct;
  out.thrust = qA * out.thrust_coefficient;
  out.torque = (qA * p.radius * k.sigma) * sl.cq;
  const T F_x = (qA * k.sigma) * sl.fx, F_y = (qA * k.sigma) * sl.fy;
  const T M_x = hub_moment_scale * sl.mx, M_y = hub_moment_scale * sl.my;
  out.force_T = Vec3<T>(F_x, F_y, -out.thrust * out.blockage);
  out.moment_T = Vec3<T>(M_x, M_y, out.torque);
  out.lambda = x[0];
  out.lambda_induced = x[0] - mu_z;
  out.flap_a0 = x[1];
  out.flap_a1_T = x[2];
  out.flap_b1_T = x[3];
  const T cb = cos(out.wind_azimuth), sb = sin(out.wind_azimuth);
  out.h_force = -(F_x * cb + F_y * sb);
  out.y_force = -F_x * sb + F_y * cb;
  out.roll_moment = M_x * cb + M_y * sb;
  out.pitch_moment = -M_x * sb + M_y * cb;
  out.flap_a1 = x[2] * cb - x[3] * sb;
  out.flap_b1 = x[2] * sb + x[3] * cb;
  return out;
}

}  // namespace rotorad
