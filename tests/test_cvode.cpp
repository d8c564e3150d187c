// The implicit/stiff integrator (sim/cvode_integrator.h, SUNDIALS CVODE BDF): a stiff linear
// system against its exact solution and against Dormand-Prince's stability-limited step count, a
// nonlinear scalar ODE with a known solution, the analytic Jacobian giving the same answer, and
// CVODE failures reported as exceptions naming the flag.
#include "sim/cvode_integrator.h"
#include "sim/integrator.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using namespace rotorad;

namespace {

// Scalar loops instead of Eigen reductions on these tiny vectors: GCC 12 with -march=native
// (AVX-512) reports false -Wmaybe-uninitialized in the packet code of maxCoeff/sum and the GEMM kernels.
double max_abs_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double e = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a(i) - b(i)));
  return e;
}
Eigen::VectorXd mul(const Eigen::MatrixXd& A, const Eigen::VectorXd& x) {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(A.rows());
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j) y(i) += A(i, j) * x(j);
  return y;
}
double sum(const Eigen::VectorXd& a) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) s += a(i);
  return s;
}

// A = V diag(-1, -1e4) V^-1 with a non-orthogonal V, so both components see both modes.
struct StiffLinear {
  Eigen::MatrixXd V{2, 2}, Vinv, A;
  Eigen::VectorXd lambda{2};
  StiffLinear() {
    V << 1.0, 1.0, 0.5, -1.0;
    lambda << -1.0, -1.0e4;
    Vinv.resize(2, 2);
    Vinv << 2.0 / 3.0, 2.0 / 3.0, 1.0 / 3.0, -2.0 / 3.0;
    A = Eigen::MatrixXd::Zero(2, 2);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k) A(i, j) += V(i, k) * lambda(k) * Vinv(k, j);
  }
  Eigen::VectorXd exact(double t, const Eigen::VectorXd& z0) const {
    const Eigen::VectorXd c = mul(Vinv, z0);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(2);
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 2; ++i) z(i) += V(i, k) * std::exp(lambda(k) * t) * c(k);
    return z;
  }
  sim::OdeRhs rhs() const {
    return [this](double, const Eigen::VectorXd& z, Eigen::VectorXd& dz) { dz = mul(A, z); };
  }
  sim::OdeJacobian jacobian() const {
    return [this](double, const Eigen::VectorXd&, Eigen::MatrixXd& J) { J = A; };
  }
};

double max_error(const sim::OdeSolution& s, const StiffLinear& p, const Eigen::VectorXd& z0) {
  double e = 0.0;
  for (size_t i = 0; i < s.t.size(); ++i) e = std::max(e, max_abs_diff(s.z[i], p.exact(s.t[i], z0)));
  return e;
}

sim::RkOptions tight() {
  sim::RkOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  return opt;
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

}  // namespace

TEST_CASE("cvode_bdf: stiff linear system, exact solution and far fewer steps than Dormand-Prince", "[cvode]") {
  const StiffLinear p;
  const Eigen::VectorXd z0 = (Eigen::VectorXd(2) << 1.0, 2.0).finished();
  const auto grid = sim::output_grid(0.0, 10.0, 21);
  const auto s = sim::cvode_bdf(p.rhs(), 0.0, z0, grid, tight());
  REQUIRE(s.t.size() == grid.size());
  CHECK(s.t.front() == 0.0);
  CHECK(s.z.front() == z0);
  const double e = max_error(s, p, z0);
  CHECK(e < 1e-6);

  const auto dp = sim::dormand_prince(p.rhs(), 0.0, z0, grid, tight());
  const double e_dp = max_error(dp, p, z0);
  WARN("stiff linear: CVODE BDF " << s.stats.steps << " steps, " << s.stats.rhs_evaluations << " f evaluations, "
                                  << s.stats.rejected << " rejected, max error " << e << "; Dormand-Prince "
                                  << dp.stats.steps << " steps, " << dp.stats.rhs_evaluations
                                  << " f evaluations, max error " << e_dp);
  CHECK(e_dp < 1e-6);
  // Dormand-Prince is held at h |lambda| ~ 3.3 by stability: about 10 * 1e4 / 3.3 = 3e4 steps.
  CHECK(dp.stats.steps > 20000);
  CHECK(s.stats.steps * 20 < dp.stats.steps);
  CHECK(s.stats.rhs_evaluations * 20 < dp.stats.rhs_evaluations);
  CHECK(s.stats.steps > 0);
  CHECK(s.stats.rejected >= 0);
}

