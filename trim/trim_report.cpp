#include "trim/trim_report.h"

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

nlohmann::json trim_report(const HarmonicBalance& hb, const TrimResult& r, double tolerance) {
  nlohmann::json j;
  const Model& model = hb.model();
  const Layout& L = model.layout();
  const auto& P = model.parameters();
  j["converged"] = false;
  j["residual_norm"] = r.residual_norm;
  j["iterations"] = r.iterations;
  j["model_evaluations"] = r.model_evaluations;
  j["residual_evaluations"] = r.residual_evaluations;
  j["jacobian_evaluations"] = r.jacobian_evaluations;
  j["message"] = r.message;
  if (r.V.size() != hb.unknowns()) return j;

  // one revolution of the trimmed state: thrust, torque, power, tail rotor
  const int M = hb.azimuth_points();
  double ct = 0.0, torque = 0.0, tail_torque = 0.0, tail_thrust = 0.0, mu = 0.0;
  bool tail_ok = true;
  Eigen::VectorXd E(L.size_e()), Y(L.size_y());
  for (int m = 0; m < M; ++m) {
    const Eigen::VectorXd X = hb.state_at(r.V, 2.0 * kPi * m / M);
    RotorSummary<double> s;
    evaluate<double>(model, HarmonicBalance::representation(), X, E, Y, &s);
    ct += s.thrust_coefficient / M;
    torque += s.shaft_torque / M;
    tail_torque += s.tail_rotor_torque / M;
    tail_thrust += s.tail_rotor_thrust / M;
    mu += s.advance_ratio / M;
    tail_ok = tail_ok && s.tail_rotor_converged && std::isfinite(s.tail_rotor_thrust);
  }
  Eigen::VectorXd F;
  hb.residual<double>(r.V, F);
  const bool converged = r.converged && tail_ok && F.allFinite() && F.cwiseAbs().maxCoeff() <= tolerance;
  j["converged"] = converged;
  nlohmann::json groups = nlohmann::json::object();
  for (const auto& [name, value] : group_residual_norms(hb, F)) groups[name] = value;
  j["residual_norms"] = groups;
  if (!tail_ok) j["message"] = "the tail-rotor solve did not converge at some azimuth";

  const auto& names = hb.unknown_names();
  j["controls"] = nlohmann::json::array();
  j["harmonics"] = nlohmann::json::object();
  for (int i = 0; i < hb.unknowns(); ++i) {
    const int xi = hb.unknown_x_index(i);
    if (xi >= L.theta()) {
      const bool angle = names[i].rfind("pitch_", 0) == 0 || names[i] == "theta_0TR" || names[i].rfind("i_TS", 0) == 0;
      nlohmann::json c = {{"name", names[i]}, {"value", r.V(i)}, {"unit", angle ? "rad" : "case"}};
      if (angle) c["deg"] = r.V(i) * kDeg;
      j["controls"].push_back(c);
    } else if (xi < 0) {
      j["harmonics"][names[i]] = r.V(i);
    }
  }
  const MixerParameters& mx = P.mixer;
  if (!mx.empty()) {
    j["pilot_controls"] = nlohmann::json::array();
    const auto percent = stick_percent(hb, r.V);
    for (size_t k = 0; k < percent.size(); ++k) {
      const double inches = percent[k].second / 100.0 * mx.travel(k);
      j["pilot_controls"].push_back({{"name", percent[k].first}, {"percent", percent[k].second}, {"inches", inches},
                                     {"travel_in", mx.travel(k)},
                                     {"within_travel", percent[k].second >= -1e-6 && percent[k].second <= 100.0 + 1e-6}});
    }
  }
  const Eigen::VectorXd X0 = hb.state_at(r.V, 0.0);
  // surfaces flying their incidence schedule: the total incidence a_y + i_TS the trim used
  for (int xi : hb.scheduled_inputs()) {
    const int k = xi - (L.u() + kTailSurface0);
    j["scheduled_incidence"].push_back({{"name", P.tail_surfaces[k].name}, {"deg", (P.tail_surfaces[k].incidence + X0(xi)) * kDeg}});
  }
  const Eigen::Vector3d theta = X0.segment<3>(L.f());
  j["attitude"] = {{"roll_deg", theta(0) * kDeg}, {"pitch_deg", theta(1) * kDeg}, {"yaw_deg", theta(2) * kDeg}};
  // air-relative velocity in body axes: angle of attack and side slip of the reference point
  const Eigen::Matrix3d C_IF = rotation_about(Axis::kZ, theta(2)) * rotation_about(Axis::kY, theta(1)) *
                               rotation_about(Axis::kX, theta(0));
  const Eigen::Vector3d v_I = X0.segment<3>(L.fd() + kRmx) - X0.segment<3>(L.u() + kGustX);
  const Eigen::Vector3d v_F = C_IF.transpose() * v_I;
  const double speed = v_F.norm();
  j["air_data"] = {{"airspeed", speed},
                   {"angle_of_attack_deg", speed > 0.0 ? std::atan2(v_F(2), v_F(0)) * kDeg : 0.0},
                   {"sideslip_deg", speed > 0.0 ? std::asin(v_F(1) / speed) * kDeg : 0.0},
                   {"advance_ratio", mu}};
  if (L.nx == 3) j["inflow"] = {{"lambda_0", X0(L.x())}, {"lambda_1s", X0(L.x() + 1)}, {"lambda_1c", X0(L.x() + 2)}};
  else j["inflow"] = nlohmann::json::object();
  const auto& rotor = P.rotor;
  const double omega_r = rotor.omega * rotor.radius;
  const double thrust = ct * P.environment.air_density * kPi * rotor.radius * rotor.radius * omega_r * omega_r;
  const double main_power = torque * rotor.omega;
  const double tail_power = model.has_tail_rotor() ? tail_torque * P.tail_rotor.rotor.omega : 0.0;
  j["power"] = {{"main_rotor_thrust", thrust},     {"main_rotor_torque", torque},
                {"main_rotor", main_power},        {"tail_rotor_thrust", tail_thrust},
                {"tail_rotor_torque", tail_torque}, {"tail_rotor", tail_power},
                {"total", main_power + tail_power}, {"thrust_coefficient", ct}};
  j["unknowns"] = nlohmann::json::object();
  for (int i = 0; i < hb.unknowns(); ++i) j["unknowns"][names[i]] = r.V(i);
  if (!converged) {
    std::vector<std::string> unsatisfied;
    for (int i = 0; i < F.size(); ++i)
      if (!(std::abs(F(i)) <= tolerance)) unsatisfied.push_back(hb.equation_names()[i]);
    j["unsatisfied_equations"] = unsatisfied;
  }
  return j;
}

std::optional<Eigen::VectorXd> unknowns_from_report(const HarmonicBalance& hb, const nlohmann::json& report,
                                                    std::string* why) {
  auto fail = [&](const std::string& s) -> std::optional<Eigen::VectorXd> {
    if (why) *why = s;
    return std::nullopt;
  };
  if (!report.is_object() || !report.contains("unknowns") || !report["unknowns"].is_object())
    return fail("no \"unknowns\" object");
  const auto& u = report["unknowns"];
  if (static_cast<int>(u.size()) != hb.unknowns())
    return fail("it has " + std::to_string(u.size()) + " unknowns, this trim " + std::to_string(hb.unknowns()));
  Eigen::VectorXd V(hb.unknowns());
  for (int i = 0; i < hb.unknowns(); ++i) {
    const auto it = u.find(hb.unknown_names()[i]);
    if (it == u.end() || !it->is_number()) return fail("no numeric unknown " + hb.unknown_names()[i]);
    V(i) = it->get<double>();
    if (!std::isfinite(V(i))) return fail("unknown " + hb.unknown_names()[i] + " is not finite");
  }
  return V;
}

}  // namespace rotorad::trim
