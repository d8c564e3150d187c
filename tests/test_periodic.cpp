// Periodic linear models (periodic/harmonics.h, periodic/floquet.h, `rotorad periodic`):
//  - the harmonic reconstruction of A(psi) against direct linearizations (UH-60A, 100 kt), with
//    an error that falls with the harmonic order;
//  - axisymmetric hover (Bousman): every harmonic vanishes and the Floquet exponents are the
//    eigenvalues of A_0;
//  - a flap-only hinged rotor at mu = 0.3 against an independent RK4 integration of the classical
//    periodic flap equation (and of the same equation with the reverse-flow terms);
//  - rotating and nonrotating models give the same exponents modulo i k Omega;
//  - the monodromy integrator against a closed form, and the frequency-ambiguity rule;
//  - the CLI: JSON fields, exit 1 on a trim that cannot converge, exit 2 on bad options.
#include "io/matrix_export.h"
#include "io/model_from_case.h"
#include "linear/modes.h"
#include "linear/trim_linearization.h"
#include "periodic/floquet.h"
#include "periodic/harmonics.h"
#include "tests/support.h"
#include "trim/trim_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <memory>
#include <sstream>

using namespace rotorad;
using cd = std::complex<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;

double max_abs(const Eigen::MatrixXd& m) {
  double v = 0.0;
  for (Eigen::Index k = 0; k < m.size(); ++k) v = std::max(v, std::abs(m.data()[k]));
  return v;
}

trim::FlightCondition at_knots(double kt) {
  trim::FlightCondition f;
  f.speed = kt * 1.6878098571;
  return f;
}

std::vector<cd> exponents_of(const periodic::FloquetAnalysis& f) {
  std::vector<cd> out;
  for (const auto& e : f.exponents) out.push_back(e.exponent);
  return out;
}

// Largest distance modulo i w between the members of two sets of exponents paired one to one,
// nearest first (the sets must have the same size; each exponent of `a` in turn takes its
// nearest unused member of `b`, the worst pairs first so that multiplicities are respected).
double worst_pairing(const std::vector<cd>& a, std::vector<cd> b, double w) {
  REQUIRE(a.size() == b.size());
  double worst = 0.0;
  for (const cd& x : a) {
    auto best = std::min_element(b.begin(), b.end(), [&](const cd& p, const cd& q) {
      return periodic::distance_modulo(x, p, w) < periodic::distance_modulo(x, q, w);
    });
    const double d = periodic::distance_modulo(x, *best, w);
    INFO("exponent " << x << " nearest " << *best << " modulo i " << w);
    worst = std::max(worst, d);
    b.erase(best);
  }
  return worst;
}

// ---- the flap-only rotor ---------------------------------------------------------------------

constexpr double kLock = 8.0;
constexpr double kMu = 0.3;

// A three-bladed hinged rotor (e = 0, no spring: flap frequency exactly 1/rev) with flap only,
// Omega = R = 1, Lock number 8, lift over the whole span (x1 = 0, x2 = 1), no drag, no inflow, a
// tiny chord (its pitch-rate terms b (1/2 - a) alpha' are O(b / R) = 5e-4) and 0.29 deg of
// built-in pitch so that the trim has real flap harmonics (small, as the lift normal to the
// relative wind makes the lift-curve slope fall as cos^3 of the angle of attack).
HelicopterParameters flap_rotor() {
  HelicopterParameters p = test::simple_helicopter(3, HingeSequence::kFlpt);
  auto& r = p.rotor;
  r.omega = 1.0;
  r.radius = 1.0;
  r.aero.x1 = 0.0;
  r.aero.x2 = 1.0;
  r.aero.drag = {0.0, 0.0, 0.0};
  r.aero.semichord = 0.0005;
  r.aero.twist_root = 0.005;
  r.aero.quadrature_points = 12;
  r.inflow.model = InflowModel::kNone;
  r.springs.stiffness = Eigen::Vector3d::Zero();
  r.springs.damping = Eigen::Vector3d::Zero();
  const double I = r.blade_inertia(1, 1) + r.blade_mass * r.blade_cg.x() * r.blade_cg.x();
  p.environment.air_density = kLock * I / (r.aero.lift_slope * 2.0 * r.aero.semichord * std::pow(r.radius, 4));
  return p;
}

