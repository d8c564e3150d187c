// JSON and .mat/.csv files of a periodic linear model (analysis/periodic.h): what `rotorad
// periodic` writes and the Python module returns.
#pragma once

#include "analysis/periodic.h"

#include <nlohmann/json.hpp>
#include <string>

namespace rotorad {

// case, flight, frame, period, harmonics, points, trim (brief, with unknowns), signals, the
// harmonic matrices by name, the reconstruction check and, with Floquet, the multipliers,
// exponents, constant-coefficient eigenvalues and the monodromy matrix.
nlohmann::json periodic_json(const analysis::PeriodicModel& model);

// By extension: .json (the JSON above), .mat or .csv (io/matrix_export.h: the harmonic
// matrices, name and unit lists, and with Floquet Phi, multipliers, exponents, labels);
// atomically. CaseError(path, "--out", ...) for another extension or a failed write.
void write_periodic_output(const std::string& path, const analysis::PeriodicModel& model);

}  // namespace rotorad
