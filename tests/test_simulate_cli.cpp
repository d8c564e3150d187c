// rotorad simulate and its input signals: every input kind's value over time and its errors;
// small steps give nonlinear and linearized responses that agree, and 1-inch steps responses that
// separate; the CSV and metadata files; exit codes.
#include "io/case_file.h"
#include "io/input_spec.h"
#include "core/case_error.h"
#include "tests/support.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace rotorad;

namespace {

constexpr double kRad = 3.14159265358979323846 / 180.0;

const std::vector<std::string> kControls = {"pitch_0", "pitch_1s", "pitch_1c", "theta_0TR", "torque"};

// max |nonlinear - linear| / max |linear| of an output's change from t = 0
double relative_difference(const std::vector<std::map<std::string, double>>& rows, const std::string& y) {
  double peak = 0.0, diff = 0.0;
  for (const auto& r : rows) {
    const double nl = r.at(y) - rows[0].at(y), li = r.at("linear_" + y) - rows[0].at("linear_" + y);
    peak = std::max(peak, std::abs(li));
    diff = std::max(diff, std::abs(nl - li));
  }
  return diff / peak;
}

}  // namespace

TEST_CASE("input signals over time", "[sim][inputs]") {
  const MixerParameters mixer = load_case("uh60a").helicopter.mixer;
  auto signal = [&](const std::string& text) {
    return sim::make_input_signal(parse_input_spec(text), mixer, kControls);
  };
  auto value = [&](const std::string& text, double t) { return signal(text).value(t); };
  CHECK(value("collective:step:1in@0.5s", 0.49) == 0.0);
  CHECK(value("collective:step:1in@0.5s", 0.5) == 1.0);
  CHECK(value("collective:step:10%@0", 1.0) == Approx(1.0));  // 10 % of 10 in
  CHECK(value("pedal:step:10%@0", 1.0) == Approx(0.538));     // 10 % of 5.38 in
  CHECK(value("pitch_0:step:1deg@0", 1.0) == Approx(kRad));
  CHECK(value("pitch_0:step:0.01rad@0", 1.0) == Approx(0.01));
  CHECK(value("torque:step:1000@0", 1.0) == Approx(1000.0));  // not an angle: the case's units
  CHECK(value("lateral:pulse:2@1+0.5", 1.2) == 2.0);
  CHECK(value("lateral:pulse:2@1+0.5", 1.6) == 0.0);
  CHECK(value("lateral:doublet:1@1+0.5", 1.25) == 1.0);
  CHECK(value("lateral:doublet:1@1+0.5", 1.75) == -1.0);
  CHECK(value("lateral:doublet:1@1+0.5", 2.1) == 0.0);
  CHECK(value("longitudinal:ramp:1in@1+2", 2.0) == Approx(0.5));
  CHECK(value("longitudinal:ramp:1in@1+2", 5.0) == 1.0);
  // a linear chirp: phase 2 pi (f0 tau + (f1 - f0) tau^2 / (2 T))
  const double tau = 1.3;
  CHECK(value("pedal:sweep:0.5@1+10:0.1-2", 1.0 + tau) ==
        Approx(0.5 * std::sin(2.0 * 3.14159265358979323846 * (0.1 * tau + 0.5 * 1.9 * tau * tau / 10.0))));
  CHECK(value("pedal:sweep:0.5@1+10:0.1-2", 11.5) == 0.0);
  const std::string csv = test::write_temp_file("input.csv", "time,inches\n0.0,0.0\n1.0,2.0\n2.0,2.0\n");
  CHECK(value("collective:csv:" + csv, 0.5) == Approx(1.0));
  CHECK(value("collective:csv:" + csv, 9.0) == Approx(2.0));
  CHECK(value("collective:csv:" + csv, -1.0) == 0.0);
  // pilot inputs go through the mixer
  const auto du = sim::control_deltas({signal("collective:step:1in@0")}, mixer, kControls, 1.0);
  CHECK(du(0) == Approx(mixer.gain(2, 2)));  // pitch_0 per inch of collective
  // text outside the grammar is refused by the reader (io/input_spec.h), as an option, with no case
  for (const char* bad : {"collective:wobble:1@0", "collective:pulse:1@0", "collective:pulse:1@0+0",
                          "collective:step:x@0", "collective:step:1@-1", "collective:csv:/no/such/file",
                          "collective:step:1@0:extra", "pedal:sweep:0.5@1+10", "collective:step"}) {
    INFO(bad);
    try {
      (void)parse_input_spec(bad);
      FAIL("accepted");
    } catch (const OptionError& e) {
      CHECK(e.key() == "input");
    }
  }
  // what the case does not allow is refused when the spec meets the case (sim/input_signals.h):
  // unknown names, units the input does not take, more than the stick's travel or 90 deg
  for (const char* bad : {"nothing:step:1@0", "collective:step:1deg@0", "pitch_0:step:1in@0", "torque:step:1deg@0",
                          "collective:step:11in@0", "pitch_0:step:91deg@0"}) {
    INFO(bad);
    const sim::InputSpec spec = parse_input_spec(bad);
    CHECK_THROWS_AS(sim::make_input_signal(spec, mixer, kControls), InvalidInput);
  }
}