TEST_CASE("cvode_bdf: nonlinear scalar ODE y' = y cos t", "[cvode]") {
  const sim::OdeRhs f = [](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
    dz.resize(1);
    dz(0) = z(0) * std::cos(t);
  };
  const sim::OdeJacobian jac = [](double t, const Eigen::VectorXd&, Eigen::MatrixXd& J) { J(0, 0) = std::cos(t); };
  const Eigen::VectorXd z0 = Eigen::VectorXd::Constant(1, 1.0);
  const auto grid = sim::output_grid(0.0, 20.0, 41);
  for (const double rtol : {1e-6, 1e-8, 1e-10}) {
    sim::RkOptions opt;
    opt.rtol = rtol;
    opt.atol = rtol * 1e-2;
    const auto s = sim::cvode_bdf(f, 0.0, z0, grid, opt);
    const auto sj = sim::cvode_bdf(f, 0.0, z0, grid, opt, &jac);
    REQUIRE(s.t.size() == grid.size());
    REQUIRE(sj.t.size() == grid.size());
    double e = 0.0, ej = 0.0, d = 0.0;
    for (size_t i = 0; i < grid.size(); ++i) {
      const double y = std::exp(std::sin(grid[i]));
      e = std::max(e, std::abs(s.z[i](0) - y) / y);
      ej = std::max(ej, std::abs(sj.z[i](0) - y) / y);
      d = std::max(d, std::abs(s.z[i](0) - sj.z[i](0)) / y);
    }
    WARN("y' = y cos t, rtol " << rtol << ": " << s.stats.steps << " steps, " << s.stats.rhs_evaluations
                               << " f evaluations, max relative error " << e << "; analytic Jacobian " << sj.stats.steps
                               << " steps, " << sj.stats.rhs_evaluations << " f evaluations, error " << ej);
    // CVODE's global error is a modest multiple of the local tolerance.
    CHECK(e < 200 * rtol);
    CHECK(ej < 200 * rtol);
    CHECK(d < 200 * rtol);
  }
}

TEST_CASE("cvode_bdf: analytic Jacobian gives the same answer as difference quotients", "[cvode]") {
  const StiffLinear p;
  const Eigen::VectorXd z0 = (Eigen::VectorXd(2) << 1.0, 2.0).finished();
  const auto grid = sim::output_grid(0.0, 10.0, 21);
  const auto jac = p.jacobian();
  const auto dq = sim::cvode_bdf(p.rhs(), 0.0, z0, grid, tight());
  const auto an = sim::cvode_bdf(p.rhs(), 0.0, z0, grid, tight(), &jac);
  REQUIRE(an.t.size() == grid.size());
  CHECK(max_error(an, p, z0) < 1e-6);
  double d = 0.0;
  for (size_t i = 0; i < grid.size(); ++i) d = std::max(d, max_abs_diff(an.z[i], dq.z[i]));
  CHECK(d < 1e-6);
  // The analytic Jacobian saves the difference quotients' n = 2 evaluations per Jacobian.
  CHECK(an.stats.rhs_evaluations < dq.stats.rhs_evaluations);
  WARN("stiff linear, analytic Jacobian: " << an.stats.steps << " steps, " << an.stats.rhs_evaluations
                                           << " f evaluations (difference quotients: " << dq.stats.steps << ", "
                                           << dq.stats.rhs_evaluations << ")");

  // A 3-state nonlinear system (Robertson's chemical kinetics, the classic stiff test) with
  // and without its analytic Jacobian.
  const sim::OdeRhs rob = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    dy.resize(3);
    dy(0) = -0.04 * y(0) + 1e4 * y(1) * y(2);
    dy(2) = 3e7 * y(1) * y(1);
    dy(1) = -dy(0) - dy(2);
  };
  const sim::OdeJacobian rob_jac = [](double, const Eigen::VectorXd& y, Eigen::MatrixXd& J) {
    J << -0.04, 1e4 * y(2), 1e4 * y(1),               //
        0.04, -1e4 * y(2) - 6e7 * y(1), -1e4 * y(1),  //
        0.0, 6e7 * y(1), 0.0;
  };
  sim::RkOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-14;
  const Eigen::VectorXd y0 = Eigen::VectorXd::Unit(3, 0);
  const std::vector<double> times{0.4, 4.0, 40.0, 400.0, 4e4};
  const auto r1 = sim::cvode_bdf(rob, 0.0, y0, times, opt);
  const auto r2 = sim::cvode_bdf(rob, 0.0, y0, times, opt, &rob_jac);
  REQUIRE(r1.t.size() == times.size());
  REQUIRE(r2.t.size() == times.size());
  for (size_t i = 0; i < times.size(); ++i) {
    CHECK(std::abs(sum(r1.z[i]) - 1.0) < 1e-8);  // mass conservation
    CHECK(max_abs_diff(r1.z[i], r2.z[i]) < 1e-6);
    CHECK(std::abs(r1.z[i](1) - r2.z[i](1)) < 1e-3 * std::abs(r1.z[i](1)) + 1e-12);
  }
  // Reference values (SUNDIALS' cvRoberts_dns example output, computed at rtol 1e-4, hence the
  // loose comparison).
  CHECK(r2.z[0](0) == Approx(9.851641e-01).epsilon(1e-4));
  CHECK(r2.z[0](1) == Approx(3.386242e-05).epsilon(2e-3));
  CHECK(r2.z[0](2) == Approx(1.480205e-02).epsilon(2e-3));
  CHECK(r2.z[4](0) == Approx(3.898902e-02).epsilon(2e-3));
  CHECK(r2.stats.steps < 2000);
}

