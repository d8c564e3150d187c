#include "trim/trim_summary.h"

#include "core/input_units.h"
#include "core/layout.h"
#include "core/rotation.h"

#include <algorithm>
#include <cmath>

namespace rotorad::trim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

}  // namespace

std::vector<std::pair<std::string, double>> stick_percent(const HarmonicBalance& hb, const Eigen::VectorXd& V) {
  const MixerParameters& mx = hb.model().parameters().mixer;
  std::vector<std::pair<std::string, double>> out;
  if (mx.empty()) return out;
  const Eigen::VectorXd X = hb.state_at(V, 0.0);
  Eigen::VectorXd c(mx.controls.size());
  for (size_t k = 0; k < mx.controls.size(); ++k) c(k) = X(input_index(hb.model().layout(), mx.controls[k]));
  const Eigen::VectorXd p = mixer_percent(mx, c);
  for (size_t i = 0; i < mx.inputs.size(); ++i) out.emplace_back(mx.inputs[i], p(i));
  return out;
}

namespace {

// with_residual: evaluate F(V) for the convergence verdict and the residual norms
TrimSummary summary_of(const HarmonicBalance& hb, const TrimResult& r, double tolerance, bool with_residual) {
  TrimSummary s;
  const Model& model = hb.model();
  const Layout& L = model.layout();
  const auto& P = model.parameters();
  s.message = r.message;
  if (r.V.size() != hb.unknowns()) return s;

  // one revolution of the trimmed state: thrust, torque, power, tail rotor
  const int M = hb.azimuth_points();
  double ct = 0.0, torque = 0.0, tail_torque = 0.0, tail_thrust = 0.0, mu = 0.0;
  bool tail_ok = true;
  Eigen::VectorXd E(L.size_e()), Y(L.size_y());
  for (int m = 0; m < M; ++m) {
    const Eigen::VectorXd X = hb.state_at(r.V, 2.0 * kPi * m / M);
    RotorSummary<double> rs;
    evaluate<double>(model, HarmonicBalance::representation(), X, E, Y, &rs);
    ct += rs.thrust_coefficient / M;
    torque += rs.shaft_torque / M;
    tail_torque += rs.tail_rotor_torque / M;
    tail_thrust += rs.tail_rotor_thrust / M;
    mu += rs.advance_ratio / M;
    tail_ok = tail_ok && rs.tail_rotor_converged && std::isfinite(rs.tail_rotor_thrust);
  }
  Eigen::VectorXd F;
  if (with_residual) hb.residual<double>(r.V, F);
  s.tail_rotor_converged = tail_ok;
  s.residual_finite = with_residual && F.allFinite();
  s.converged = with_residual && r.converged && tail_ok && s.residual_finite && F.cwiseAbs().maxCoeff() <= tolerance;
  if (with_residual) s.residual_norms = group_residual_norms(hb, F);
  if (!tail_ok) s.message = "the tail-rotor solve did not converge at some azimuth";

  const auto& names = hb.unknown_names();
  for (int i = 0; i < hb.unknowns(); ++i) {
    const int xi = hb.unknown_x_index(i);
    if (xi >= L.theta()) s.controls.push_back({names[i], r.V(i), input_quantity(L, xi) == InputQuantity::kAngle});
    else if (xi < 0) s.harmonics.emplace_back(names[i], r.V(i));
  }
  const MixerParameters& mx = P.mixer;
  if (!mx.empty()) {
    const auto percent = stick_percent(hb, r.V);
    for (size_t k = 0; k < percent.size(); ++k)
      s.pilot_controls.push_back({percent[k].first, percent[k].second, percent[k].second / 100.0 * mx.travel(k),
                                  mx.travel(k), percent[k].second >= -1e-6 && percent[k].second <= 100.0 + 1e-6});
  }
  const Eigen::VectorXd X0 = hb.state_at(r.V, 0.0);
  for (int xi : hb.scheduled_inputs()) {
    const int k = xi - (L.u() + kTailSurface0);
    s.scheduled_incidence_deg.emplace_back(P.tail_surfaces[k].name, (P.tail_surfaces[k].incidence + X0(xi)) * kDeg);
  }
  const Eigen::Vector3d theta = X0.segment<3>(L.f());
  s.attitude = {theta(0) * kDeg, theta(1) * kDeg, theta(2) * kDeg};
  // air-relative velocity in body axes: angle of attack and side slip of the reference point
  const Eigen::Matrix3d C_IF = rotation_about(Axis::kZ, theta(2)) * rotation_about(Axis::kY, theta(1)) *
                               rotation_about(Axis::kX, theta(0));
  const Eigen::Vector3d v_I = X0.segment<3>(L.fd() + kRmx) - X0.segment<3>(L.u() + kGustX);
  const Eigen::Vector3d v_F = C_IF.transpose() * v_I;
  const double speed = v_F.norm();
  s.air_data = {speed, speed > 0.0 ? std::atan2(v_F(2), v_F(0)) * kDeg : 0.0,
                speed > 0.0 ? std::asin(v_F(1) / speed) * kDeg : 0.0, mu};
  if (L.nx == 3) s.inflow = TrimInflow{X0(L.x()), X0(L.x() + 1), X0(L.x() + 2)};
  const auto& rotor = P.rotor;
  const double omega_r = rotor.omega * rotor.radius;
  TrimPower& p = s.power;
  p.thrust_coefficient = ct;
  p.main_rotor_thrust = ct * P.environment.air_density * kPi * rotor.radius * rotor.radius * omega_r * omega_r;
  p.main_rotor_torque = torque;
  p.main_rotor = torque * rotor.omega;
  p.tail_rotor_thrust = tail_thrust;
  p.tail_rotor_torque = tail_torque;
  p.tail_rotor = model.has_tail_rotor() ? tail_torque * P.tail_rotor.rotor.omega : 0.0;
  p.total = p.main_rotor + p.tail_rotor;
  if (!s.converged)
    for (int i = 0; i < F.size(); ++i)
      if (!(std::abs(F(i)) <= tolerance)) s.unsatisfied_equations.push_back(hb.equation_names()[i]);
  return s;
}

}  // namespace

TrimSummary summarize(const HarmonicBalance& hb, const TrimResult& r, double tolerance) {
  return summary_of(hb, r, tolerance, true);
}

TrimSummary summarize_outputs(const HarmonicBalance& hb, const TrimResult& r) {
  return summary_of(hb, r, 0.0, false);
}

}  // namespace rotorad::trim
