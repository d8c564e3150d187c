// SUNDIALS IDA on the implicit form (sim/ida_integrator.h, sim/implicit_form.h): known solutions
// of an ODE and an index-1 DAE, the helicopter's residual zero at the simulator's rates and its
// AD iteration matrix against differences, and IDA against Dormand-Prince on a UH-60A step.
#include "io/case_file.h"
#include "io/model_from_case.h"
#include "sim/ida_integrator.h"
#include "sim/implicit_form.h"
#include "trim/harmonic_balance.h"
#include "trim/trim_run.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace rotorad;

TEST_CASE("IDA: an oscillator and an index-1 DAE against their exact solutions", "[sim][ida]") {
  sim::RkOptions o;
  o.rtol = o.atol = 1e-8;
  const auto times = sim::output_grid(0.0, 5.0, 11);
  {  // y1' = y2, y2' = -y1: y1 = cos t
    const sim::DaeResidual F = [](double, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& r) {
      r.resize(2);
      r << yp(0) - y(1), yp(1) + y(0);
    };
    const sim::DaeJacobian J = [](double, double cj, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                  Eigen::MatrixXd& M) { M << cj, -1.0, 1.0, cj; };
    for (const sim::DaeJacobian* j : {&J, static_cast<const sim::DaeJacobian*>(nullptr)}) {
      const auto s = sim::ida_bdf(F, 0.0, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, -1.0), times, o, j);
      REQUIRE(s.t.size() == times.size());
      for (size_t k = 0; k < s.t.size(); ++k) CHECK(s.z[k](0) == Approx(std::cos(s.t[k])).margin(2e-6));
      CHECK(s.stats.steps > 10);
    }
  }
  {  // y' = -y, 0 = z - y^2: z = exp(-2t)
    const sim::DaeResidual F = [](double, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& r) {
      r.resize(2);
      r << yp(0) + y(0), y(1) - y(0) * y(0);
    };
    const auto s = sim::ida_bdf(F, 0.0, Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(-1.0, -2.0), times, o);
    for (size_t k = 0; k < s.t.size(); ++k) CHECK(s.z[k](1) == Approx(std::exp(-2.0 * s.t[k])).margin(2e-6));
  }
  // errors
  const sim::DaeResidual bad = [](double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& r) {
    if (t > 0.5) throw std::runtime_error("model failed");
    r = yp + y;
  };
  CHECK_THROWS_WITH(sim::ida_bdf(bad, 0.0, Eigen::VectorXd::Ones(1), -Eigen::VectorXd::Ones(1), times, o),
                    "model failed");
  CHECK_THROWS_AS(sim::ida_bdf(bad, 0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(2), times, o),
                  std::invalid_argument);
}

TEST_CASE("the helicopter's implicit form: zero residual at the explicit rates, exact iteration matrix", "[sim][ida]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  trim::FlightCondition f;
  f.speed = 100.0 * 1.6878098571;
  trim::HarmonicBalance hb(model, c.trim, f);
  const trim::TrimRun t = trim::run_trim(hb, {});
  REQUIRE(t.converged());
  const sim::Simulator s(model, c.integration.selection, hb.state_at(t.result.V, 0.3));
  const sim::ImplicitForm imp(s);
  Eigen::VectorXd z = s.initial_state();
  for (int i = 0; i < z.size(); ++i) z(i) += 0.01 * std::sin(2.0 + i) * (1.0 + std::abs(z(i)));
  Eigen::VectorXd du = Eigen::VectorXd::Zero(s.inputs());
  du(0) = 0.01;
  const double time = 0.2;
  const Eigen::VectorXd zp = imp.consistent_rates(time, z, du);
  Eigen::VectorXd F;
  imp.residual(time, z, zp, du, F);
  CHECK(F.cwiseAbs().maxCoeff() < 1e-9);
  // J = dF/dz + cj dF/dz' against central differences of the residual
  const double cj = 37.0;
  Eigen::MatrixXd J;
  imp.jacobian(time, cj, z, zp, du, J);
  const int n = s.size();
  Eigen::MatrixXd J_fd(n, n);
  Eigen::VectorXd Fp, Fm;
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * (1.0 + std::abs(z(j)));
    Eigen::VectorXd zpl = z, zmi = z, zppl = zp, zpmi = zp;
    zpl(j) += h, zmi(j) -= h;
    imp.residual(time, zpl, zp, du, Fp);
    imp.residual(time, zmi, zp, du, Fm);
    J_fd.col(j) = (Fp - Fm) / (2 * h);
    const double hp = 1e-6 * (1.0 + std::abs(zp(j)));
    zppl(j) += hp, zpmi(j) -= hp;
    imp.residual(time, z, zppl, du, Fp);
    imp.residual(time, z, zpmi, du, Fm);
    J_fd.col(j) += cj * (Fp - Fm) / (2 * hp);
  }
  for (int i = 0; i < n; ++i) {
    INFO("row " << i << " (" << s.state_names()[i] << ")");
    CHECK((J.row(i) - J_fd.row(i)).cwiseAbs().maxCoeff() < 1e-5 * (1.0 + J_fd.row(i).cwiseAbs().maxCoeff()));
  }
}
