// JSON of a trim (`rotorad trim --json`, the trim of every other command's result, one row of a
// sweep) and of the flight condition as given, written once here from the typed results of
// analysis/trim.h; and the way back: the unknowns of an earlier trim's JSON as a starting point.
#pragma once

#include "analysis/trim.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace rotorad {

// The flight condition as given: airspeed_kt or ground_speed_kt, climb_ft_per_min, track_deg,
// wind {speed_kt, from_deg}, sideslip_deg or heading_offset_deg, turn_rate_deg_per_s, and
// hold {name: value} (deg for angles) when inputs are held.
nlohmann::json flight_json(const analysis::FlightSpec& flight);

// A trim's summary as JSON (also for programs that run trim::run_trim themselves): converged,
// residual norms, evaluations, controls, pilot controls, attitude, air data, inflow, power,
// harmonics, unknowns, unsatisfied equations.
nlohmann::json trim_summary_json(const trim::HarmonicBalance& hb, const trim::TrimRun& run);

// Everything a trim reports: status and converged, solver and its status, residual norms per
// group, unsatisfied equations, iterations and evaluations, wall time, controls (rad and deg),
// pilot controls, attitude, air data, inflow, power, harmonics, unknowns, case, flight, objective.
nlohmann::json trim_json(const analysis::TrimSolution& trim);

// The short form other commands embed: converged, residual_norm, solver, attitude.
nlohmann::json trim_brief_json(const analysis::TrimSolution& trim);

// The unknowns of a trim JSON written earlier (its "unknowns" object), in the order of hb, if
// the names match exactly; otherwise nullopt and an explanation in *why.
std::optional<Eigen::VectorXd> unknowns_from_json(const trim::HarmonicBalance& hb, const nlohmann::json& report,
                                                  std::string* why = nullptr);

// Reads a trim JSON file for TrimOptions::initial_unknowns; CaseError naming the file otherwise.
Eigen::VectorXd read_initial_unknowns(const std::string& path, const trim::HarmonicBalance& hb);

}  // namespace rotorad
