// JSON, .mat and .csv output of parameter sensitivities (analysis/sensitivity.h), shared by
// `rotorad sensitivity` and the Python module. docs/sensitivity.md describes the fields.
#pragma once

#include "analysis/sensitivity.h"
#include "io/matrix_export.h"

#include <nlohmann/json.hpp>
#include <string>

namespace rotorad {

// Everything a sensitivity run gives: the parameters with their steps, the trim's unknowns and
// outputs with d/dp and d/d(ln p), and (as asked) the linear model with dA..dD/dp per parameter and
// the eigenvalues with d(lambda)/dp, d(frequency)/dp, d(damping ratio)/dp (null where refused).
nlohmann::json sensitivity_json(const analysis::SensitivityResult& r);

// The same as named matrices and name lists (MATLAB/Octave, scipy.io.loadmat, the long CSV).
ExportSet sensitivity_export_set(const analysis::SensitivityResult& r);

// By extension: .json, .mat or .csv, atomically. CaseError(path, "--out", reason) on an unknown
// extension or a write failure.
void write_sensitivity_output(const std::string& path, const analysis::SensitivityResult& r);

}  // namespace rotorad
