// A case: the helicopter's parameters and the operation settings of the seed's Tables 5-7, as a
// case file (io/case_file.h) or a program gives them. Every operation of analysis/ runs on a Case
// and the Model built from its parameters (io/model_from_case.h builds one with the downwash
// tables; `Model(case.helicopter)` is one without).
#pragma once

#include "core/parameters.h"
#include "core/linearization_settings.h"
#include "core/integration_settings.h"
#include "core/trim_settings.h"

#include <string>
#include <vector>

namespace rotorad {

struct Case {
  std::string source;  // the file path, or "builtin:<name>"
  HelicopterParameters helicopter;
  TrimSettings trim;
  LinearizationSettings linearization;
  IntegrationSettings integration;
  std::vector<BlockParameters> blocks;  // at most one per role; none: the open loop
  std::string blocks_source;            // the file the blocks came from, for messages (empty: source)
  const std::string& blocks_file() const { return blocks_source.empty() ? source : blocks_source; }
};

}  // namespace rotorad
