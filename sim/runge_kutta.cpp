// The explicit Runge-Kutta pairs and the piecewise integration (sim/runge_kutta.h).
#include "sim/runge_kutta.h"
#include "core/case_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rotorad::sim {

namespace {

// Dormand & Prince, "A family of embedded Runge-Kutta formulae", J. Comput. Appl. Math. 6 (1980)
// 19-26, as tabulated in Hairer, Norsett & Wanner, Solving Ordinary Differential Equations I
// (2nd ed., 1993), Table II.5.2 (DOPRI5), and coded in Hairer's dopri5.f: nodes c, stages a,
// 5th-order weights b (= the last stage row: FSAL), error weights e = b - b_hat (b_hat the 4th-
// order weights 5179/57600, 0, 7571/16695, 393/640, -92097/339200, 187/2100, 1/40), and the
// dense-output coefficients d of Shampine (Math. Comp. 46 (1986) 135-150) as in dopri5.f's
// contd5 (checked against independent codings of the same tableau).
namespace dp {
constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
constexpr double a21 = 1.0 / 5.0;
constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0, a54 = -212.0 / 729.0;
constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0, a64 = 49.0 / 176.0,
                 a65 = -5103.0 / 18656.0;
constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0, b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0, e5 = -17253.0 / 339200.0,
                 e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
}  // namespace dp

double rms_scaled(const Eigen::VectorXd& e, const Eigen::VectorXd& sc) {
  if (e.size() == 0) return 0.0;
  return std::sqrt((e.array() / sc.array()).square().mean());
}

// Hairer's hinit (dopri5.f): a first step from the sizes of y, f and an estimate of f'.
template <typename Rhs>
double initial_step(Rhs& rhs, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& f0, int order,
                    const RkOptions& opt, double max_step) {
  const Eigen::VectorXd sc = opt.atol + opt.rtol * y.array().abs();
  const double dn0 = rms_scaled(y, sc), dn1 = rms_scaled(f0, sc);
  double h0 = (dn0 < 1e-5 || dn1 < 1e-5) ? 1e-6 : 0.01 * dn0 / dn1;
  h0 = std::min(h0, max_step);
  const Eigen::VectorXd y1 = y + h0 * f0;
  Eigen::VectorXd f1(y.size());
  rhs(t + h0, y1, f1);
  const double dn2 = rms_scaled(f1 - f0, sc) / h0;
  const double dm = std::max(dn1, dn2);
  const double h1 = dm <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dm, 1.0 / order);
  return std::min({100.0 * h0, h1, max_step});
}

void check_outputs(double t0, const std::vector<double>& output_times, const RkOptions& opt) {
  if (!(opt.rtol > 0.0) || !(opt.atol >= 0.0)) throw std::invalid_argument("integrate: tolerances must be positive");
  for (size_t i = 0; i < output_times.size(); ++i)
    if (output_times[i] < t0 || (i > 0 && output_times[i] < output_times[i - 1]))
      throw std::invalid_argument("integrate: output times must increase from t0");
}

}  // namespace

OdeSolution integrate(const OdeRhs& f, double t0, const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                      const RkOptions& options) {
  return options.method == RkMethod::kVerner65 ? verner65(f, t0, z0, output_times, options)
                                               : dormand_prince(f, t0, z0, output_times, options);
}

std::vector<double> output_grid(double t0, double tf, int n) {
  if (n <= 1) return {tf};
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = t0 + (tf - t0) * i / (n - 1);
  t.back() = tf;
  return t;
}