Selection flap_only() {
  Selection s;
  s.rotor_dofs = {kFlap};
  return s;
}

TrimSettings flap_trim() {
  TrimSettings t;
  t.selection = flap_only();
  t.harmonics = 4;
  t.azimuth_points = 24;
  return t;
}

// The flap equation beta'' + c(psi) beta' + k(psi) beta = 0 (per rev, e = 0, no spring), written
// in the blade-element form (gamma/2) int_0^1 r^2 |u_T| dr beta' + (1 + (gamma/2) mu cos psi
// int_0^1 r |u_T| dr) beta with u_T = r + mu sin psi. Without reverse flow (|u_T| -> u_T) this is
// the classical equation
//   beta'' + (gamma/8)(1 + 4/3 mu sin psi) beta' + (1 + (gamma/8)(4/3 mu cos psi + mu^2 sin 2 psi)) beta = 0;
// with it, for s = mu sin psi < 0, the integrals gain s^4 / 6 and -s^3 / 3.
void flap_coefficients(double psi, bool reverse_flow, double& c, double& k) {
  const double s = kMu * std::sin(psi);
  double i2 = 0.25 + s / 3.0, i1 = 1.0 / 3.0 + s / 2.0;  // int r^2 u_T, int r u_T
  if (reverse_flow && s < 0.0) i2 += s * s * s * s / 6.0, i1 -= s * s * s / 3.0;
  c = 0.5 * kLock * i2;
  k = 1.0 + 0.5 * kLock * kMu * std::cos(psi) * i1;
}

// Floquet exponents of the flap equation by classical RK4 over one revolution.
std::vector<cd> flap_equation_exponents(bool reverse_flow, int steps) {
  auto f = [&](double psi, const Eigen::Matrix2d& Y) {
    double c, k;
    flap_coefficients(psi, reverse_flow, c, k);
    Eigen::Matrix2d A;
    A << 0.0, 1.0, -k, -c;
    return Eigen::Matrix2d(A * Y);
  };
  Eigen::Matrix2d Y = Eigen::Matrix2d::Identity();
  const double h = 2.0 * kPi / steps;
  for (int m = 0; m < steps; ++m) {
    const double t = m * h;
    const Eigen::Matrix2d k1 = f(t, Y), k2 = f(t + h / 2, Y + h / 2 * k1), k3 = f(t + h / 2, Y + h / 2 * k2),
                          k4 = f(t + h, Y + h * k3);
    Y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  const Eigen::EigenSolver<Eigen::Matrix2d> es(Y);
  std::vector<cd> out;
  for (int i = 0; i < 2; ++i) out.push_back(std::log(cd(es.eigenvalues()(i))) / (2.0 * kPi));
  return out;
}

}  // namespace

