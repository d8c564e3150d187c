// JSON and a short text table of a trim's moment budget (trim/moment_budget.h), for
// `rotorad trim` (key "budget") and `rotorad linearize --json` (key "trim.budget").
#pragma once

#include "trim/moment_budget.h"

#include <nlohmann/json.hpp>

#include <string>

namespace rotorad {

// {"frame": "body F", "about": "c.g.", "units", "azimuth_points", "components": [{"name",
// "force": [x, y, z], "moment": [x, y, z]}, ...], "total", "main_rotor_parts", "hub_moment",
// "hinge_offset_moment", "residual": {"moment", "force"}}.
nlohmann::json budget_json(const trim::MomentBudget& b);

// A short table: one line per component with X, Y, Z force and L, M, N moment about the c.g.
std::string budget_table(const trim::MomentBudget& b);

}  // namespace rotorad
