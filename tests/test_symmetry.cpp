// Invariants: relabelling the blades while advancing the azimuth by 2 pi / nb describes the
// same physical state (exact, any flight condition), and in hover with identical blades the
// rotor is axisymmetric: every blade sees the same equations at every azimuth.
#include "ad/jacobian.h"
#include "core/multiblade.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

using namespace rotorad;

namespace {

Model symmetric_case(int nb) {
  HelicopterParameters p = test::simple_helicopter(nb, HingeSequence::kFlpt);
  p.environment.air_density = 1.5;
  p.environment.gravity = 0.3;
  p.rotor.first_offset = 0.05;
  p.rotor.springs.stiffness = Vec3d(0.002, 0.03, 0.05);
  p.rotor.aero.drag = {0.01, 0.0, 0.5};
  p.rotor.aero.twist_slope = -0.1;
  p.rotor.inflow.model = InflowModel::kPittPeters;
  p.rotor.blade_accelerometers.push_back({"tip", Vec3d(0.9, 0, 0), Vec3d(0, 0, 1)});
  return Model(p);
}

}  // namespace

TEST_CASE("advancing psi by 2 pi / nb and relabelling blades changes nothing", "[symmetry]") {
  for (int nb : {3, 4, 5}) {
    const Model model = symmetric_case(nb);
    const Layout& L = model.layout();
    const Eigen::VectorXd X = test::random_state(model, 13u + nb, 0.1);
    Eigen::VectorXd X2 = X;
    X2(L.f() + kPsi) += 2.0 * multiblade::kPi / nb;
    // blade k at psi + 2 pi/nb is where blade k+1 was: new blade k carries old blade k+1
    auto shift = [&](Eigen::VectorXd& v, int offset, int groups) {
      for (int g = 0; g < groups; ++g)
        for (int k = 0; k < nb; ++k) v(offset + g * nb + k) = X(offset + g * nb + (k + 1) % nb);
    };
    shift(X2, L.r(), 3);
    shift(X2, L.rd(), 3);
    shift(X2, L.rdd(), 3);
    shift(X2, L.theta(), 3);
    Eigen::VectorXd E, Y, E2, Y2;
    ad::evaluate_double(model, Representation{}, X, E, Y);
    ad::evaluate_double(model, Representation{}, X2, E2, Y2);
    INFO("nb " << nb);
    for (int g = 0; g < 3; ++g)
      for (int k = 0; k < nb; ++k)
        CHECK(E2(g * nb + k) == Approx(E(g * nb + (k + 1) % nb)).epsilon(1e-11).margin(1e-13));
    CHECK((E2.tail(L.nf + L.nx) - E.tail(L.nf + L.nx)).norm() <= 1e-11 * E.norm());
    for (int g = 0; g < L.nw / nb; ++g)
      for (int k = 0; k < nb; ++k)
        CHECK(Y2(g * nb + k) == Approx(Y(g * nb + (k + 1) % nb)).epsilon(1e-11).margin(1e-13));
    CHECK((Y2.tail(L.ny) - Y.tail(L.ny)).norm() <= 1e-11 * (1 + Y.norm()));
  }
}

TEST_CASE("hover with identical blades is axisymmetric", "[symmetry]") {
  for (int nb : {3, 4}) {
    const Model model = symmetric_case(nb);
    const Layout& L = model.layout();
    Eigen::VectorXd X = test::spinning_state(model);
    for (int k = 0; k < nb; ++k) {
      X(L.r() + L.blade_index(kFlap, k)) = 0.05;
      X(L.r() + L.blade_index(kLag, k)) = -0.02;
      X(L.r() + L.blade_index(kTorsion, k)) = 0.01;
      X(L.theta() + L.blade_index(kPitch, k)) = 0.1;
    }
    X(L.x()) = 0.04;
    // no gravity here: it would load the blades differently as the shaft is vertical but the
    // hub forces must stay axial regardless of psi
    Eigen::VectorXd E0, Y0;
    RotorSummary<double> s0;
    ad::evaluate_double(model, Representation{}, X, E0, Y0, &s0);
    for (const double psi : {0.3, 1.1, 2.9}) {
      Eigen::VectorXd Xp = X, E, Y;
      Xp(L.f() + kPsi) = psi;
      RotorSummary<double> s;
      ad::evaluate_double(model, Representation{}, Xp, E, Y, &s);
      for (int g = 0; g < 3; ++g)
        for (int k = 0; k < nb; ++k) CHECK(E(g * nb + k) == Approx(E0(g * nb)).epsilon(1e-11));
      CHECK((s.hub_force_F - s0.hub_force_F).norm() <= 1e-11 * s0.hub_force_F.norm());
      CHECK((s.hub_moment_F - s0.hub_moment_F).norm() <= 1e-11 * (1 + s0.hub_moment_F.norm()));
      CHECK(s.hub_force_F.head<2>().norm() <= 1e-11 * s.hub_force_F.norm());  // axial only
      CHECK(E(L.x_eq() + 1) == Approx(0.0).margin(1e-14));                    // no cyclic loading
      CHECK(E(L.x_eq() + 2) == Approx(0.0).margin(1e-14));
    }
  }
}