TEST_CASE("harmonics: the reconstruction of A(psi) converges to the direct linearization", "[periodic]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  const test::Trimmed t = test::trim_case(model, c.trim, at_knots(100.0));
  const linear::Linearizer lin(model, c.linearization.selection, linear::Frame::kNonrotating);
  const int N = 6, M = 40;
  const periodic::HarmonicModel h = periodic::harmonic_model(lin, *t.hb, t.V, N, M);
  CHECK(h.period == Approx(kPi));  // nb = 4: 4 pi / nb
  REQUIRE(h.harmonics() == N);
  // the seed's literal quadrature: its average is linear::averaged_model's A_0, and it tends to the
  // Galerkin coefficients
  const auto avg = linear::averaged_model(lin, *t.hb, t.V, M);
  const periodic::HarmonicModel hq = periodic::harmonic_model(lin, *t.hb, t.V, N, M, linear::Derivatives::kAD, 1e-5,
                                                              periodic::HarmonicMethod::kQuadrature);
  CHECK(max_abs(avg.A - hq.mean.A) <= 1e-12 * max_abs(avg.A));
  CHECK(max_abs(avg.B - hq.mean.B) <= 1e-12 * max_abs(avg.B));
  CHECK(max_abs(h.mean.A - hq.mean.A) <= 1e-4 * max_abs(avg.A));
  for (int n = 0; n < N; ++n) CHECK(max_abs(h.cosine[n].A - hq.cosine[n].A) <= 1e-3 * max_abs(avg.A));
  // names in the seed's order
  const auto named = h.named();
  REQUIRE(named.size() == 4 * (2 * N + 1));
  CHECK(named[0].first == "A0");
  CHECK(named[1].first == "A1c");
  CHECK(named[2].first == "A1s");
  CHECK(named[2 * N + 1].first == "B0");
  // azimuths between the quadrature nodes, one outside the first period
  std::vector<double> error(N + 1, 0.0);
  for (const double psi : {0.37, 1.23, 2.71, 4.0}) {
    const auto direct = linear::linearize_trim(lin, *t.hb, t.V, psi);
    for (int n = 0; n <= N; ++n) error[n] = std::max(error[n], periodic::reconstruction_error(h, direct, n));
    const auto full = h.at(psi);
    CHECK(max_abs(full.B - direct.B) <= 1e-2 * max_abs(direct.B));
  }
  std::ostringstream report;
  for (int n = 0; n <= N; ++n) report << " N=" << n << ": " << error[n];
  WARN("UH-60A 100 kt, nonrotating, M = " << M << ": max relative error of A(psi) by harmonics" << report.str());
  // The nonrotating A has its periodic content at 2/rev and 4/rev (n = 1, 2 of w_f = 2 Omega):
  // the error falls by three orders of magnitude up to N = 2. Beyond, the harmonics are ~1e-5 of
  // A_0 and do not decay: A jumps slightly wherever a spanwise quadrature point enters or leaves
  // reverse flow (the Jacobian of |U_T|), a 1/n Fourier tail; the error stays at that level.
  CHECK(error[0] > 0.1);  // the model is strongly periodic at 100 kt
  CHECK(error[1] < 0.2 * error[0]);
  CHECK(error[2] < 0.01 * error[1]);
  for (int n = 2; n <= N; ++n) CHECK(error[n] < 2e-4);
  for (int n = 3; n <= N; ++n) CHECK(max_abs(h.cosine[n - 1].A) < 1e-4 * max_abs(h.mean.A));
  // periodicity: the reconstruction one period later is the same model
  CHECK(max_abs(h.at(0.5).A - h.at(0.5 + kPi).A) <= 1e-9 * max_abs(h.mean.A));
}

TEST_CASE("harmonics: without reverse flow the reconstruction error falls with every harmonic", "[periodic]") {
  // the flap-only rotor at mu = 0.3 with its lift starting at 0.4 R: no reverse flow, A(psi) smooth
  HelicopterParameters p = flap_rotor();
  p.rotor.aero.x1 = 0.4;
  const Model model(p);
  trim::FlightCondition flight;
  flight.speed = kMu;
  const test::Trimmed t = test::trim_case(model, flap_trim(), flight);
  const linear::Linearizer lin(model, flap_only(), linear::Frame::kRotating);
  const int N = 6;
  const periodic::HarmonicModel h = periodic::harmonic_model(lin, *t.hb, t.V, N, 30);
  CHECK(h.period == Approx(2.0 * kPi));
  std::vector<double> error(N + 1, 0.0);
  for (const double psi : {0.37, 1.23, 2.71, 4.0, 5.5}) {
    const auto direct = linear::linearize_trim(lin, *t.hb, t.V, psi);
    for (int n = 0; n <= N; ++n) error[n] = std::max(error[n], periodic::reconstruction_error(h, direct, n));
  }
  std::ostringstream report;
  for (int n = 0; n <= N; ++n) report << " N=" << n << ": " << error[n];
  WARN("flap-only rotor without reverse flow: max relative error of A(psi) by harmonics" << report.str());
  // the classical coefficients have 1/rev and 2/rev terms; the trim flapping adds small higher ones
  for (int n = 1; n <= N; ++n) CHECK((error[n] < error[n - 1] || error[n] < 1e-13));
  CHECK(error[2] < 1e-3 * error[0]);
  CHECK(error[N] < 1e-8);
}

