#include "analysis/periodic.h"

#include "core/work_bounds.h"

#include "core/case_error.h"
#include "linear/trim_linearization.h"

#include <chrono>
#include <cmath>
#include <memory>

namespace rotorad::analysis {

void PeriodicOptions::validate() const {
  trim.validate();
  if (harmonics < 0 || harmonics > kMaxHarmonics)
    throw OptionError("harmonics", "must be within 0.." + std::to_string(kMaxHarmonics));
  if (points < 0 || points > kMaxAzimuthPoints)
    throw OptionError("points",
                      "must be within 1.." + std::to_string(kMaxAzimuthPoints) + " (or 0: the case's azimuth_points)");
  if (floquet_steps != 0 && (floquet_steps < 2 || floquet_steps % 2 != 0 || floquet_steps > kMaxFloquetSteps))
    throw OptionError("floquet_steps",
                      "must be even, within 2.." + std::to_string(kMaxFloquetSteps) + " (or 0: adaptive)");
  if (!(floquet_tolerance > 0.0) || !std::isfinite(floquet_tolerance))
    throw OptionError("floquet_tolerance", "must be a finite number > 0");
}

PeriodicModel periodic_model(const Case& c, const Model& model, const PeriodicOptions& o) {
  const auto& P = c.helicopter;
  o.validate();
  const int points = o.points > 0 ? o.points : c.linearization.azimuth_points;
  if (points < 2 * o.harmonics + 1)
    throw OptionError("points", std::to_string(points) + " azimuths cannot resolve " + std::to_string(o.harmonics) +
                                    " harmonics (at least 2 N + 1 = " + std::to_string(2 * o.harmonics + 1) +
                                    " are needed)");
  const double step = c.linearization.perturbation;
  std::unique_ptr<linear::Linearizer> lin;
  try {
    lin = std::make_unique<linear::Linearizer>(model, c.linearization.selection, o.frame);
  } catch (const InvalidInput& e) {
    throw CaseError(c.source, "linearization", e.what());
  }

  PeriodicModel r;
  r.options = o;
  r.trim = trim(c, model, o.trim);
  require_converged(r.trim, c.source, "no periodic model");
  const trim::HarmonicBalance& hb = *r.trim.balance;
  const Eigen::VectorXd& V = r.trim.result.V;
  const auto t0 = std::chrono::steady_clock::now();
  r.points = points;
  r.rotor_speed = P.rotor.omega;
  r.period_azimuth = linear::fundamental_period(o.frame, model.layout().nb);
  r.time_unit = P.units == UnitSystem::kNondimensional ? "1/Omega" : "s";
  try {
    r.harmonics = periodic::harmonic_model(*lin, hb, V, o.harmonics, points, o.derivatives, step, o.method);
  } catch (const linear::SingularMassMatrix& e) {
    throw CaseError(c.source, "linearization", e.what());
  }
  // the reconstruction checked at an azimuth between the quadrature nodes
  r.check_azimuth = 0.3 * r.period_azimuth;
  r.reconstruction_error = periodic::reconstruction_error(
      r.harmonics, linear::linearize_trim(*lin, hb, V, r.check_azimuth, o.derivatives, step));
  if (o.floquet) {
    periodic::MonodromyOptions mo;
    mo.steps = o.floquet_steps;
    mo.tolerance = o.floquet_tolerance;
    r.floquet_lobatto_points = mo.points;
    r.floquet = periodic::floquet(*lin, hb, V, r.harmonics.constant(), mo, o.derivatives, step);
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace rotorad::analysis