OdeSolution dormand_prince(const OdeRhs& f, double t0, const Eigen::VectorXd& z0,
                           const std::vector<double>& output_times, const RkOptions& opt) {
  using namespace dp;
  OdeSolution sol;
  if (output_times.empty()) return sol;
  check_outputs(t0, output_times, opt);
  const double tf = output_times.back();
  const int n = static_cast<int>(z0.size());
  const double max_step = opt.max_step > 0.0 ? opt.max_step : std::abs(tf - t0);
  Eigen::VectorXd y = z0, y1(n), ytmp(n), k1(n), k2(n), k3(n), k4(n), k5(n), k6(n), k7(n), err(n), sc(n);
  Eigen::VectorXd r1(n), r2(n), r3(n), r4(n), r5(n);
  auto rhs = [&](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
    f(t, z, dz);
    ++sol.stats.rhs_evaluations;
  };
  size_t next_out = 0;
  auto emit = [&](double t, const Eigen::VectorXd& z) {
    sol.t.push_back(t);
    sol.z.push_back(z);
  };
  while (next_out < output_times.size() && output_times[next_out] <= t0) emit(output_times[next_out++], y);
  if (next_out == output_times.size() || tf == t0) return sol;

  double t = t0;
  rhs(t, y, k1);
  // initial step (Hairer's hinit)
  double h =
      opt.initial_step > 0.0 ? std::min(opt.initial_step, max_step) : initial_step(rhs, t, y, k1, 5, opt, max_step);
  // step-size control of dopri5.f (with Lund stabilization beta = 0.04)
  const double safe = 0.9, fac1 = 0.2, fac2 = 10.0, beta = 0.04, expo1 = 0.2 - beta * 0.75;
  double facold = 1e-4;
  bool reject = false;
  while (true) {
    if (sol.stats.steps + sol.stats.rejected >= opt.max_steps)
      throw OperationFailed("dormand_prince: more than max_steps steps at t = " + std::to_string(t));
    if (h < 1e-14 * std::max(1.0, std::abs(t)))
      throw OperationFailed("dormand_prince: step size underflow at t = " + std::to_string(t));
    bool last = false;
    if (t + 1.01 * h >= tf) h = tf - t, last = true;
    ytmp = y + h * a21 * k1;
    rhs(t + c2 * h, ytmp, k2);
    ytmp = y + h * (a31 * k1 + a32 * k2);
    rhs(t + c3 * h, ytmp, k3);
    ytmp = y + h * (a41 * k1 + a42 * k2 + a43 * k3);
    rhs(t + c4 * h, ytmp, k4);
    ytmp = y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
    rhs(t + c5 * h, ytmp, k5);
    ytmp = y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
    const double tph = last ? tf : t + h;
    rhs(tph, ytmp, k6);
    y1 = y + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    rhs(tph, y1, k7);
    err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    sc = opt.atol + opt.rtol * y.array().abs().max(y1.array().abs());
    const double e = rms_scaled(err, sc);
    if (!std::isfinite(e)) {
      if (!y1.allFinite() && h < 1e-10 * std::max(1.0, std::abs(t)))
        throw OperationFailed("dormand_prince: the solution is not finite at t = " + std::to_string(t));
      h *= 0.1;
      reject = true;
      ++sol.stats.rejected;
      continue;
    }
    const double fac11 = std::pow(e, expo1);
    if (e <= 1.0) {
      ++sol.stats.steps;
      // dense output on [t, t + h]
      r1 = y;
      r2 = y1 - y;
      r3 = h * k1 - r2;
      r4 = r2 - h * k7 - r3;
      r5 = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
      while (next_out < output_times.size() && (output_times[next_out] <= tph || last)) {
        const double th = (output_times[next_out] - t) / h, th1 = 1.0 - th;
        emit(output_times[next_out++], r1 + th * (r2 + th1 * (r3 + th * (r4 + th1 * r5))));
      }
      y.swap(y1);
      k1.swap(k7);  // FSAL
      t = tph;
      if (last || next_out == output_times.size()) break;
      double fac = fac11 / std::pow(facold, beta);  // facold: the previous accepted step's error
      fac = std::max(1.0 / fac2, std::min(1.0 / fac1, fac / safe));
      facold = std::max(e, 1e-4);
      double hnew = std::min(h / fac, max_step);
      if (reject) hnew = std::min(hnew, h);
      reject = false;
      h = hnew;
    } else {
      h /= std::min(1.0 / fac1, fac11 / safe);
      reject = true;
      ++sol.stats.rejected;
    }
  }
  return sol;
}

