// The command line: info and eval on the built-in cases, and bad input ends with a message
// naming the file, the key and the reason, and exit status 2 (never a crash or a NaN).
#include "tests/support.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace rotorad;

TEST_CASE("info lists sizes and names for every built-in case", "[cli]") {
  for (const std::string name : {"uh60a", "bousman", "flt-rotor"}) {
    const auto r = test::run_cli("info " + name + " --json");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.output);
    CHECK(j["X"].size() == j["sizes"]["X"].get<size_t>());
    CHECK(j["E"].size() == j["sizes"]["E"].get<size_t>());
    CHECK(j["Y"].size() == j["sizes"]["Y"].get<size_t>());
  }
  const auto r = test::run_cli("info uh60a --json");
  const auto j = nlohmann::json::parse(r.output);
  CHECK(j["sizes"]["blades"] == 4);
  CHECK(j["components"]["springs"] == "linear-lag-damper");
  CHECK(j["E"][0] == "flap_1_eq");
}

TEST_CASE("eval writes full-precision E and Y", "[cli]") {
  const auto r = test::run_cli("eval uh60a --at-rest --json");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.output);
  // vertical force balance at rest: weight plus the (negative) rotor thrust
  const double Rz = j["E"]["R_mz_eq"].get<double>();
  const double CT = j["rotor"]["thrust_coefficient"].get<double>();
  const double rho = 0.002030, R = 26.83, OR = 27.0 * 26.83, pi = 3.14159265358979323846;
  const double weight = (492.13 + 4 * 8.003) * 32.1;
  // the tail rotor, canted 70 deg from horizontal, pushes along (0, sin 70, -cos 70) with its
  // hover blockage factor TR_loss = 0.7
  const double tail_thrust = j["tail_rotor"]["thrust"].get<double>();
  CHECK(j["tail_rotor"]["converged"] == true);
  const double tail_z = -std::cos(1.22173) * 0.7 * tail_thrust;
  // the main-rotor thrust acts along the shaft, tilted 3 deg forward
  const double rotor_z = -CT * rho * pi * R * R * OR * OR * std::cos(0.05236);
  CHECK(Rz == Approx(weight + rotor_z + tail_z).epsilon(1e-6));
}

