// The simulator solves the mass matrix at every derivative: where the matrix is singular it must
// say so, naming the DOFs, not return accelerations from a singular LU.
// Gimbal lock makes one such state: with flap, lag and pitch hinges at one point (kFlpt, no
// hinge spacing), a lag angle of 90 deg turns the pitch (torsion) axis onto the flap axis, so
// flap and torsion rotate the blade about one line and their columns of M coincide.
#include "linear/linearizer.h"
#include "sim/integrator.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

using namespace rotorad;

TEST_CASE("a state where the mass matrix is singular is refused by name", "[sim][mass_matrix][defect]") {
  auto p = test::simple_helicopter(3, HingeSequence::kFlpt);
  p.rotor.first_offset = 0.05;
  p.rotor.second_offset = 0.0;
  const Model model(p);
  const Layout& L = model.layout();
  const Eigen::VectorXd X0 = test::spinning_state(model);
  Selection sel;
  sel.rotor_dofs = {kFlap, kLag, kTorsion};
  const sim::Simulator s(model, sel, X0);  // regular at rest
  Eigen::VectorXd dz;
  s.derivative(0.0, s.initial_state(), {}, dz);
  REQUIRE(dz.allFinite());
  // blade 1 lagged by 90 deg: gimbal lock
  Eigen::VectorXd X = X0;
  X(L.r() + L.blade_index(kLag, 0)) = 1.5707963267948966;
  const Eigen::VectorXd z = s.state_of(X);
  try {
    s.derivative(0.0, z, {}, dz);
    FAIL("no error at a singular mass matrix; dz finite: " << dz.allFinite());
  } catch (const linear::SingularMassMatrix& e) {
    INFO(e.what());
    CHECK(std::string(e.what()).find("_1_ddot") != std::string::npos);
  }
}
