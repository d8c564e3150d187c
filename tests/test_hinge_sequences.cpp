// Hinge sequences: flpt and lfpt agree wherever the second rotation is zero (f = 0), and all
// six agree on every equation not tied to a hinge axis when flap and lag are zero.
#include "ad/jacobian.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

using namespace rotorad;

namespace {

struct Result {
  Eigen::VectorXd E, Y;
};

Result evaluate_with(HingeSequence seq, const Eigen::VectorXd& X, double air_density) {
  HelicopterParameters p = test::simple_helicopter(4, seq);
  p.environment.air_density = air_density;
  p.environment.gravity = 0.5;
  p.rotor.first_offset = 0.05;
  p.rotor.inflow.model = InflowModel::kPittPeters;
  const Model model(p);
  Result r;
  ad::evaluate_double(model, Representation{}, X, r.E, r.Y);
  return r;
}

Eigen::VectorXd state_with(int zero_type, unsigned seed) {
  HelicopterParameters p = test::simple_helicopter(4, HingeSequence::kFlpt);
  p.rotor.inflow.model = InflowModel::kPittPeters;
  const Model model(p);
  const Layout& L = model.layout();
  Eigen::VectorXd X = test::random_state(model, seed, 0.15);
  for (int k = 0; k < L.nb; ++k)
    for (int b : {L.r(), L.rd(), L.rdd()}) X(b + L.blade_index(zero_type, k)) = 0.0;
  for (int k = 0; k < L.nb; ++k) X(L.theta() + L.blade_index(kPitch, k)) = 0.1 * (k + 1);
  return X;
}

}  // namespace

TEST_CASE("flpt and lfpt agree when lag or flap is zero", "[blade][hinges]") {
  const Layout L(4, 3, 0, 0, 0);
  for (const double rho : {0.0, 2.0}) {
    // lag zero: everything agrees but the lag equations and lag hinge moments (axes differ)
    {
      const Eigen::VectorXd X = state_with(kLag, 3u);
      const Result a = evaluate_with(HingeSequence::kFlpt, X, rho);
      const Result b = evaluate_with(HingeSequence::kLfpt, X, rho);
      for (int i = 0; i < L.size_e(); ++i) {
        if (i >= L.r_eq() + kLag * L.nb && i < L.r_eq() + (kLag + 1) * L.nb) continue;
        INFO("E(" << i << ") rho " << rho);
        CHECK(a.E(i) == Approx(b.E(i)).epsilon(1e-12).margin(1e-12));
      }
    }
    // flap zero: everything agrees but the flap equations
    {
      const Eigen::VectorXd X = state_with(kFlap, 4u);
      const Result a = evaluate_with(HingeSequence::kFlpt, X, rho);
      const Result b = evaluate_with(HingeSequence::kLfpt, X, rho);
      for (int i = 0; i < L.size_e(); ++i) {
        if (i >= L.r_eq() + kFlap * L.nb && i < L.r_eq() + (kFlap + 1) * L.nb) continue;
        INFO("E(" << i << ") rho " << rho);
        CHECK(a.E(i) == Approx(b.E(i)).epsilon(1e-12).margin(1e-12));
      }
    }
  }
}

TEST_CASE("with flap and lag zero all six sequences give the same fixed, inflow and torsion equations",
          "[blade][hinges]") {
  Eigen::VectorXd X = state_with(kFlap, 5u);
  const Layout L(4, 3, 0, 0, 0);
  for (int k = 0; k < L.nb; ++k)
    for (int b : {L.r(), L.rd(), L.rdd()}) X(b + L.blade_index(kLag, k)) = 0.0;
  const Result ref = evaluate_with(HingeSequence::kFlpt, X, 2.0);
  for (const HingeSequence seq :
       {HingeSequence::kFplt, HingeSequence::kPflt, HingeSequence::kLfpt, HingeSequence::kLpft, HingeSequence::kPlft}) {
    const Result r = evaluate_with(seq, X, 2.0);
    for (int i = L.r_eq() + kTorsion * L.nb; i < L.size_e(); ++i) {
      INFO(to_string(seq) << " E(" << i << ")");
      CHECK(r.E(i) == Approx(ref.E(i)).epsilon(1e-12).margin(1e-12));
    }
  }
}

TEST_CASE("pitch outboard of the hinges couples flap and lag through the pitched inertia", "[blade][hinges]") {
  // flpt: the blade is pitched by theta relative to both hinge axes, so the flap-lag inertia
  // product is (I_zz - I_yy) sin(theta) cos(theta); pflt pitches the hinges with the blade, so
  // the two stay principal and uncoupled.
  const double pitch = 0.3;
  for (const HingeSequence seq : {HingeSequence::kFlpt, HingeSequence::kPflt}) {
    const HelicopterParameters p = test::simple_helicopter(3, seq);
    const Model model(p);
    const Layout& L = model.layout();
    Eigen::VectorXd X = test::spinning_state(model);
    X(L.theta() + L.blade_index(kPitch, 0)) = pitch;
    const Eigen::MatrixXd M = ad::mass_matrix(model, Representation{}, X);
    const double coupling = std::abs(M(L.blade_index(kFlap, 0), L.blade_index(kLag, 0)));
    const double expected = seq == HingeSequence::kFlpt ? (p.rotor.blade_inertia(2, 2) - p.rotor.blade_inertia(1, 1)) *
                                                              std::sin(pitch) * std::cos(pitch)
                                                        : 0.0;
    INFO(to_string(seq));
    CHECK(coupling == Approx(expected).epsilon(1e-10).margin(1e-15));
  }
}

TEST_CASE("flap-hinge cant gives delta-3 pitch-flap coupling of the seed's sign", "[blade][hinges]") {
  // tan(delta3) = -tan(zeta_p) cos(beta_p) (flpt): with zeta_p < 0, flap up pitches the blade
  // nose down by beta sin(zeta_p), which unloads it: the aerodynamic flap stiffness grows by
  // about the lift-curve moment times tan(delta3) (centrifugal parts removed by differencing).
  double aero_stiffness[2];
  for (int i = 0; i < 2; ++i) {
    double K[2];
    for (int j = 0; j < 2; ++j) {
      HelicopterParameters p = test::simple_helicopter(3, HingeSequence::kFlpt);
      p.environment.air_density = j == 0 ? 0.0 : 2.0;
      p.rotor.cant = i == 0 ? 0.0 : -0.4;
      const Model model(p);
      const Layout& L = model.layout();
      Eigen::MatrixXd dE, dY;
      ad::jacobian(model, Representation{}, test::spinning_state(model), {L.r() + L.blade_index(kFlap, 0)}, dE, dY);
      K[j] = -dE(L.blade_index(kFlap, 0), 0);
    }
    aero_stiffness[i] = K[1] - K[0];
  }
  // lift moment per unit pitch: rho a b Omega^2 int x^3 dx over the blade, times the hinge
  // projection cos(zeta_p) and the pitch per flap sin(-zeta_p)
  const double rho = 2.0, a = 2.0 * 3.14159265358979323846, b = 0.03;
  const double per_pitch = rho * a * b * 0.25;
  CHECK(aero_stiffness[1] - aero_stiffness[0] == Approx(per_pitch * std::sin(0.4) * std::cos(0.4)).epsilon(0.05));
}
