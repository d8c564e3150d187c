// The tail rotor in the assembled UH-60A: its collective yaws the nose left (thrust to the
// right at the tail), its thrust follows the canted shaft, and a non-converged inflow solve
// is reported to the caller (and by `rotorad eval` with a non-zero exit status).
#include "ad/jacobian.h"
#include "io/model_from_case.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

using namespace rotorad;

TEST_CASE("tail-rotor collective yaws the nose left through the canted thrust", "[tail][model]") {
  const Model model = build_model(load_case("uh60a"));
  const Layout& L = model.layout();
  Eigen::VectorXd X = rest_state(model);
  X(L.u() + kTailRotorCollective) = 0.2;
  Eigen::MatrixXd dE, dY;
  Eigen::VectorXd E;
  ad::jacobian(model, Representation{}, X, {L.u() + kTailRotorCollective}, dE, dY, &E);
  CHECK(dE(L.f_eq() + kThetaZ, 0) < 0.0);  // nose-left yaw moment
  CHECK(dE(L.f_eq() + kRmy, 0) > 0.0);     // side force to the right
  CHECK(dE(L.f_eq() + kRmz, 0) < 0.0);     // and up (20 deg cant)
  // the force direction is the shaft: tan(20 deg) = up / right
  CHECK(-dE(L.f_eq() + kRmz, 0) / dE(L.f_eq() + kRmy, 0) == Approx(std::tan(0.349066)).epsilon(1e-3));
}

TEST_CASE("a tail-rotor solve that does not converge is reported", "[tail][model]") {
  const Model model = build_model(load_case("uh60a", {"tail.rotor.max_iterations=1", "tail.rotor.tolerance=1e-14"}));
  Eigen::VectorXd X = rest_state(model), E, Y;
  X(model.layout().u() + kTailRotorCollective) = 0.3;
  RotorSummary<double> s;
  ad::evaluate_double(model, Representation{}, X, E, Y, &s);
  CHECK_FALSE(s.tail_rotor_converged);
  CHECK(E.allFinite());
  const auto r =
      test::run_cli("eval uh60a --at-rest --set tail.rotor.max_iterations=1 --set tail.rotor.tolerance=1e-14");
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("did not converge") != std::string::npos);
}