TEST_CASE("axisymmetric hover: no harmonics, Floquet exponents equal the A_0 eigenvalues", "[periodic][symmetry]") {
  const Case c = load_case("bousman");
  const Model model = build_model(c);
  const test::Trimmed t = test::trim_case(model, c.trim, trim::FlightCondition{});
  const linear::Linearizer lin(model, c.linearization.selection, linear::Frame::kNonrotating);
  const periodic::HarmonicModel h = periodic::harmonic_model(lin, *t.hb, t.V, 3, c.linearization.azimuth_points);
  CHECK(h.period == Approx(2.0 * kPi / 3.0));
  for (int n = 0; n < h.harmonics(); ++n) {
    for (const auto* m : {&h.cosine[n], &h.sine[n]}) {
      CHECK(max_abs(m->A) <= 1e-9 * max_abs(h.mean.A));
      CHECK(max_abs(m->B) <= 1e-9 * max_abs(h.mean.B));
      CHECK(max_abs(m->C) <= 1e-9 * (1.0 + max_abs(h.mean.C)));
      CHECK(max_abs(m->D) <= 1e-9 * (1.0 + max_abs(h.mean.D)));
    }
  }
  const periodic::FloquetAnalysis f = periodic::floquet(lin, *t.hb, t.V, h.constant());
  CHECK(f.monodromy.converged);
  CHECK(f.monodromy.error_estimate < 1e-9);
  CHECK(f.fundamental_frequency == Approx(3.0 * model.parameters().rotor.omega));
  REQUIRE(f.exponents.size() == h.states.size());
  double worst = 0.0;
  for (const auto& e : f.exponents) {
    INFO("exponent " << e.exponent << " (principal " << e.principal << ", k = " << e.shift << "), A_0 eigenvalue "
                     << e.constant_coefficient);
    const double d = std::abs(e.exponent - e.constant_coefficient) / std::max(1.0, std::abs(e.constant_coefficient));
    CHECK(d < 1e-7);
    worst = std::max(worst, d);
    // the multiplier is exp(lambda T) of the A_0 eigenvalue
    CHECK(std::abs(e.multiplier - std::exp(e.constant_coefficient * f.period)) < 1e-8);
  }
  WARN("Bousman hover: max relative |eta - lambda(A_0)| " << worst << ", " << f.monodromy.steps << " steps, "
                                                          << f.monodromy.evaluations << " evaluations");
  // every A_0 eigenvalue is matched exactly once
  std::vector<int> used;
  for (const auto& e : f.exponents) used.push_back(e.constant_index);
  std::sort(used.begin(), used.end());
  CHECK(std::adjacent_find(used.begin(), used.end()) == used.end());
}