// Verner's 6(5) pair of DVERK (T. E. Hull, W. H. Enright, K. R. Jackson, "User's guide for DVERK
// - a subroutine for solving non-stiff ODE's", TR 100, Dept. of Computer Science, University of
// Toronto, 1976; J. H. Verner, SIAM J. Numer. Anal. 15 (1978) 772-790): 8 stages, the 6th-order
// result is propagated (local extrapolation), the difference to the 5th-order result (weights
// 13/160, 0, 2375/5984, 5/16, 12/85, 3/44, 0, 0) estimates the error. The row sums, the
// quadrature conditions (6th order: sum b c^k = 1/(k+1), k <= 5; 5th order k <= 4) and
// sum b a c^k were checked in exact rational arithmetic; the order test in
// tests/test_simulation.cpp checks the convergence rate.
namespace vr {
constexpr double c2 = 1.0 / 6.0, c3 = 4.0 / 15.0, c4 = 2.0 / 3.0, c5 = 5.0 / 6.0, c7 = 1.0 / 15.0;
constexpr double a21 = 1.0 / 6.0;
constexpr double a31 = 4.0 / 75.0, a32 = 16.0 / 75.0;
constexpr double a41 = 5.0 / 6.0, a42 = -8.0 / 3.0, a43 = 5.0 / 2.0;
constexpr double a51 = -165.0 / 64.0, a52 = 55.0 / 6.0, a53 = -425.0 / 64.0, a54 = 85.0 / 96.0;
constexpr double a61 = 12.0 / 5.0, a62 = -8.0, a63 = 4015.0 / 612.0, a64 = -11.0 / 36.0, a65 = 88.0 / 255.0;
constexpr double a71 = -8263.0 / 15000.0, a72 = 124.0 / 75.0, a73 = -643.0 / 680.0, a74 = -81.0 / 250.0,
                 a75 = 2484.0 / 10625.0;
constexpr double a81 = 3501.0 / 1720.0, a82 = -300.0 / 43.0, a83 = 297275.0 / 52632.0, a84 = -319.0 / 2322.0,
                 a85 = 24068.0 / 84065.0, a87 = 3850.0 / 26703.0;
constexpr double b1 = 3.0 / 40.0, b3 = 875.0 / 2244.0, b4 = 23.0 / 72.0, b5 = 264.0 / 1955.0, b7 = 125.0 / 11592.0,
                 b8 = 43.0 / 616.0;
// e = b(6th) - b(5th)
constexpr double e1 = -1.0 / 160.0, e3 = -125.0 / 17952.0, e4 = 1.0 / 144.0, e5 = -12.0 / 1955.0, e6 = -3.0 / 44.0,
                 e7 = 125.0 / 11592.0, e8 = 43.0 / 616.0;
}  // namespace vr

