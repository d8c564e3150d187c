// What a trim reports (rotorad trim --json, one row of rotorad sweep): the solver outcome with
// per-group residual norms, the controls as blade angles and, with a mixer, as stick positions,
// the attitude, inflow, main- and tail-rotor thrust, torque and power, the blade harmonics, and
// every unknown by name so that a later run can start from it.
#pragma once

#include "trim/harmonic_balance.h"

#include <nlohmann/json.hpp>

namespace rotorad::trim {

// Summarises a solved (or failed) trim; `converged` in the JSON also requires every tail-rotor
// solve over the revolution to have converged. `unsatisfied_equations` lists |F_i| > tolerance
// when not converged.
nlohmann::json trim_report(const HarmonicBalance& hb, const TrimResult& result, double tolerance);

// Stick positions (percent of travel) for the given unknowns, or empty without a mixer.
std::vector<std::pair<std::string, double>> stick_percent(const HarmonicBalance& hb, const Eigen::VectorXd& V);

// The unknowns of a report written earlier (its "unknowns" object), in the order of hb, if the
// names match exactly; otherwise an explanation in *why.
std::optional<Eigen::VectorXd> unknowns_from_report(const HarmonicBalance& hb, const nlohmann::json& report,
                                                    std::string* why = nullptr);

}  // namespace rotorad::trim