TEST_CASE("flap-only rotor at mu = 0.3: Floquet exponents against the periodic flap equation", "[periodic][physics]") {
  const HelicopterParameters p = flap_rotor();
  const Model model(p);
  trim::FlightCondition flight;
  flight.speed = kMu;  // Omega R = 1
  const test::Trimmed t = test::trim_case(model, flap_trim(), flight);
  // real flap harmonics: coning and 1/rev flapping
  CHECK(std::abs(t.V(0)) > 1e-3);
  CHECK(std::hypot(t.V(1), t.V(2)) > 5e-4);
  WARN("flap-only rotor trim: coning " << t.V(0) << " rad, 1/rev flapping " << std::hypot(t.V(1), t.V(2)) << " rad");
  const linear::Linearizer lin(model, flap_only(), linear::Frame::kRotating);
  const auto A0 = linear::averaged_model(lin, *t.hb, t.V, 16);
  const periodic::FloquetAnalysis f = periodic::floquet(lin, *t.hb, t.V, A0);
  CHECK(f.monodromy.converged);
  REQUIRE(f.exponents.size() == 6);  // 3 blades, flap and flap rate
  CHECK(f.fundamental_frequency == Approx(1.0));

  const std::vector<cd> classical = flap_equation_exponents(false, 4000);
  const std::vector<cd> with_reverse_flow = flap_equation_exponents(true, 4000);
  // RK4 itself converged: halving the steps changes nothing visible
  CHECK(worst_pairing(classical, flap_equation_exponents(false, 2000), 1.0) < 1e-9);
  // each blade has the isolated-blade exponents
  std::vector<cd> expected, expected_rf;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 2; ++i) expected.push_back(classical[i]), expected_rf.push_back(with_reverse_flow[i]);
  const double d_classical = worst_pairing(exponents_of(f), expected, 1.0);
  const double d_reverse = worst_pairing(exponents_of(f), expected_rf, 1.0);
  WARN("flap-only rotor, gamma = 8, mu = 0.3: model exponent "
       << f.exponents[0].exponent << "; classical equation " << classical[0] << " / " << classical[1]
       << " (max distance modulo i " << d_classical << "); with reverse flow " << with_reverse_flow[0] << " / "
       << with_reverse_flow[1] << " (" << d_reverse << ")");
  // the classical equation neglects reverse flow (u_T instead of |u_T|), a few-percent effect at
  // mu = 0.3 on the damping; with the reverse-flow integrals the equation is the model's linear
  // flap equation apart from O(beta^2) kinematics of the trim flapping and the O(b/R) pitch-rate
  // term of Greenberg's circulatory lift
  const double size = std::abs(classical[0]);
  CHECK(d_classical < 0.01 * size);
  CHECK(d_reverse < 2e-3 * size);
  CHECK(d_reverse < d_classical);
  // and the model differs from the constant-coefficient (averaged) roots: the check has teeth
  const double d_constant = worst_pairing(
      exponents_of(f),
      [&] {
        std::vector<cd> v;
        for (const auto& m : linear::modes(A0)) v.push_back(m.eigenvalue);
        return v;
      }(),
      1.0);
  WARN("flap-only rotor: constant-coefficient roots differ from the Floquet exponents by " << d_constant);
  CHECK(d_constant > 5.0 * d_reverse);
}

