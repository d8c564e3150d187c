// Case keys as sensitivity parameters (analysis/sensitivity.h): any numeric key of a case file,
// named as --set names it, rebuilt at another value through the same override path the command
// line uses, so a parameter means exactly what the case file says, in its units.
#pragma once

#include "analysis/sensitivity.h"

#include <memory>
#include <string>
#include <vector>

namespace rotorad {

// CaseError(source, key, reason) for a key that is not in the case or not a number; the
// parameter's rebuild throws CaseError naming the key when the case refuses a perturbed value
// (e.g. a count, or a value at its physical bound). Perturbed models never write the downwash
// cache (they reuse the tables of `base` when their inputs are unchanged, else read a matching
// cache file, else build in memory).
analysis::CaseParameter case_parameter(const std::string& name_or_path, const std::vector<std::string>& overrides,
                                       const std::string& key, std::shared_ptr<const Model> base = nullptr);

}  // namespace rotorad
