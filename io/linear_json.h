// JSON and file output of linear models (analysis/linearize.h), shared by `rotorad linearize`,
// `rotorad periodic` and the Python module.
#pragma once

#include "analysis/linearize.h"
#include "io/matrix_export.h"
#include "linear/modes.h"
#include "linear/state_space.h"

#include <nlohmann/json.hpp>
#include <string>

namespace rotorad {

// Row-major arrays of arrays in full precision.
nlohmann::json matrix_json(const Eigen::MatrixXd& M);
nlohmann::json signals_json(const std::vector<linear::Signal>& s);
// The names and the units of a list of signals (the .mat and .csv name lists).
std::vector<std::string> signal_names(const std::vector<linear::Signal>& s);
std::vector<std::string> signal_units(const std::vector<linear::Signal>& s);
// frame, azimuth, states, inputs, outputs, A, B, C, D, eigenvalues {re, im, frequency, damping, label}.
nlohmann::json state_space_json(const linear::StateSpace& ss, const std::vector<linear::Mode>& modes);
// The matrices, name lists (states, inputs, outputs and their units, mode labels), eigenvalues
// (n x 4: re, im, frequency, damping) and metadata for .mat and .csv files.
ExportSet export_set(const nlohmann::json& j, const linear::StateSpace& ss);
// By extension: .json (j), .mat or .csv (the matrices and name lists); atomically. CaseError on
// an unknown extension or a write failure.
void write_linear_output(const std::string& path, const nlohmann::json& j, const linear::StateSpace& ss);

// Everything `rotorad linearize --json` writes: the state space and its modes, the case, the
// flight condition, the trim (brief), the options, the closed loop's commands and block states,
// and the frequency responses.
nlohmann::json linear_model_json(const analysis::LinearModel& model);

}  // namespace rotorad
