// From a loaded case to a model and its input vectors.
#pragma once

#include "core/helicopter.h"
#include "io/case_file.h"
#include "io/downwash_tables.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rotorad {

struct ModelBuildOptions {
  DownwashCache downwash_cache = DownwashCache::kReadWrite;  // io/downwash_tables.h
  // A model whose downwash tables are reused, with no file read, when the tables' inputs are the
  // same (downwash_inputs_hash): models rebuilt at perturbed parameters (io/case_parameter.h).
  const Model* reuse_downwash_from = nullptr;
};

// Throws CaseError (file, no key) when the model evaluated at rest_state() is not finite: the last
// net under the physical ranges of the loader, so that such a case never yields numbers.
void check_rest_evaluation(const Case& c, const Model& model);

// The model of a case, with its downwash tables (read, built, cached per the options), checked by
// check_rest_evaluation. Warnings
// (e.g. a cache that could not be written) go to `warnings` when given; the library prints
// nothing.
Model build_model(const Case& c, const ModelBuildOptions& options, std::vector<std::string>* warnings = nullptr);
// Compatibility form for the command line: read-write cache, warnings printed to stderr as
// "rotorad: warning: ...". Library callers use the form above.
Model build_model(const Case& c);

// X with the fuselage at rest and level, the blades undeflected, zero inflow and controls and
// the rotor turning at its nominal speed (psi = 0, psi' = Omega).
Eigen::VectorXd rest_state(const Model& model);

// A random input X (deterministic in the seed) for checks: angles and blade rates of order
// `scale`, body rates of order 0.05 Omega, speeds of order 0.1 Omega R, positive inflow.
Eigen::VectorXd random_state(const Model& model, unsigned seed, double scale = 0.1);

// Reads X from a JSON file {"values": {"name": value, ...}} using the names of
// layout_names(layout, rep...); entries not given keep their rest_state() value. Also accepts
// {"X": [ ... ]} with every entry. Errors name the file, the key and the reason (CaseError).
Eigen::VectorXd read_state_file(const std::string& path, const Model& model, const Representation& rep);

}  // namespace rotorad
