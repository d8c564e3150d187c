// Explicit Runge-Kutta pairs with error control for z' = f(t, z): Dormand-Prince 5(4) with
// Shampine's dense output (the default: the output grid does not limit its steps) and Verner's
// 6(5) pair of the seed's DVERK (steps end on the output times, as the seed calls DVERK from
// output to output), both with Hairer's step-size control; and integration in segments between
// the inputs' breaks (integrate_piecewise), for any integrator.
#pragma once

#include "core/enum_names.h"

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace rotorad::sim {

using OdeRhs = std::function<void(double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz)>;

enum class RkMethod {
  // Verner's 8-stage 6(5) pair as in DVERK (Hull, Enright & Jackson 1976, the seed's IMSL
  // routine): 6th-order solution, 5th-order error estimate, steps end on the output times.
  kVerner65,
  // Dormand-Prince 5(4) (FSAL, 6 evaluations per step) with a free 4th-order dense output.
  kDormandPrince54,
};

struct RkOptions {
  RkMethod method = RkMethod::kDormandPrince54;
  double rtol = 1e-3;
  double atol = 1e-3;
  double initial_step = 0.0;  // 0: Hairer's automatic initial step
  double max_step = 0.0;      // 0: unlimited (the output interval does not limit the step)
  long max_steps = 10000000;
};

struct RkStats {
  long steps = 0;     // accepted steps
  long rejected = 0;  // rejected steps
  long rhs_evaluations = 0;
};

struct OdeSolution {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> z;  // at each t
  RkStats stats;
};

// Integrates z' = f(t, z) from (t0, z0) and returns z at the given output times (increasing,
// the first may equal t0), interpolated by the dense output. Throws std::runtime_error when the
// step size underflows, the step limit is reached or the solution is not finite.
// The error test per step is the RMS over components of err_i / (atol + rtol max(|z_i|, |z_i,new|))
// <= 1, as in Hairer's codes.
OdeSolution integrate(const OdeRhs& f, double t0, const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                      const RkOptions& options = {});
OdeSolution dormand_prince(const OdeRhs& f, double t0, const Eigen::VectorXd& z0,
                           const std::vector<double>& output_times, const RkOptions& options = {});
OdeSolution verner65(const OdeRhs& f, double t0, const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                     const RkOptions& options = {});

// An ODE whose inputs are evaluated at their own time t_input: within a segment that ends at an
// input break b, t_input = min(t, b - ulp), so that no stage of the step ending on b sees the
// input after its jump.
using PiecewiseOdeRhs = std::function<void(double t, double t_input, const Eigen::VectorXd& z, Eigen::VectorXd& dz)>;
// One integrator run (integrate, cvode_bdf, ...) over a segment with its output times.
using OdeIntegrator = std::function<OdeSolution(const OdeRhs& f, double t0, const Eigen::VectorXd& z0,
                                                const std::vector<double>& output_times)>;

// Integrates from (t0, z0) to the last output time in segments between the input breaks inside
// (t0, tf), restarting the integrator at each break (inputs with steps and kinks: error control
// and dense output assume a smooth right-hand side within a step). Returns the state at the
// output times and the summed statistics.
OdeSolution integrate_piecewise(const OdeIntegrator& integrator, const PiecewiseOdeRhs& f, double t0,
                                const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                                const std::vector<double>& breaks);

// n equally spaced times from t0 to tf (n >= 2; n = 1 gives tf only).
std::vector<double> output_grid(double t0, double tf, int n);

}  // namespace rotorad::sim

namespace rotorad {

template <>
struct EnumNames<sim::RkMethod> {
  static constexpr const char* option = "integrator";
  static constexpr std::array<EnumName<sim::RkMethod>, 2> names{
      {{sim::RkMethod::kDormandPrince54, "dopri54"}, {sim::RkMethod::kVerner65, "verner65"}}};
  static constexpr std::array<EnumName<sim::RkMethod>, 1> aliases{{{sim::RkMethod::kVerner65, "dverk"}}};
};

}  // namespace rotorad
