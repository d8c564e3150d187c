// rotorad: the command-line front end. Errors in user input end with a message naming the
// file, the key and the reason, and exit status 2; internal failures with status 1.
#include "cli/commands.h"
#include "io/case_file.h"

#include <fmt/core.h>

#include <cstdio>
#include <exception>
#include <map>
#include <string>

namespace rotorad::cli {

void add_case_options(CLI::App* cmd, CaseOptions& options) {
  cmd->add_option("case", options.name_or_path,
                  "built-in case name (uh60a, uh60a-ballin, bousman, flt-rotor) or path to a TOML case file")
      ->required();
  cmd->add_option("--set", options.overrides,
                  "override a case key, e.g. --set rotor.omega=27.0 (value in TOML syntax); repeatable");
}

std::string full_precision(double v) { return fmt::format("{:.17g}", v); }

}  // namespace rotorad::cli

int main(int argc, char** argv) {
  using namespace rotorad;
  CLI::App app{"rotorad: exact linear models of helicopters (the model of NASA TM-102267)"};
  app.require_subcommand(1);
  const std::map<std::string, cli::Runner> runners{
      {"info", cli::register_info(app)},
      {"eval", cli::register_eval(app)},
      {"check-derivatives", cli::register_check_derivatives(app)},
      {"downwash", cli::register_downwash(app)},
      {"trim", cli::register_trim(app)},
      {"linearize", cli::register_linearize(app)},
      {"simulate", cli::register_simulate(app)},
      {"sweep", cli::register_sweep(app)},
      {"periodic", cli::register_periodic(app)},
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (CLI::App* sub : app.get_subcommands()) return runners.at(sub->get_name())();
    return 2;
  } catch (const CaseError& e) {
    fmt::print(stderr, "rotorad: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorad: internal error: {}\n", e.what());
    return 1;
  }
}
