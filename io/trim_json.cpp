#include "io/trim_json.h"

#include "core/units.h"
#include "core/case_error.h"
#include "io/budget_json.h"

#include <cmath>
#include <fstream>

namespace rotorad {

namespace {
using units::kDegPerRad;
}

nlohmann::json flight_json(const analysis::FlightSpec& f) {
  nlohmann::json j;
  if (f.ground_speed)
    j["ground_speed_kt"] = f.speed_kt;
  else
    j["airspeed_kt"] = f.speed_kt;
  j["climb_ft_per_min"] = f.climb_ft_per_min;
  j["track_deg"] = f.track_deg;
  if (f.wind) j["wind"] = {{"speed_kt", f.wind->speed_kt}, {"from_deg", f.wind->from_deg}};
  if (f.sideslip_deg)
    j["sideslip_deg"] = *f.sideslip_deg;
  else
    j["heading_offset_deg"] = f.heading_offset_deg;
  j["turn_rate_deg_per_s"] = f.turn_rate_deg_per_s;
  if (!f.holds.empty()) {
    nlohmann::json h = nlohmann::json::object();
    for (const auto& v : f.holds) h[v.name] = v.value;
    j["hold"] = h;
  }
  return j;
}

nlohmann::json trim_summary_json(const trim::HarmonicBalance& hb, const trim::TrimRun& run) {
  const trim::TrimResult& r = run.result;
  const trim::TrimSummary& s = run.summary;
  nlohmann::json j;
  j["converged"] = run.converged();
  j["tail_rotor_converged"] = s.tail_rotor_converged;
  j["iteration_limit"] = r.iteration_limit;
  j["residual_norm"] = r.residual_norm;
  j["iterations"] = r.iterations;
  j["model_evaluations"] = r.model_evaluations;
  j["residual_evaluations"] = r.residual_evaluations;
  j["jacobian_evaluations"] = r.jacobian_evaluations;
  j["message"] = s.message;
  if (r.V.size() != hb.unknowns()) return j;

  nlohmann::json groups = nlohmann::json::object();
  for (const auto& [name, value] : s.residual_norms) groups[name] = value;
  j["residual_norms"] = groups;
  j["controls"] = nlohmann::json::array();
  for (const auto& c : s.controls) {
    nlohmann::json e = {{"name", c.name}, {"value", c.value}, {"unit", c.angle ? "rad" : "case"}};
    if (c.angle) e["deg"] = c.value * kDegPerRad;
    j["controls"].push_back(e);
  }
  j["harmonics"] = nlohmann::json::object();
  for (const auto& [name, value] : s.harmonics) j["harmonics"][name] = value;
  if (!s.pilot_controls.empty()) {
    j["pilot_controls"] = nlohmann::json::array();
    for (const auto& p : s.pilot_controls)
      j["pilot_controls"].push_back({{"name", p.name},
                                     {"percent", p.percent},
                                     {"inches", p.inches},
                                     {"travel_in", p.travel_in},
                                     {"within_travel", p.within_travel}});
  }
  j["attitude"] = {
      {"roll_deg", s.attitude.roll_deg}, {"pitch_deg", s.attitude.pitch_deg}, {"yaw_deg", s.attitude.yaw_deg}};
  j["air_data"] = {{"airspeed", s.air_data.airspeed},
                   {"angle_of_attack_deg", s.air_data.angle_of_attack_deg},
                   {"sideslip_deg", s.air_data.sideslip_deg},
                   {"advance_ratio", s.air_data.advance_ratio}};
  if (s.inflow)
    j["inflow"] = {
        {"lambda_0", s.inflow->lambda_0}, {"lambda_1s", s.inflow->lambda_1s}, {"lambda_1c", s.inflow->lambda_1c}};
  else
    j["inflow"] = nlohmann::json::object();
  const trim::TrimPower& p = s.power;
  j["power"] = {{"main_rotor_thrust", p.main_rotor_thrust},
                {"main_rotor_torque", p.main_rotor_torque},
                {"main_rotor", p.main_rotor},
                {"tail_rotor_thrust", p.tail_rotor_thrust},
                {"tail_rotor_torque", p.tail_rotor_torque},
                {"tail_rotor", p.tail_rotor},
                {"total", p.total},
                {"thrust_coefficient", p.thrust_coefficient}};
  for (const auto& [name, deg] : s.scheduled_incidence_deg)
    j["scheduled_incidence"].push_back({{"name", name}, {"deg", deg}});
  j["unknowns"] = nlohmann::json::object();
  for (int i = 0; i < hb.unknowns(); ++i) j["unknowns"][hb.unknown_names()[i]] = r.V(i);
  if (!run.converged()) j["unsatisfied_equations"] = s.unsatisfied_equations;
  return j;
}

nlohmann::json trim_json(const analysis::TrimSolution& t) {
  nlohmann::json j = t.balance ? trim_summary_json(*t.balance, t) : nlohmann::json::object();
  j["converged"] = t.converged();
  j["case"] = t.case_name;
  j["flight"] = flight_json(t.flight);
  j["objective"] = rotorad::to_string(t.objective);
  j["solver"] = rotorad::to_string(t.solver);
  if (!t.result.solver_status.empty()) j["solver_status"] = t.result.solver_status;
  j["status"] = rotorad::to_string(t.status);
  j["wall_seconds"] = t.wall_seconds;
  if (t.budget) j["budget"] = budget_json(*t.budget);
  return j;
}

nlohmann::json trim_brief_json(const analysis::TrimSolution& t) {
  const auto& a = t.summary.attitude;
  return {{"converged", t.converged()},
          {"status", rotorad::to_string(t.status)},
          {"residual_norm", t.result.residual_norm},
          {"solver", rotorad::to_string(t.solver)},
          {"attitude", {{"roll_deg", a.roll_deg}, {"pitch_deg", a.pitch_deg}, {"yaw_deg", a.yaw_deg}}}};
}

std::optional<Eigen::VectorXd> unknowns_from_json(const trim::HarmonicBalance& hb, const nlohmann::json& report,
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

Eigen::VectorXd read_initial_unknowns(const std::string& path, const trim::HarmonicBalance& hb) {
  std::ifstream in(path);
  if (!in) throw CaseError(path, "--initial", "cannot open file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw CaseError(path, "--initial", std::string("not valid JSON: ") + e.what());
  }
  std::string why;
  const auto V = unknowns_from_json(hb, j, &why);
  if (!V) throw CaseError(path, "unknowns", "cannot start from this trim: " + why);
  return *V;
}

}  // namespace rotorad
