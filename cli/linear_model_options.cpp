#include "cli/linear_model_options.h"

namespace rotorad::cli {

void add_linear_model_options(CLI::App* cmd, LinearModelOptions& o) {
  cmd->add_option("--frame", o.frame, "rotor coordinates: nonrotating (multiblade, default) or rotating")
      ->check(CLI::IsMember(accepted_names<linear::Frame>()));
  cmd->add_option("--azimuth", o.azimuth_deg,
                  "blade-1 azimuth of the operating point, deg (default: the average over the fundamental period)")
      ->check(finite_number());
  cmd->add_option("--reduce", o.reduce, "none, quasi-static (rotor and inflow, eq. 233-238) or body8 (eq. 239-240)")
      ->check(CLI::IsMember(accepted_names<analysis::Reduction>()));
  cmd->add_option(
         "--inputs", o.inputs,
         "controls (blade and fixed controls, rad), pilot (the mixer's stick inches) or auto (pilot for body8)")
      ->check(CLI::IsMember(accepted_names<analysis::LinearInputs>()));
}

void apply_linear_model_options(const LinearModelOptions& o, analysis::LinearizeOptions& lo) {
  lo.frame = from_name<linear::Frame>(o.frame);
  lo.azimuth_deg = o.azimuth_deg;
  lo.reduce = from_name<analysis::Reduction>(o.reduce);
  lo.inputs = from_name<analysis::LinearInputs>(o.inputs);
}

}  // namespace rotorad::cli