OdeSolution verner65(const OdeRhs& f, double t0, const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                     const RkOptions& opt) {
  using namespace vr;
  OdeSolution sol;
  if (output_times.empty()) return sol;
  check_outputs(t0, output_times, opt);
  const double tf = output_times.back();
  const int n = static_cast<int>(z0.size());
  const double max_step = opt.max_step > 0.0 ? opt.max_step : std::abs(tf - t0);
  Eigen::VectorXd y = z0, y1(n), ytmp(n), k1(n), k2(n), k3(n), k4(n), k5(n), k6(n), k7(n), k8(n), err(n), sc(n);
  auto rhs = [&](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
    f(t, z, dz);
    ++sol.stats.rhs_evaluations;
  };
  size_t next_out = 0;
  while (next_out < output_times.size() && output_times[next_out] <= t0) {
    sol.t.push_back(output_times[next_out++]);
    sol.z.push_back(y);
  }
  if (next_out == output_times.size()) return sol;
  double t = t0;
  rhs(t, y, k1);
  double h =
      opt.initial_step > 0.0 ? std::min(opt.initial_step, max_step) : initial_step(rhs, t, y, k1, 6, opt, max_step);
  const double safe = 0.9, fac1 = 0.2, fac2 = 6.0, expo = 1.0 / 6.0;
  bool reject = false;
  while (true) {
    if (sol.stats.steps + sol.stats.rejected >= opt.max_steps)
      throw OperationFailed("verner65: more than max_steps steps at t = " + std::to_string(t));
    if (h < 1e-14 * std::max(1.0, std::abs(t)))
      throw OperationFailed("verner65: step size underflow at t = " + std::to_string(t));
    // steps end on the output times (as the seed calls DVERK from output to output)
    const double tout = output_times[next_out];
    const double h_proposed = h;
    bool hits = false;
    if (t + 1.01 * h >= tout) h = tout - t, hits = true;
    ytmp = y + h * a21 * k1;
    rhs(t + c2 * h, ytmp, k2);
    ytmp = y + h * (a31 * k1 + a32 * k2);
    rhs(t + c3 * h, ytmp, k3);
    ytmp = y + h * (a41 * k1 + a42 * k2 + a43 * k3);
    rhs(t + c4 * h, ytmp, k4);
    ytmp = y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
    rhs(t + c5 * h, ytmp, k5);
    ytmp = y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
    const double tph = hits ? tout : t + h;
    rhs(tph, ytmp, k6);
    ytmp = y + h * (a71 * k1 + a72 * k2 + a73 * k3 + a74 * k4 + a75 * k5);
    rhs(t + c7 * h, ytmp, k7);
    ytmp = y + h * (a81 * k1 + a82 * k2 + a83 * k3 + a84 * k4 + a85 * k5 + a87 * k7);
    rhs(tph, ytmp, k8);
    y1 = y + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b7 * k7 + b8 * k8);
    err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7 + e8 * k8);
    sc = opt.atol + opt.rtol * y.array().abs().max(y1.array().abs());
    const double e = rms_scaled(err, sc);
    if (!std::isfinite(e)) {
      if (h < 1e-10 * std::max(1.0, std::abs(t)))
        throw OperationFailed("verner65: the solution is not finite at t = " + std::to_string(t));
      h *= 0.1;
      reject = true;
      ++sol.stats.rejected;
      continue;
    }
    const double fac11 = std::pow(e, expo);
    if (e <= 1.0) {
      ++sol.stats.steps;
      y.swap(y1);
      t = tph;
      if (hits) {
        sol.t.push_back(tout);
        sol.z.push_back(y);
        ++next_out;
        while (next_out < output_times.size() && output_times[next_out] <= t) {
          sol.t.push_back(output_times[next_out++]);
          sol.z.push_back(y);
        }
        if (next_out == output_times.size()) break;
      }
      rhs(t, y, k1);
      const double fac = std::max(1.0 / fac2, std::min(1.0 / fac1, fac11 / safe));
      // a step shortened to reach an output does not shrink the next one
      double hnew = std::min(hits ? std::max(h / fac, h_proposed) : h / fac, max_step);
      if (reject) hnew = std::min(hnew, h);
      reject = false;
      h = hnew;
    } else {
      h /= std::min(1.0 / fac1, fac11 / safe);
      reject = true;
      ++sol.stats.rejected;
    }
  }
  return sol;
}
OdeSolution integrate_piecewise(const OdeIntegrator& integrator, const PiecewiseOdeRhs& f, double t0,
                                const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                                const std::vector<double>& breaks) {
  OdeSolution sol;
  if (output_times.empty()) return sol;
  const double tf = output_times.back();
  std::vector<double> ends;
  for (double b : breaks)
    if (b > t0 && b < tf && (ends.empty() || b > ends.back())) ends.push_back(b);
  ends.push_back(tf);
  double a = t0;
  Eigen::VectorXd z = z0;
  size_t next = 0;
  for (size_t k = 0; k < ends.size(); ++k) {
    const double b = ends[k];
    const bool at_break = k + 1 < ends.size();
    const double t_input_max = at_break ? std::nextafter(b, -INFINITY) : INFINITY;
    const OdeRhs fk = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
      f(t, std::min(t, t_input_max), x, dx);
    };
    // this segment's output times, then its end (to continue from)
    std::vector<double> outs;
    const size_t first = next;
    while (next < output_times.size() && output_times[next] <= b) outs.push_back(output_times[next++]);
    const bool end_is_output = !outs.empty() && outs.back() == b;
    if (!end_is_output) outs.push_back(b);
    OdeSolution s = integrator(fk, a, z, outs);
    if (s.z.size() != outs.size())
      throw std::runtime_error("integrate_piecewise: the integrator returned too few outputs");
    for (size_t i = 0; i < next - first; ++i) sol.t.push_back(s.t[i]), sol.z.push_back(s.z[i]);
    sol.stats.steps += s.stats.steps;
    sol.stats.rejected += s.stats.rejected;
    sol.stats.rhs_evaluations += s.stats.rhs_evaluations;
    z = s.z.back();
    a = b;
  }
  return sol;
}

}  // namespace rotorad::sim