TEST_CASE("rotating and nonrotating coordinates give the same Floquet exponents modulo i k Omega", "[periodic]") {
  SECTION("flap-only rotor, 3 blades, mu = 0.3") {
    const HelicopterParameters p = flap_rotor();
    const Model model(p);
    trim::FlightCondition flight;
    flight.speed = kMu;
    const test::Trimmed t = test::trim_case(model, flap_trim(), flight);
    const linear::Linearizer rot(model, flap_only(), linear::Frame::kRotating);
    const linear::Linearizer non(model, flap_only(), linear::Frame::kNonrotating);
    const auto fr = periodic::floquet(rot, *t.hb, t.V, linear::averaged_model(rot, *t.hb, t.V, 16));
    const auto fn = periodic::floquet(non, *t.hb, t.V, linear::averaged_model(non, *t.hb, t.V, 16));
    CHECK(fn.fundamental_frequency == Approx(3.0));
    const double d = worst_pairing(exponents_of(fr), exponents_of(fn), 1.0);
    WARN("flap-only rotor: rotating vs nonrotating exponents, max distance modulo i Omega " << d);
    CHECK(d < 1e-8);
    // the nonrotating multipliers over 2 pi / 3, cubed, are the rotating ones over 2 pi
    std::vector<cd> cubes, rotating;
    for (const auto& e : fn.exponents) cubes.push_back(std::pow(e.multiplier, 3));
    for (const auto& e : fr.exponents) rotating.push_back(e.multiplier);
    CHECK(worst_pairing(cubes, rotating, 0.0) < 1e-9);
  }
  SECTION("UH-60A at 100 kt, full coupled model") {
    const Case c = load_case("uh60a");
    const Model model = build_model(c);
    const test::Trimmed t = test::trim_case(model, c.trim, at_knots(100.0));
    const double omega = model.parameters().rotor.omega;
    const linear::Linearizer rot(model, c.linearization.selection, linear::Frame::kRotating);
    const linear::Linearizer non(model, c.linearization.selection, linear::Frame::kNonrotating);
    const auto hr = periodic::harmonic_model(rot, *t.hb, t.V, 0, 20);
    const auto hn = periodic::harmonic_model(non, *t.hb, t.V, 0, 20);
    CHECK(hr.period == Approx(2.0 * kPi));
    const auto fr = periodic::floquet(rot, *t.hb, t.V, hr.constant());
    const auto fn = periodic::floquet(non, *t.hb, t.V, hn.constant());
    CHECK(fr.monodromy.converged);
    CHECK(fn.monodromy.converged);
    CHECK(fn.fundamental_frequency == Approx(2.0 * omega));  // nb = 4: nb Omega / 2
    const double d = worst_pairing(exponents_of(fr), exponents_of(fn), omega);
    WARN("UH-60A 100 kt: rotating vs nonrotating exponents, max distance modulo i Omega "
         << d << " 1/s (" << fr.monodromy.evaluations << " + " << fn.monodromy.evaluations << " evaluations of A)");
    CHECK(d < 1e-5);
    // the nonrotating resolution puts every exponent next to its constant-coefficient root
    for (const auto& e : fn.exponents) {
      INFO(e.label << ": " << e.exponent << " vs A_0 " << e.constant_coefficient);
      CHECK(std::abs(e.exponent - e.constant_coefficient) < 0.05 * (1.0 + std::abs(e.constant_coefficient)));
    }
  }
}

TEST_CASE("monodromy integration: a closed form and the error estimates", "[periodic]") {
  // A = alpha(psi) I + w J (J the rotation generator): the values of A commute at all azimuths,
  // so Phi = exp(int alpha dt) exp(w J T), multipliers exp(int alpha dt +- i w T)
  const double omega = 2.0, period = 2.0 * kPi;
  const double w = 1.7;
  auto A_at = [&](double psi) {
    Eigen::Matrix2d J;
    J << 0.0, -w, w, 0.0;
    return Eigen::MatrixXd(Eigen::Matrix2d::Identity() * (-0.3 + 0.5 * std::cos(psi) + std::sin(2.0 * psi)) + J);
  };
  // over T = period / omega: int alpha dt = -0.3 T (the harmonics integrate to zero)
  const double T = period / omega;
  const cd mu_expected = std::exp(cd(-0.3 * T, w * T));
  for (const int steps : {0, 16}) {
    periodic::MonodromyOptions o;
    o.steps = steps;
    const periodic::Monodromy m = periodic::monodromy(A_at, omega, period, o);
    const Eigen::EigenSolver<Eigen::MatrixXd> es(m.Phi);
    const cd e0 = es.eigenvalues()(0), e1 = es.eigenvalues()(1);
    const cd mu = std::abs(e0 - mu_expected) < std::abs(e1 - mu_expected) ? e0 : e1;
    INFO("steps " << steps << ": error estimate " << m.error_estimate << ", true error " << std::abs(mu - mu_expected));
    CHECK(std::abs(mu - mu_expected) < (steps ? 1e-5 : 1e-10));
    CHECK(std::abs(mu - mu_expected) <= std::max(m.error_estimate, 1e-14));
  }
  // a step discontinuity in A: uniform steps converge slowly, adaptive bisection finds it
  auto jump = [&](double psi) {
    Eigen::MatrixXd a(1, 1);
    a(0, 0) = psi < 1.0 ? -1.0 : 0.5;
    return a;
  };
  const double exact = std::exp((-1.0 * 1.0 + 0.5 * (period - 1.0)) / omega);
  periodic::MonodromyOptions adaptive;
  const auto ma = periodic::monodromy(jump, omega, period, adaptive);
  CHECK(ma.converged);
  CHECK(std::abs(ma.Phi(0, 0) - exact) < 1e-9 * exact);
  periodic::MonodromyOptions uniform;
  uniform.steps = 64;
  const auto mu = periodic::monodromy(jump, omega, period, uniform);
  CHECK(std::abs(mu.Phi(0, 0) - exact) > 1e-6 * exact);
  CHECK(mu.error_estimate > 1e-6);
  // an unreachable tolerance ends at the evaluation budget, reported as not converged
  periodic::MonodromyOptions strict;
  strict.tolerance = 1e-30;
  strict.max_evaluations = 400;
  const auto ms = periodic::monodromy(A_at, omega, period, strict);
  CHECK(!ms.converged);
  CHECK(ms.evaluations < 400 + 9 * (16 + 40));  // at most one more comparison per pending step
  CHECK(std::abs(Eigen::EigenSolver<Eigen::MatrixXd>(ms.Phi).eigenvalues()(0)) == Approx(std::abs(mu_expected)));
  // a model that is not finite is an error, not an endless bisection
  auto nan = [](double) { return Eigen::MatrixXd::Constant(1, 1, std::nan("")); };
  CHECK_THROWS_AS(periodic::monodromy(nan, omega, period), std::runtime_error);
  CHECK_THROWS_AS(periodic::monodromy(jump, omega, period,
                                      [] {
                                        periodic::MonodromyOptions o;
                                        o.steps = 3;
                                        return o;
                                      }()),
                  std::invalid_argument);
}