TEST_CASE("small steps: nonlinear and linearized responses agree; 1-inch steps separate", "[cli][sim][physics]") {
  std::map<double, double> q_diff;
  for (const double inches : {0.2, 1.0}) {
    const std::string out = test::write_temp_file("step.csv", "");
    const auto r = test::run_cli("simulate uh60a --speed 100 --tf 2 --points 201 --linear --out " + out +
                                 " --input longitudinal:step:" + std::to_string(inches) + "in@0.2");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const auto rows = test::read_csv(out);
    REQUIRE(rows.size() == 201);
    CHECK(rows.back().at("t") == Approx(2.0));
    // forward stick pitches the nose down
    CHECK(rows.back().at("q") - rows[0].at("q") < -0.01 * inches);
    q_diff[inches] = relative_difference(rows, "q");
    if (inches < 0.5) {
      CHECK(q_diff[inches] < 0.06);  // the rest is the rotor's 4/rev vibration the linear model lacks
      CHECK(relative_difference(rows, "w_cg") < 0.03);
    }
  }
  CHECK(q_diff[1.0] > 2.0 * q_diff[0.2]);
}

TEST_CASE("rotorad simulate files and exit codes", "[cli][sim]") {
  const std::string out = test::write_temp_file("hold.csv", "");
  const auto r = test::run_cli("simulate uh60a --speed 60 --tf 0.5 --points 11 --out " + out);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  std::ifstream meta(out.substr(0, out.size() - 4) + ".json");
  nlohmann::json j;
  meta >> j;
  CHECK(j["case"] == "uh60a");
  CHECK(j["steps"].get<int>() > 0);
  CHECK(j["real_time_factor"].get<double>() > 0.0);
  CHECK(test::read_csv(out).size() == 11);
  CHECK(test::run_cli("simulate uh60a --set environment.air_density=0.0 --tf 0.1").exit_code == 1);
  CHECK(test::run_cli("simulate uh60a --input collective:wobble:1@0 --tf 0.1").exit_code == 2);
  // the stiff integrators (CVODE, and IDA on the implicit form) agree with Dormand-Prince on a step response
  const std::string a = test::write_temp_file("dopri.csv", ""), b = test::write_temp_file("cvode.csv", "");
  const std::string step =
      "simulate uh60a --speed 100 --tf 1 --points 11 --tolint 1e-6 --input collective:step:0.5in@0.2 --out ";
  REQUIRE(test::run_cli(step + a).exit_code == 0);
  REQUIRE(test::run_cli(step + b + " --integrator cvode").exit_code == 0);
  const std::string c_ida = test::write_temp_file("ida.csv", "");
  REQUIRE(test::run_cli(step + c_ida + " --integrator ida").exit_code == 0);  // the implicit form, IDA
  const auto ra = test::read_csv(a), rb = test::read_csv(b), rc = test::read_csv(c_ida);
  REQUIRE(ra.size() == rb.size());
  REQUIRE(ra.size() == rc.size());
  for (const char* y : {"q", "w_cg", "a_z"}) {
    CHECK(rb.back().at(y) == Approx(ra.back().at(y)).epsilon(1e-3).margin(1e-4));
    CHECK(rc.back().at(y) == Approx(ra.back().at(y)).epsilon(1e-3).margin(1e-4));
  }
  CHECK(test::run_cli("simulate uh60a --tf 0.1 --out /tmp/x.txt").exit_code == 2);
  // a selected DOF without inertia (the built-in UH-60A has no torsional inertia) is an input
  // error naming the DOF, for the simulation and for the linear model
  auto r_torsion =
      test::run_cli("simulate uh60a --tf 0.1 --set 'integration.rotor_dofs=[\"flap\",\"lag\",\"torsion\"]'");
  CHECK(r_torsion.exit_code == 2);
  CHECK_THAT(r_torsion.output,
             Catch::Contains("builtin:uh60a: integration") &&
                 Catch::Contains("torsion_1_ddot, torsion_2_ddot, torsion_3_ddot, torsion_4_ddot have no inertia"));
  r_torsion = test::run_cli("linearize uh60a --set 'linearization.rotor_dofs=[\"flap\",\"lag\",\"torsion\"]'");
  CHECK(r_torsion.exit_code == 2);
  CHECK_THAT(r_torsion.output,
             Catch::Contains("linearization") &&
                 Catch::Contains("torsion_0_ddot, torsion_d_ddot, torsion_1s_ddot, torsion_1c_ddot have no inertia"));
  CHECK(test::run_cli("simulate uh60a --tf -1").exit_code == 2);
}
