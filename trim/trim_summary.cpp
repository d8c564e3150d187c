#include "trim/trim_summary.h"

#include "core/units.h"
#include "core/input_units.h"
#include "core/layout.h"
#include "core/rotation.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace rotorad::trim {

namespace {

using units::kDegPerRad;
using units::kPi;

}  // namespace

namespace {

// The trim's reported quantities from the model inputs state(psi) over one revolution, in T:
// double for the summary, SeedScalar for their tangents (reported_output_tangents).
template <typename T>
struct Reported {
  T ct{0.0}, torque{0.0}, tail_torque{0.0}, tail_thrust{0.0}, mu{0.0};
  bool tail_ok = true;
  std::vector<T> stick_percent;         // the mixer's inputs, in its order
  Vec3<T> theta;                        // Euler angles at psi = 0, rad
  T speed{0.0}, alpha{0.0}, beta{0.0};  // air data of the reference point, rad
  std::optional<Vec3<T>> inflow;
  T main_thrust{0.0}, main_power{0.0}, tail_power{0.0}, total_power{0.0};
};

template <typename T, class State>
Reported<T> reported(const HarmonicBalance& hb, const State& state) {
  using std::asin;
  using std::sqrt;
  const Model& model = hb.model();
  const Layout& L = model.layout();
  const auto& P = model.parameters();
  Reported<T> q;
  const int M = hb.azimuth_points();
  VectorX<T> E(L.size_e()), Y(L.size_y());
  for (int m = 0; m < M; ++m) {
    const VectorX<T> X = state(2.0 * kPi * m / M);
    RotorSummary<T> rs;
    evaluate<T>(model, HarmonicBalance::representation(), X, E, Y, &rs);
    q.ct += rs.thrust_coefficient / M;
    q.torque += rs.shaft_torque / M;
    q.tail_torque += rs.tail_rotor_torque / M;
    q.tail_thrust += rs.tail_rotor_thrust / M;
    q.mu += rs.advance_ratio / M;
    q.tail_ok = q.tail_ok && rs.tail_rotor_converged && std::isfinite(value_of(rs.tail_rotor_thrust));
  }
  const VectorX<T> X0 = state(0.0);
  const MixerParameters& mx = P.mixer;
  if (!mx.empty()) {
    // the mixer is affine: the values as mixer_percent gives them, the derivatives through the
    // inverse gain
    Eigen::VectorXd c(mx.controls.size());
    VectorX<T> dc(mx.controls.size());
    for (size_t k = 0; k < mx.controls.size(); ++k) {
      const T& ck = X0(input_index(L, mx.controls[k]));
      c(k) = value_of(ck);
      dc(k) = ck - c(k);
    }
    const Eigen::VectorXd percent = mixer_percent(mx, c);
    const Eigen::MatrixXd per_control = 100.0 * mx.travel.cwiseInverse().asDiagonal() * mx.gain.inverse();
    for (size_t i = 0; i < mx.inputs.size(); ++i) {
      T d(0.0 * dc(0));
      for (Eigen::Index k = 0; k < dc.size(); ++k) d += per_control(static_cast<Eigen::Index>(i), k) * dc(k);
      q.stick_percent.push_back(T(percent(static_cast<Eigen::Index>(i)) + d));
    }
  }
  q.theta = X0.template segment<3>(L.f());
  // air-relative velocity in body axes: angle of attack and side slip of the reference point
  const Mat3<T> C_IF = rotation_about(Axis::kZ, q.theta(2)) * rotation_about(Axis::kY, q.theta(1)) *
                       rotation_about(Axis::kX, q.theta(0));
  const Vec3<T> v_I = X0.template segment<3>(L.fd() + kRmx) - X0.template segment<3>(L.u() + kGustX);
  const Vec3<T> v_F = C_IF.transpose() * v_I;
  q.speed = sqrt(v_F.squaredNorm());
  if (value_of(q.speed) > 0.0) {
    q.alpha = atan2_t(v_F(2), v_F(0));
    q.beta = asin(T(v_F(1) / q.speed));
  }
  if (L.nx == 3) q.inflow = Vec3<T>(X0(L.x()), X0(L.x() + 1), X0(L.x() + 2));
  const auto& rotor = P.rotor;
  const double omega_r = rotor.omega * rotor.radius;
  q.main_thrust =
      q.ct * model.seeded_value<T>(ModelSeed::kAirDensity) * kPi * rotor.radius * rotor.radius * omega_r * omega_r;
  q.main_power = q.torque * rotor.omega;
  q.tail_power = model.has_tail_rotor() ? T(q.tail_torque * P.tail_rotor.rotor.omega) : T(0.0 * q.tail_torque);
  q.total_power = q.main_power + q.tail_power;
  return q;
}

// The reported outputs in one order, by name (reported_outputs, reported_output_tangents).
template <typename T>
std::vector<std::pair<std::string, T>> output_list(const Model& model, const Reported<T>& q) {
  std::vector<std::pair<std::string, T>> out;
  const MixerParameters& mx = model.parameters().mixer;
  for (size_t i = 0; i < q.stick_percent.size(); ++i) out.emplace_back(mx.inputs[i] + "_percent", q.stick_percent[i]);
  out.emplace_back("roll_deg", T(q.theta(0) * kDegPerRad));
  out.emplace_back("pitch_deg", T(q.theta(1) * kDegPerRad));
  out.emplace_back("yaw_deg", T(q.theta(2) * kDegPerRad));
  out.emplace_back("angle_of_attack_deg", T(q.alpha * kDegPerRad));
  out.emplace_back("sideslip_deg", T(q.beta * kDegPerRad));
  out.emplace_back("main_rotor_thrust", q.main_thrust);
  out.emplace_back("main_rotor_power", q.main_power);
  out.emplace_back("tail_rotor_thrust", q.tail_thrust);
  out.emplace_back("tail_rotor_power", q.tail_power);
  out.emplace_back("total_power", q.total_power);
  out.emplace_back("thrust_coefficient", q.ct);
  if (q.inflow) {
    out.emplace_back("lambda_0", (*q.inflow)(0));
    out.emplace_back("lambda_1s", (*q.inflow)(1));
    out.emplace_back("lambda_1c", (*q.inflow)(2));
  }
  return out;
}

// with_residual: evaluate F(V) for the convergence verdict and the residual norms
TrimSummary summary_of(const HarmonicBalance& hb, const TrimResult& r, double tolerance, bool with_residual) {
  TrimSummary s;
  const Model& model = hb.model();
  const Layout& L = model.layout();
  const auto& P = model.parameters();
  s.message = r.message;
  if (r.V.size() != hb.unknowns()) return s;

  // one revolution of the trimmed state: thrust, torque, power, tail rotor
  const Reported<double> q = reported<double>(hb, [&](double psi) { return hb.state_at(r.V, psi); });
  const bool tail_ok = q.tail_ok;
  Eigen::VectorXd F;
  if (with_residual) hb.residual<double>(r.V, F);
  s.tail_rotor_converged = tail_ok;
  s.residual_finite = with_residual && F.allFinite();
  if (with_residual) s.residual_norms = group_residual_norms(hb, F);
  if (!tail_ok) s.message = "the tail-rotor solve did not converge at some azimuth";

  const auto& names = hb.unknown_names();
  for (int i = 0; i < hb.unknowns(); ++i) {
    const int xi = hb.unknown_x_index(i);
    if (xi >= L.theta())
      s.controls.push_back({names[i], r.V(i), input_quantity(L, xi) == InputQuantity::kAngle});
    else if (xi < 0)
      s.harmonics.emplace_back(names[i], r.V(i));
  }
  const MixerParameters& mx = P.mixer;
  for (size_t k = 0; k < q.stick_percent.size(); ++k) {
    const double percent = q.stick_percent[k];
    s.pilot_controls.push_back({mx.inputs[k], percent, percent / 100.0 * mx.travel(static_cast<Eigen::Index>(k)),
                                mx.travel(static_cast<Eigen::Index>(k)), percent >= -1e-6 && percent <= 100.0 + 1e-6});
  }
  const Eigen::VectorXd X0 = hb.state_at(r.V, 0.0);
  for (int xi : hb.scheduled_inputs()) {
    const int k = xi - (L.u() + kTailSurface0);
    s.scheduled_incidence_deg.emplace_back(P.tail_surfaces[k].name,
                                           (P.tail_surfaces[k].incidence + X0(xi)) * kDegPerRad);
  }
  s.attitude = {q.theta(0) * kDegPerRad, q.theta(1) * kDegPerRad, q.theta(2) * kDegPerRad};
  s.air_data = {q.speed, q.alpha * kDegPerRad, q.beta * kDegPerRad, q.mu};
  if (q.inflow) s.inflow = TrimInflow{(*q.inflow)(0), (*q.inflow)(1), (*q.inflow)(2)};
  TrimPower& p = s.power;
  p.thrust_coefficient = q.ct;
  p.main_rotor_thrust = q.main_thrust;
  p.main_rotor_torque = q.torque;
  p.main_rotor = q.main_power;
  p.tail_rotor_thrust = q.tail_thrust;
  p.tail_rotor_torque = q.tail_torque;
  p.tail_rotor = q.tail_power;
  p.total = q.total_power;
  for (int i = 0; i < F.size(); ++i)
    if (!(std::abs(F(i)) <= tolerance)) s.unsatisfied_equations.push_back(hb.equation_names()[i]);
  const auto not_finite = [&](const std::string& name, double v) {
    if (std::isfinite(v) || !s.numbers_finite) return;
    s.numbers_finite = false;
    s.message = "the trim's " + name + " is not finite";
  };
  for (const auto& c : s.controls) not_finite(c.name, c.value);
  for (const auto& [name, v] : s.harmonics) not_finite(name, v);
  for (const auto& stick : s.pilot_controls) not_finite(stick.name + " stick position", stick.percent);
  for (const auto& [name, v] : s.scheduled_incidence_deg) not_finite(name + " incidence", v);
  // the reported outputs (attitude, flow angles, thrusts, powers, C_T, inflow), from the same revolution
  for (const auto& [name, v] : output_list(model, q)) not_finite(name, v);
  not_finite("airspeed", s.air_data.airspeed);
  not_finite("advance ratio", s.air_data.advance_ratio);
  not_finite("main-rotor torque", p.main_rotor_torque);
  not_finite("tail-rotor torque", p.tail_rotor_torque);
  return s;
}

}  // namespace

