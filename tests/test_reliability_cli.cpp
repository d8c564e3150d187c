// Reliability through the command line: the exact
// commands of the issue exit 2 with FILE: key: reason, never a crash (exit 139) or an internal
// error (exit 1).
#include "tests/support.h"

#include <catch2/catch.hpp>

#include <string>

using namespace rotorad;
using Catch::Matchers::Contains;

TEST_CASE("an empty trim selection exits 2 in every command that trims", "[cli][reliability]") {
  // the overrides of the issue: bousman is left with no unknown, uh60a and flt-rotor with blade
  // controls but no equation; both are an empty selection
  const std::string empty =
      " --set trim.rotor_dofs=[] --set trim.augmented=[] --set trim.fixed_dofs=[] --set trim.fixed_equations=[]";
  for (const std::string name : {"bousman", "uh60a", "flt-rotor"}) {
    for (const std::string command :
         {"trim", "linearize", "simulate --tf 0.01", "periodic", "check-derivatives --at trim", "sweep"}) {
      const std::string speed = command == "sweep" ? " --speed 0:10:10" : " --speed 0";
      const auto r = test::run_cli(command + " " + name + speed + empty);
      INFO(command << " " << name << ": " << r.output);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.output, Contains("builtin:" + name + ": trim: the trim selection is empty"));
    }
  }
}

TEST_CASE("a case file cut after [trim] or without [trim] exits 2", "[cli][reliability]") {
  const std::string text = test::read_source_file("cases/uh60a.toml");
  const auto at = text.find("[trim]");
  REQUIRE(at != std::string::npos);
  const std::string cut = test::write_temp_file("cut-after-trim.toml", text.substr(0, at + 7));
  for (const std::string command : {"trim", "linearize", "periodic"}) {
    const auto r = test::run_cli(command + " " + cut);
    INFO(command << ": " << r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Contains(cut + ": trim: "));
  }
  const auto next = text.find("\n[", at + 1);
  const std::string none = test::write_temp_file("no-trim.toml", text.substr(0, at) + text.substr(next));
  const auto r = test::run_cli("trim " + none);
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains(none + ": trim: missing required table"));
}

TEST_CASE("finite but absurd values exit 2 naming the key", "[cli][reliability]") {
  for (const std::string key : {"fuselage.cg.station=1e308", "rotor.aero.twist_slope=1e308", "rotor.aero.drag=[1e308]",
                                "rotor.aero.camber_moment=[1e308]", "tail.rotor.tan_delta3=-1e308",
                                "fuselage.reference.buttline=1e308", "tail.rotor.flap_spring=1e308"}) {
    const auto r = test::run_cli("trim uh60a --speed 100 --set '" + key + "'");
    INFO(r.output);
    CHECK(r.exit_code == 2);
    const std::string name = key.substr(0, key.find('='));
    CHECK_THAT(r.output, Contains("builtin:uh60a: " + name));
    CHECK_THAT(r.output, !Contains("internal error"));
  }
}