TEST_CASE("frequency-ambiguity rule: nearest constant-coefficient root, one to one, conjugates kept", "[periodic]") {
  const double wf = 10.0;
  // principal exponents of roots at -1 +- 13 i, -2 +- 4 i and -0.5 (wf = 10: 13 i -> 3 i)
  const std::vector<cd> principal{{-1.0, 3.0}, {-1.0, -3.0}, {-2.0, 4.0}, {-2.0, -4.0}, {-0.5, 0.0}};
  const std::vector<cd> constant{{-1.1, 12.8}, {-1.1, -12.8}, {-2.0, 4.1}, {-2.0, -4.1}, {-0.4, 0.0}};
  std::vector<int> matched;
  const auto k = periodic::resolve_shifts(principal, constant, wf, &matched);
  CHECK(k == std::vector<int>{1, -1, 0, 0, 0});
  CHECK(matched == std::vector<int>{0, 1, 2, 3, 4});
  CHECK(periodic::distance_modulo(cd(-1.0, 13.0), cd(-1.0, 3.0), wf) == Approx(0.0).margin(1e-12));
  CHECK(periodic::distance_modulo(cd(-1.0, 14.0), cd(-1.0, 3.0), wf) == Approx(1.0));
}

TEST_CASE("rotorad periodic: JSON, trims that do not converge, bad options", "[periodic][cli]") {
  SECTION("JSON with the harmonic matrices and the Floquet results") {
    const std::string out = test::write_temp_file("periodic.json", "");
    const auto r = test::run_cli("periodic uh60a --speed 100 --harmonics 2 --points 12 --floquet --json --out " + out);
    INFO(r.output.substr(0, 2000));
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.output);
    std::ifstream in(out);
    const auto jf = nlohmann::json::parse(in);
    CHECK(jf == j);
    CHECK(j["case"] == "uh60a");
    CHECK(j["frame"] == "nonrotating");
    CHECK(j["period"]["azimuth_rad"].get<double>() == Approx(kPi));
    CHECK(j["period"]["seconds"].get<double>() == Approx(kPi / j["rotor_speed"].get<double>()));
    CHECK(j["flight"]["airspeed_kt"].get<double>() == 100.0);
    const size_t n = j["states"].size(), m = j["inputs"].size(), q = j["outputs"].size();
    CHECK(n == 28);
    CHECK(j["states"][0].contains("unit"));
    CHECK(j["states"][0].contains("frame"));
    for (const std::string name : {"A0", "A1c", "A1s", "A2c", "A2s", "B0", "B2s", "C1c", "D2s"}) {
      INFO(name);
      REQUIRE(j.contains(name));
    }
    CHECK(!j.contains("A3c"));
    CHECK(j["A1s"].size() == n);
    CHECK(j["A1s"][0].size() == n);
    CHECK(j["B0"][0].size() == m);
    CHECK(j["C0"].size() == q);
    CHECK(j["reconstruction_check"]["relative_error_A"].get<double>() < 1e-2);
    const auto& f = j["floquet"];
    CHECK(f["multipliers"].size() == n);
    CHECK(f["exponents"].size() == n);
    CHECK(f["constant_coefficient"].size() == n);
    for (const char* key : {"re", "im", "frequency", "damping", "label"}) CHECK(f["exponents"][0].contains(key));
    for (const char* key : {"re", "im", "abs"}) CHECK(f["multipliers"][0].contains(key));
    CHECK(f["integration_error_estimate"].get<double>() < 1e-8);
    CHECK(f["steps"].get<int>() >= 16);
    // the multiplier is exp(eta T)
    const double T = j["period"]["time"].get<double>();
    for (size_t i = 0; i < n; ++i) {
      const cd eta(f["exponents"][i]["re"].get<double>(), f["exponents"][i]["im"].get<double>());
      const cd mu(f["multipliers"][i]["re"].get<double>(), f["multipliers"][i]["im"].get<double>());
      CHECK(std::abs(std::exp(eta * T) - mu) < 1e-9);
    }
  }
  SECTION(".mat export") {
    const std::string out = test::write_temp_file("periodic.mat", "");
    const auto r = test::run_cli("periodic uh60a --speed 100 --harmonics 1 --points 8 --floquet --json --out " + out);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.output);
    const ExportSet e = read_mat(out);
    auto matrix = [&](const std::string& name) -> const Eigen::MatrixXd* {
      for (const auto& [n, m] : e.matrices)
        if (n == name) return &m;
      return nullptr;
    };
    for (const std::string name : {"A0", "A1c", "A1s", "B1s", "C0", "D1c", "Phi", "floquet_exponents"}) {
      INFO(name);
      REQUIRE(matrix(name) != nullptr);
    }
    CHECK((*matrix("A1s"))(2, 5) == j["A1s"][2][5].get<double>());
    CHECK((*matrix("floquet_exponents"))(3, 1) == j["floquet"]["exponents"][3]["im"].get<double>());
    CHECK(matrix("A2c") == nullptr);
  }
  SECTION("text summary, rotating frame, no Floquet") {
    const auto r = test::run_cli("periodic uh60a --speed 60 --frame rotating --harmonics 1 --points 8");
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(r.output.find("rotating coordinates") != std::string::npos);
    CHECK(r.output.find("1c") != std::string::npos);
  }
  SECTION("a trim that cannot converge: exit 1, no model") {
    const auto r = test::run_cli("periodic uh60a --speed 100 --set environment.air_density=0.0 --floquet");
    INFO(r.output);
    CHECK(r.exit_code == 1);
    CHECK(r.output.find("did not converge") != std::string::npos);
    CHECK(r.output.find("A0") == std::string::npos);
  }
  SECTION("bad options: exit 2") {
    for (const std::string args :
         {"periodic uh60a --frame sideways", "periodic uh60a --harmonics 4 --points 5", "periodic uh60a --harmonics -1",
          "periodic uh60a --derivatives exact", "periodic uh60a --floquet --floquet-steps 3", "periodic no-such-case",
          "periodic uh60a --out result.txt", "periodic uh60a --points abc"}) {
      const auto r = test::run_cli(args);
      INFO(args << "\n" << r.output);
      CHECK(r.exit_code == 2);
    }
  }
}
