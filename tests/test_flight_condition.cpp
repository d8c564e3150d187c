// Flight conditions of the trim (trim/flight_condition.h): impossible conditions rejected with
// the reason; wind and ground speed equivalent to the air-relative speed; heading invariance;
// the steady turn's bank angle and load factor against point-mass physics; a prescribed side
// slip met exactly; and the CLI's errors for bad conditions.
#include "io/model_from_case.h"
#include "tests/support.h"
#include "io/trim_json.h"
#include "trim/trim_run.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace rotorad;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kKt = 1.6878098571;  // ft/s per knot

nlohmann::json trim_report(const char* case_name, const trim::FlightCondition& f) {
  const Case c = load_case(case_name);
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, f);
  const trim::TrimRun run = trim::run_trim(hb, {});
  const nlohmann::json report = trim_summary_json(hb, run);
  INFO(report.dump(1));
  REQUIRE(run.converged());
  return report;
}

double control(const nlohmann::json& j, const std::string& name) {
  for (const auto& c : j["controls"])
    if (c["name"] == name) return c["value"].get<double>();
  FAIL("no control " << name);
  return 0.0;
}

}  // namespace

TEST_CASE("impossible flight conditions are rejected with the reason", "[trim][flight]") {
  trim::FlightCondition f;
  f.speed = -1.0;
  CHECK_THROWS_WITH(trim::validate(f), Catch::Contains("must be >= 0"));
  f.speed = 10.0;
  f.climb_rate = 12.0;
  CHECK_THROWS_WITH(trim::validate(f), Catch::Contains("exceeds the airspeed"));
  f.climb_rate = 0.0;
  f.turn_rate = NAN;
  CHECK_THROWS_WITH(trim::validate(f), Catch::Contains("finite"));
  f.turn_rate = 0.0;
  f.speed = 0.0;
  f.sideslip = 0.1;
  CHECK_THROWS_WITH(trim::validate(f), Catch::Contains("side-slip"));
  f.sideslip.reset();
  f.speed_kind = trim::FlightCondition::Speed::kGroundSpeed;
  f.climb_rate = 12.0;  // a vertical climb over the ground is possible
  CHECK_NOTHROW(trim::validate(f));
}

TEST_CASE("the air-relative velocity with wind and ground speed", "[trim][flight]") {
  trim::FlightCondition f;
  f.speed_kind = trim::FlightCondition::Speed::kGroundSpeed;
  f.speed = 80.0;
  f.wind_speed = 20.0;
  f.wind_from = 0.0;  // a headwind when flying north
  CHECK((f.air_velocity_I() - Eigen::Vector3d(100.0, 0.0, 0.0)).norm() < 1e-12);
  f.wind_from = kPi / 2;  // from the east: the air moves west
  CHECK((f.wind_I() - Eigen::Vector3d(0.0, -20.0, 0.0)).norm() < 1e-12);
  trim::FlightCondition a;
  a.speed = 100.0;
  a.climb_rate = 60.0;
  CHECK(a.air_velocity_I().norm() == Approx(100.0));
  CHECK(a.air_velocity_I()(2) == Approx(-60.0));
}

TEST_CASE("a headwind trim equals the airspeed trim; heading does not matter", "[trim][flight][physics]") {
  trim::FlightCondition air;
  air.speed = 100.0 * kKt;
  const auto ref = trim_report("uh60a", air);
  trim::FlightCondition ground;
  ground.speed_kind = trim::FlightCondition::Speed::kGroundSpeed;
  ground.speed = 80.0 * kKt;
  ground.wind_speed = 20.0 * kKt;
  const auto windy = trim_report("uh60a", ground);
  trim::FlightCondition east = air;
  east.track = kPi / 2;
  const auto eastbound = trim_report("uh60a", east);
  for (const char* name : {"pitch_0", "pitch_1s", "pitch_1c", "theta_0TR"}) {
    CHECK(control(windy, name) == Approx(control(ref, name)).margin(1e-9));
    CHECK(control(eastbound, name) == Approx(control(ref, name)).margin(1e-9));
  }
  CHECK(eastbound["attitude"]["yaw_deg"].get<double>() == Approx(90.0));
  CHECK(eastbound["attitude"]["pitch_deg"].get<double>() ==
        Approx(ref["attitude"]["pitch_deg"].get<double>()).margin(1e-8));
}

TEST_CASE("a steady turn banks as a point mass does", "[trim][flight][physics]") {
  // tan(phi) = V Omega / g and thrust ~ W / cos(phi) for a coordinated turn; the rotor and
  // fuselage side forces make it approximate, so the bank is compared to within 1.5 deg.
  trim::FlightCondition level;
  level.speed = 60.0 * kKt;
  const auto straight = trim_report("uh60a", level);
  trim::FlightCondition turn = level;
  turn.turn_rate = 6.0 * kPi / 180.0;  // a standard-rate turn is 3 deg/s; this is twice that
  const auto turning = trim_report("uh60a", turn);
  const double g = 32.1;
  const double expected = std::atan(level.speed * turn.turn_rate / g) * 180.0 / kPi;
  const double bank = turning["attitude"]["roll_deg"].get<double>() - straight["attitude"]["roll_deg"].get<double>();
  CHECK(bank == Approx(expected).margin(1.5));
  const double load =
      turning["power"]["main_rotor_thrust"].get<double>() / straight["power"]["main_rotor_thrust"].get<double>();
  CHECK(load == Approx(1.0 / std::cos(expected * kPi / 180.0)).epsilon(0.03));
  trim::FlightCondition left = turn;
  left.turn_rate = -turn.turn_rate;
  const auto turning_left = trim_report("uh60a", left);
  CHECK(turning_left["attitude"]["roll_deg"].get<double>() < straight["attitude"]["roll_deg"].get<double>() - 10.0);
}

TEST_CASE("a prescribed side slip is met exactly", "[trim][flight]") {
  trim::FlightCondition f;
  f.speed = 80.0 * kKt;
  f.sideslip = 5.0 * kPi / 180.0;
  const auto j = trim_report("uh60a", f);
  CHECK(j["air_data"]["sideslip_deg"].get<double>() == Approx(5.0).margin(1e-7));
  CHECK(j["unknowns"].contains("theta_z"));
  CHECK(j["residual_norms"].contains("sideslip"));
}

TEST_CASE("rotorad trim rejects bad flight conditions", "[cli][trim][flight]") {
  struct Bad {
    const char* args;
    const char* words;
  };
  for (const Bad b :
       {Bad{"--speed -5", "must be >= 0"}, Bad{"--speed 10 --climb 2000", "exceeds the airspeed"},
        Bad{"--sideslip 5", "side-slip"}, Bad{"--speed 10 --ground-speed 10", "excludes"}, Bad{"--wind 10", "wind"}}) {
    const auto r = test::run_cli(std::string("trim uh60a ") + b.args);
    INFO(b.args << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(b.words) != std::string::npos);
  }
  const auto turn = test::run_cli("trim uh60a --speed 60 --turn-rate 3 --json");
  CHECK(turn.exit_code == 0);
}
