// Command-line options shared by every command that builds a linear model about a trim
// (linearize, sensitivity): rotor frame, azimuth, reduction and input set, parsed into
// analysis::LinearizeOptions so the commands cannot drift apart in names or meaning.
#pragma once

#include "analysis/linearize.h"
#include "cli/commands.h"

#include <optional>
#include <string>

namespace rotorad::cli {

struct LinearModelOptions {
  std::string frame = "nonrotating";  // --frame
  std::optional<double> azimuth_deg;  // --azimuth (none: the period average)
  std::string reduce = "none";        // --reduce
  std::string inputs = "auto";        // --inputs
};

void add_linear_model_options(CLI::App* cmd, LinearModelOptions& o);

// Sets frame, azimuth, reduction and inputs of `lo` from the options (the rest is untouched).
void apply_linear_model_options(const LinearModelOptions& o, analysis::LinearizeOptions& lo);

}  // namespace rotorad::cli
