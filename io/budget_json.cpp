#include "io/budget_json.h"

#include <fmt/core.h>

namespace rotorad {

namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v(0), v(1), v(2)}); }

nlohmann::json entry(const trim::BudgetEntry& e) {
  return {{"name", e.name}, {"force", vec(e.force_F)}, {"moment", vec(e.moment_F)}};
}

nlohmann::json entries(const std::vector<trim::BudgetEntry>& es) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : es) a.push_back(entry(e));
  return a;
}

}  // namespace

nlohmann::json budget_json(const trim::MomentBudget& b) {
  return {{"frame", "body F (x forward, y right, z down)"},
          {"about", "c.g. (point c), moments about it"},
          {"cg_from_reference", vec(b.p_mc_F)},
          {"units", b.units},
          {"averaged_over_azimuths", b.azimuth_points},
          {"components", entries(b.components)},
          {"total", entry(b.total)},
          {"main_rotor_parts", entries(b.main_rotor_parts)},
          {"hub_moment", vec(b.hub_moment_F)},
          {"hinge_offset_moment", vec(b.hinge_offset_moment_F)},
          {"residual", {{"moment_euler_axes", vec(b.residual_moment)}, {"force_inertial", vec(b.residual_force)}}}};
}

std::string budget_table(const trim::MomentBudget& b) {
  std::string s =
      fmt::format("  load budget about the c.g., body axes ({}, mean of {} azimuths):\n", b.units, b.azimuth_points);
  s += fmt::format("    {:<18} {:>11} {:>11} {:>11} {:>12} {:>12} {:>12}\n", "component", "X", "Y", "Z", "L (roll)",
                   "M (pitch)", "N (yaw)");
  auto line = [&](const trim::BudgetEntry& e) {
    s += fmt::format("    {:<18} {:>11.1f} {:>11.1f} {:>11.1f} {:>12.1f} {:>12.1f} {:>12.1f}\n", e.name, e.force_F(0),
                     e.force_F(1), e.force_F(2), e.moment_F(0), e.moment_F(1), e.moment_F(2));
  };
  for (const auto& e : b.components) line(e);
  line(b.total);
  s += fmt::format("    hub moment {:.1f} {:.1f} {:.1f}, of it from the hinge offset {:.1f} {:.1f} {:.1f}\n",
                   b.hub_moment_F(0), b.hub_moment_F(1), b.hub_moment_F(2), b.hinge_offset_moment_F(0),
                   b.hinge_offset_moment_F(1), b.hinge_offset_moment_F(2));
  return s;
}

}  // namespace rotorad
