// The files of a simulation (analysis/simulate.h): the time histories as CSV (one row per output
// time: t, psi_deg, G's control deltas d_<control>[_deg], with blocks the commands
// command_<name>[_deg], the states, the outputs Y and with the linear model linear_<output>) and
// the metadata as JSON (trim, inputs, integrator statistics, blocks, warnings).
#pragma once

#include "analysis/simulate.h"

#include <nlohmann/json.hpp>
#include <string>

namespace rotorad {

std::string simulation_csv(const analysis::Simulation& s);
nlohmann::json simulation_json(const analysis::Simulation& s);

}  // namespace rotorad
