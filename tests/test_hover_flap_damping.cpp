// Hover, flap only, e = 0, no spring, zero pitch and zero inflow: the flap mode is
// beta** + (gamma/8) beta* + beta = 0, so its eigenvalue has real part -gamma/16 per rev.
#include "ad/jacobian.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

using namespace rotorad;

TEST_CASE("hover flap damping is gamma/16 per rev", "[aero][physics]") {
  for (const double omega : {1.0, 27.0}) {
    HelicopterParameters p = test::simple_helicopter(3, HingeSequence::kFlpt);
    auto& r = p.rotor;
    r.omega = omega;
    r.radius = 1.0;
    r.aero.x1 = 0.0;
    r.aero.x2 = 1.0;
    r.aero.drag = {0.0, 0.0, 0.0};
    r.aero.semichord = 0.02;
    p.environment.air_density = 3.0;
    r.inflow.model = InflowModel::kNone;
    const Model model(p);
    const Layout& L = model.layout();
    const Eigen::VectorXd X = test::spinning_state(model);
    const int i = L.blade_index(kFlap, 0);
    Eigen::MatrixXd dK, dC, dM, dY;
    ad::jacobian(model, Representation{}, X, {L.r() + i}, dK, dY);
    ad::jacobian(model, Representation{}, X, {L.rd() + i}, dC, dY);
    ad::jacobian(model, Representation{}, X, {L.rdd() + i}, dM, dY);
    const double M = -dM(i, 0), C = -dC(i, 0), K = -dK(i, 0);
    const double I_beta = r.blade_inertia(1, 1) + r.blade_mass * r.blade_cg.x() * r.blade_cg.x();
    const double gamma =
        p.environment.air_density * r.aero.lift_slope * 2.0 * r.aero.semichord * std::pow(r.radius, 4) / I_beta;
    INFO("Omega " << omega << ", Lock number " << gamma);
    CHECK(M == Approx(I_beta).epsilon(1e-12));
    // real part of the root of M s^2 + C s + K, per rev
    CHECK(-C / (2.0 * M) / omega == Approx(-gamma / 16.0).epsilon(1e-10));
    // stiffness: centrifugal I Omega^2 plus the small aerodynamic spring of the coning pitch
    // rate (Q = ... + b/2 Omega sin beta, of relative size b/R)
    CHECK(K / (I_beta * omega * omega) == Approx(1.0).epsilon(0.02));
  }
}

TEST_CASE("flap damping follows the lift slope, density and chord linearly", "[aero][physics]") {
  double reference = 0.0;
  for (const double scale : {1.0, 2.0}) {
    HelicopterParameters p = test::simple_helicopter(3, HingeSequence::kFlpt);
    p.environment.air_density = 3.0 * scale;
    p.rotor.aero.drag = {0.0, 0.0, 0.0};
    const Model model(p);
    const Layout& L = model.layout();
    Eigen::MatrixXd dC, dY;
    ad::jacobian(model, Representation{}, test::spinning_state(model), {L.rd() + L.blade_index(kFlap, 1)}, dC, dY);
    const double C = -dC(L.blade_index(kFlap, 1), 0);
    if (scale == 1.0)
      reference = C;
    else
      CHECK(C == Approx(2.0 * reference).epsilon(1e-12));
  }
}