std::vector<std::pair<std::string, double>> reported_outputs(const HarmonicBalance& hb, const Eigen::VectorXd& V) {
  if (V.size() != hb.unknowns()) throw std::invalid_argument("reported_outputs: V does not fit the trim's unknowns");
  return output_list(hb.model(), reported<double>(hb, [&](double psi) { return hb.state_at(V, psi); }));
}

Eigen::MatrixXd reported_output_tangents(const HarmonicBalance& hb, const Eigen::VectorXd& V, const Eigen::MatrixXd& dV,
                                         std::vector<std::string>* names) {
  using S = SeedScalar;
  const Eigen::Index nt = dV.cols();
  if (V.size() != hb.unknowns() || dV.rows() != hb.unknowns())
    throw std::invalid_argument("reported_output_tangents: V or dV does not fit the trim's unknowns");
  if (nt > kSeedDirections) throw std::invalid_argument("reported_output_tangents: more tangents than kSeedDirections");
  // X(psi) with its derivatives along the tangents (state_tangents_at, kTangentDirections at a time)
  const auto state = [&](double psi) {
    const Eigen::VectorXd X = hb.state_at(V, psi);
    Eigen::MatrixXd dX(X.size(), nt);
    for (Eigen::Index first = 0; first < nt; first += kTangentDirections) {
      const Eigen::Index count = std::min<Eigen::Index>(kTangentDirections, nt - first);
      dX.middleCols(first, count) = hb.state_tangents_at(V, dV.middleCols(first, count), psi);
    }
    VectorX<S> x(X.size());
    for (Eigen::Index i = 0; i < X.size(); ++i) {
      x(i) = S(X(i));
      x(i).derivatives().setZero();
      x(i).derivatives().head(nt) = dX.row(i).transpose();
    }
    return x;
  };
  const auto list = output_list(hb.model(), reported<S>(hb, state));
  Eigen::MatrixXd d(static_cast<Eigen::Index>(list.size()), nt);
  if (names) names->clear();
  for (size_t i = 0; i < list.size(); ++i) {
    d.row(static_cast<Eigen::Index>(i)) = list[i].second.derivatives().head(nt).transpose();
    if (names) names->push_back(list[i].first);
  }
  return d;
}

TrimSummary summarize(const HarmonicBalance& hb, const TrimResult& r, double tolerance) {
  return summary_of(hb, r, tolerance, true);
}

}  // namespace rotorad::trim