TEST_CASE("cvode_bdf: failures throw with the CVODE flag name", "[cvode]") {
  const Eigen::VectorXd z0 = Eigen::VectorXd::Constant(2, 1.0);
  const auto grid = sim::output_grid(0.0, 2.0, 5);
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // NaN from the start: CVODE's first call of f fails.
  const sim::OdeRhs always_nan = [nan](double, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
    dz = Eigen::VectorXd::Constant(z.size(), nan);
  };
  try {
    sim::cvode_bdf(always_nan, 0.0, z0, grid);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    INFO(e.what());
    CHECK(contains(e.what(), "CV_FIRST_RHSFUNC_ERR"));
    CHECK(contains(e.what(), "t = 0"));
  }

  // NaN after t = 1: the retries with smaller steps creep up to t = 1, then give up.
  const sim::OdeRhs nan_later = [nan](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
    dz = -z;
    if (t > 1.0) dz(1) = nan;
  };
  try {
    sim::cvode_bdf(nan_later, 0.0, z0, grid);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(contains(what, "CV_RHSFUNC_FAIL"));
    CHECK(contains(what, "not finite"));
    const auto at = what.find("t = ");
    REQUIRE(at != std::string::npos);
    const double t_fail = std::stod(what.substr(at + 4));
    CHECK(t_fail == Approx(1.0).margin(0.1));
    WARN("f NaN after t = 1: " << what);
  }

  // The step limit.
  sim::RkOptions few;
  few.max_steps = 5;
  try {
    sim::cvode_bdf([](double, const Eigen::VectorXd& z, Eigen::VectorXd& dz) { dz = -z; }, 0.0, z0, grid, few);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    INFO(e.what());
    CHECK(contains(e.what(), "CV_TOO_MUCH_WORK"));
  }

  // An exception thrown by f (or the Jacobian) is rethrown unchanged after CVODE returns.
  struct Custom : std::logic_error {
    using std::logic_error::logic_error;
  };
  const sim::OdeRhs throws = [](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
    if (t > 0.5) throw Custom("f failed");
    dz = -z;
  };
  CHECK_THROWS_AS(sim::cvode_bdf(throws, 0.0, z0, grid), Custom);
  const sim::OdeJacobian bad_jac = [](double, const Eigen::VectorXd&, Eigen::MatrixXd& J) { J.resize(3, 3); };
  CHECK_THROWS_WITH(sim::cvode_bdf([](double, const Eigen::VectorXd& z, Eigen::VectorXd& dz) { dz = -z; }, 0.0, z0,
                                   grid, {}, &bad_jac),
                    Catch::Contains("wrong size"));

  // Invalid arguments.
  CHECK_THROWS_AS(sim::cvode_bdf(always_nan, 0.0, z0, {1.0, 0.5}), std::invalid_argument);
  CHECK_THROWS_AS(sim::cvode_bdf(always_nan, 0.0, z0, {-1.0}), std::invalid_argument);
  sim::RkOptions bad;
  bad.rtol = 0.0;
  CHECK_THROWS_AS(sim::cvode_bdf(always_nan, 0.0, z0, grid, bad), std::invalid_argument);

  // Still usable after all those failures (no state is left behind).
  const auto s =
      sim::cvode_bdf([](double, const Eigen::VectorXd& z, Eigen::VectorXd& dz) { dz = -z; }, 0.0, z0, grid, tight());
  REQUIRE(s.t.size() == grid.size());
  CHECK(std::abs(s.z.back()(0) - std::exp(-2.0)) < 1e-7);
}
