#include "io/simulation_output.h"

#include "core/units.h"
#include "core/input_units.h"
#include "io/trim_json.h"

#include <fmt/core.h>

namespace rotorad {

namespace {
using units::kDegPerRad;

std::vector<double> to_vector(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
}  // namespace

std::string simulation_csv(const analysis::Simulation& s) {
  std::string csv = "t,psi_deg";
  for (const auto& n : s.control_names) csv += ",d_" + n + (is_angle_input(n) ? "_deg" : "");
  for (const auto& n : s.command_names) csv += ",command_" + n + (is_angle_input(n) ? "_deg" : "");
  for (const auto& n : s.state_names) csv += "," + n;
  for (const auto& n : s.output_names) csv += "," + n;
  for (const auto& n : s.linear_output_names) csv += ",linear_" + n;
  csv += "\n";
  const bool linear = !s.linear_output_names.empty();
  for (size_t k = 0; k < s.t.size(); ++k) {
    const Eigen::Index r = static_cast<Eigen::Index>(k);
    csv += fmt::format("{:.17g},{:.17g}", s.t[k], s.azimuth_deg[k]);
    for (size_t i = 0; i < s.control_names.size(); ++i)
      csv += fmt::format(",{:.17g}", s.control_deltas(r, i) * (is_angle_input(s.control_names[i]) ? kDegPerRad : 1.0));
    for (size_t i = 0; i < s.command_names.size(); ++i)
      csv += fmt::format(",{:.17g}", s.commands(r, i) * (is_angle_input(s.command_names[i]) ? kDegPerRad : 1.0));
    for (Eigen::Index i = 0; i < s.states.cols(); ++i) csv += fmt::format(",{:.17g}", s.states(r, i));
    for (Eigen::Index i = 0; i < s.outputs.cols(); ++i) csv += fmt::format(",{:.17g}", s.outputs(r, i));
    if (linear)
      for (Eigen::Index i = 0; i < s.linear_outputs.cols(); ++i) csv += fmt::format(",{:.17g}", s.linear_outputs(r, i));
    csv += "\n";
  }
  return csv;
}

nlohmann::json simulation_json(const analysis::Simulation& s) {
  nlohmann::json meta;
  meta["warnings"] = s.warnings;
  meta["case"] = s.trim.case_name;
  meta["flight"] = flight_json(s.trim.flight);
  meta["trim"] = trim_brief_json(s.trim);
  meta["inputs"] = nlohmann::json::array();
  for (size_t i = 0; i < s.input_descriptions.size(); ++i)
    meta["inputs"].push_back({{"spec", s.input_descriptions[i]}, {"pilot", static_cast<bool>(s.input_is_pilot[i])}});
  meta["integrator"] = rotorad::to_string(s.integrator);
  meta["final_time"] = s.final_time;
  meta["tolerance"] = s.tolerance;
  meta["output_points"] = s.output_points;
  meta["steps"] = s.steps;
  meta["rejected_steps"] = s.rejected_steps;
  meta["model_derivatives"] = s.model_derivatives;
  meta["wall_seconds"] = s.wall_seconds;
  meta["real_time_factor"] = s.final_time / s.wall_seconds;
  meta["states"] = s.state_names;
  meta["controls"] = s.control_names;
  meta["rotor_speed_dof"] = s.rotor_speed_dof;
  if (s.closed_loop) {
    nlohmann::json blocks = nlohmann::json::array();
    for (const auto& b : s.blocks)
      blocks.push_back(
          {{"role", b.role}, {"name", b.name}, {"states", b.states}, {"inputs", b.inputs}, {"outputs", b.outputs}});
    meta["blocks"] = blocks;
    meta["commands"] = s.command_names;
    meta["initial_conditions"] = {{"commands", to_vector(s.initial_commands)},
                                  {"block_states", to_vector(s.initial_block_states)},
                                  {"residual_norm", s.initial_conditions_residual},
                                  {"iterations", s.initial_conditions_iterations}};
  }
  if (!s.linear_output_names.empty())
    meta["linear_model"] = {{"states", s.linear_states},
                            {"closed_loop", s.closed_loop},
                            {"max_real_eigenvalue", s.linear_max_real_eigenvalue}};
  meta["columns"] =
      "t (s), psi_deg, d_<control> (G's control deltas about trim, deg for angles), command_<name> (the command "
      "perturbations, with blocks), states (rad, rad/s, case units; block states <role>_x<k>), outputs Y, "
      "linear_<output> (with --linear)";
  return meta;
}

}  // namespace rotorad
