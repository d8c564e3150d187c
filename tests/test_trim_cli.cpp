// rotorad trim: a converged UH-60A trim at 100 kt with the documented JSON fields, the
// hybrid-fd baseline agreeing with hybrid-ad, and an impossible trim (no air) reported as not
// converged with its unsatisfied equations and exit status 1, by the hybrid method and by Ipopt.
#include "tests/support.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace rotorad;

TEST_CASE("rotorad trim at 100 kt", "[cli][trim]") {
  const auto r = test::run_cli("trim uh60a --speed 100 --json");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.output);
  for (const char* key : {"converged", "residual_norm", "iterations", "model_evaluations", "wall_seconds", "controls",
                          "attitude", "inflow", "power", "harmonics"})
    CHECK(j.contains(key));
  CHECK(j["converged"] == true);
  CHECK(j["residual_norm"].get<double>() <= 1e-9);
  CHECK(j["attitude"].contains("pitch_deg"));
  CHECK(j["power"]["main_rotor"].get<double>() > 0.0);
  const auto fd = test::run_cli("trim uh60a --speed 100 --json --solver hybrid-fd");
  REQUIRE(fd.exit_code == 0);
  const auto jf = nlohmann::json::parse(fd.output);
  for (size_t i = 0; i < j["controls"].size(); ++i)
    CHECK(jf["controls"][i]["value"].get<double>() == Approx(j["controls"][i]["value"].get<double>()).margin(1e-6));
}

TEST_CASE("an impossible trim is not reported as converged", "[cli][trim]") {
  const auto r = test::run_cli("trim uh60a --json --set environment.air_density=0.0");  // no lift
  INFO(r.output);
  CHECK(r.exit_code == 1);
  const auto j = nlohmann::json::parse(r.output);
  CHECK(j["converged"] == false);
  CHECK(j["unsatisfied_equations"].size() > 0);
  const auto ip = test::run_cli("trim uh60a --json --solver ipopt --set environment.air_density=0.0");
  INFO(ip.output);
  CHECK(ip.exit_code == 1);
  CHECK(nlohmann::json::parse(ip.output)["converged"] == false);
}

TEST_CASE("rotorad trim --hold sets inputs the trim does not adjust", "[cli][trim]") {
  auto coning = [](const std::string& extra) {
    const auto r = test::run_cli("trim bousman --json " + extra);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(r.output)["harmonics"]["flap_0"].get<double>();
  };
  // Bousman's rotor trims only its blades and gimbal: more collective, more coning
  CHECK(coning("--hold pitch_0=9") > coning("") + 0.01);
  const auto adjusted = test::run_cli("trim uh60a --hold pitch_0=9");
  CHECK(adjusted.exit_code == 2);
  CHECK(adjusted.output.find("adjusts") != std::string::npos);
  const auto unknown = test::run_cli("trim uh60a --hold nothing=1");
  CHECK(unknown.exit_code == 2);
}