TEST_CASE("eval reads a state file by names", "[cli]") {
  const std::string path = test::write_temp_file("state.json", R"({"values": {"flap_1": 0.05, "lambda_0": 0.04}})");
  const auto r = test::run_cli("eval flt-rotor --state " + path + " --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.output);
  CHECK(j["X"]["flap_1"].get<double>() == 0.05);
  const std::string bad = test::write_temp_file("bad_state.json", R"({"values": {"flop_1": 0.05}})");
  const auto rb = test::run_cli("eval flt-rotor --state " + bad);
  CHECK(rb.exit_code == 2);
  CHECK(rb.output.find("values.flop_1") != std::string::npos);
  CHECK(rb.output.find("unknown input name") != std::string::npos);
}

TEST_CASE("bad case files exit with status 2 and name file, key and reason", "[cli][validation]") {
  const std::string good = test::read_source_file("cases/bousman.toml");
  struct Bad {
    std::vector<std::pair<std::string, std::string>> edits;  // (find, replace)
    std::string key, reason;
  };
  const std::vector<Bad> cases = {
      {{{"mass = 0.209", "mass = -0.209"}}, "rotor.blade.mass", "must be"},
      {{{"mass = 0.209\n", ""}}, "rotor.blade.mass", "missing"},
      {{{"blades = 3", "blades = \"three\""}}, "rotor.blades", "expected"},
      {{{"blades = 3", "blades = 30"}}, "rotor.blades", ""},
      {{{"x2 = 0.726", "x2 = 0.9"}}, "rotor.aero.x2", "R - e - f"},
      {{{"inertia = [0.0, 0.010069, 0.010069]", "inertia = [0.0, -0.010069, 0.010069]"}}, "rotor.blade.inertia", ""},
      {{{"inertia = [0.0, 0.010069, 0.010069]", "inertia = [0.03, 0.010069, 0.010069]"}},
       "rotor.blade.inertia",
       "triangle"},
      {{{"second_offset = 0.0", "second_offset = 0.02"}, {"x2 = 0.726", "x2 = 0.70"}},
       "rotor.springs.type",
       "second_offset"},
      {{{"second_offset = 0.0", "second_offset = 0.0\ncant = 0.1"}}, "rotor.springs.type", "cant"},
      {{{"hinge_sequence = \"flpt\"", "hinge_sequence = \"fplt\""}}, "rotor.springs.type", "fplt"},
      {{{"hinge_sequence = \"flpt\"", "hinge_sequence = \"fltp\""}}, "rotor.hinge_sequence", ""},
      {{{"air_density = 1.2761", "air_density = 1.2761\ncolour = 3"}}, "environment.colour", "unknown key"},
      {{{"rotor_dofs = [\"flap\", \"lag\"]", "rotor_dofs = [\"flap\", \"flop\"]"}}, "trim.rotor_dofs", "flop"},
      {{{"blade_control_components = [\"0\", \"1s\", \"1c\"]", "blade_control_components = [\"0\", \"d\"]"}},
       "linearization.blade_control_components",
       "d"},
      {{{"model = \"pitt-peters\"", "model = \"none\""}}, "trim.augmented", "pitt-peters"},
      {{{"stiffness = [68.03, 104.3, 0.0]", "stiffness = [68.03, -104.3, 0.0]"}}, "fuselage.mount.stiffness", ""},
      {{{"[fuselage.mount]", "[fuselage.mount]\nspring = 1"}}, "fuselage.mount.spring", "unknown key"},
  };
  for (const auto& b : cases) {
    std::string text = good;
    for (const auto& [from, to] : b.edits) {
      const auto pos = text.find(from);
      INFO("edit not applicable: " << from);
      REQUIRE(pos != std::string::npos);
      text.replace(pos, from.size(), to);
    }
    const std::string path = test::write_temp_file("bad.toml", text);
    for (const std::string cmd : {"info ", "eval "}) {
      const auto r = test::run_cli(cmd + path + (cmd == "eval " ? " --at-rest" : ""));
      INFO(cmd << b.key << ": " << r.output);
      CHECK(r.exit_code == 2);
      CHECK(r.output.find(path) != std::string::npos);
      CHECK(r.output.find(b.key) != std::string::npos);
      CHECK(r.output.find(b.reason) != std::string::npos);
      CHECK(r.output.find("nan") == std::string::npos);
    }
  }
  const auto missing = test::run_cli("info /nonexistent/case.toml");
  CHECK(missing.exit_code == 2);
  CHECK(missing.output.find("cannot read") != std::string::npos);
  const auto unknown = test::run_cli("info uh60a --set rotor.colour=1");
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.output.find("rotor.colour") != std::string::npos);
  const auto usage = test::run_cli("eval uh60a");
  CHECK(usage.exit_code == 2);
}

TEST_CASE("--set overrides reach the model", "[cli]") {
  const auto a = test::run_cli("eval uh60a --at-rest --json");
  const auto b = test::run_cli("eval uh60a --at-rest --json --set rotor.omega=25.0");
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  const auto ja = nlohmann::json::parse(a.output), jb = nlohmann::json::parse(b.output);
  CHECK(ja["X"]["psi_dot"].get<double>() == 27.0);
  CHECK(jb["X"]["psi_dot"].get<double>() == 25.0);
}

TEST_CASE("--version prints the project's version and exits 0", "[cli]") {
  const auto r = test::run_cli("--version");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.rfind("rotorad 0.", 0) == 0);
}

TEST_CASE("a library option's error is printed as the command line's flag", "[cli][validation]") {
  // the library names options as the Python keyword does (max_iterations); the CLI as its flag
  const auto r = test::run_cli("trim uh60a --speed 100 --turn-rate 3 --sideslip 1e300");
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("--sideslip") != std::string::npos);
  // every name a report prints for the integrator is one the option takes
  const std::string out = test::write_temp_file("verner.csv", "");
  const auto sim = test::run_cli("simulate uh60a --speed 100 --tf 0.05 --points 3 --integrator dverk --out " + out);
  INFO(sim.output);
  REQUIRE(sim.exit_code == 0);
  std::ifstream meta(out.substr(0, out.size() - 4) + ".json");
  nlohmann::json j;
  meta >> j;
  CHECK(j["integrator"] == "verner65");
  const auto again = test::run_cli("simulate uh60a --speed 100 --tf 0.05 --points 3 --integrator " +
                                   j["integrator"].get<std::string>());
  CHECK(again.exit_code == 0);
}
