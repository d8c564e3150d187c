// Pilot-control mixer (core/mixer.h, [mixer] in the case): round trips between stick inches and
// controls, the signs of the UH-60A chain checked on the aircraft (forward stick moves forward
// with speed; forward and right stick tilt the rotor disk forward and right), and case errors.
#include "core/mixer.h"
#include "io/model_from_case.h"
#include "tests/support.h"
#include "trim/ipopt_trim.h"
#include "io/trim_json.h"
#include "trim/trim_run.h"

#include <catch2/catch.hpp>

using namespace rotorad;

namespace {

double percent(const nlohmann::json& j, const std::string& name) {
  for (const auto& p : j["pilot_controls"])
    if (p["name"] == name) return p["percent"].get<double>();
  FAIL("no pilot control " << name);
  return 0.0;
}

// Flap harmonics of the isolated rotor (fuselage held, inflow trimmed) with the controls
// fixed by the mixer at the given stick positions (inches).
std::pair<double, double> cyclic_flapping(const Eigen::Vector4d& inches) {
  const Case c = load_case("uh60a", {"trim.rotor_dofs=[\"flap\"]", "trim.fixed_dofs=[]", "trim.fixed_equations=[]",
                                     "trim.fixed_controls=[]"});
  const Model model = build_model(c);
  trim::FlightCondition f;
  f.speed = 60.0 * 1.6878098571;
  const trim::HarmonicBalance hb(model, c.trim, f);
  const MixerParameters& m = c.helicopter.mixer;
  const Eigen::VectorXd controls = mixer_controls(m, inches);
  trim::IpoptTrimOptions o;
  o.stick_travel_bounds = false;
  for (size_t k = 0; k < m.controls.size(); ++k)
    if (m.controls[k] != "theta_0TR") o.bounds.push_back({m.controls[k], controls(k), controls(k)});
  const trim::TrimResult r = trim::solve_ipopt(hb, o);
  INFO(r.message);
  REQUIRE(r.converged);
  const auto& names = hb.unknown_names();
  auto get = [&](const std::string& n) { return r.V(std::find(names.begin(), names.end(), n) - names.begin()); };
  return {get("flap_1c"), get("flap_1s")};
}

}  // namespace

TEST_CASE("the UH-60A mixer round-trips between inches and controls", "[mixer]") {
  const Case c = load_case("uh60a");
  const MixerParameters& m = c.helicopter.mixer;
  REQUIRE(m.inputs == std::vector<std::string>{"longitudinal", "lateral", "collective", "pedal"});
  REQUIRE(m.controls == std::vector<std::string>{"pitch_1s", "pitch_1c", "pitch_0", "theta_0TR"});
  const Eigen::Vector4d inches(3.0, 6.5, 4.0, 2.0);
  CHECK((mixer_inches(m, mixer_controls(m, inches)) - inches).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(mixer_percent(m, mixer_controls(m, inches))(3) == Approx(100.0 * 2.0 / 5.38));
  // the chain of ../shared/data/uh60a-notional.toml at mid travel, by hand: collective
  // 10.1111 + 3.5034 * 0.2025 * 0.5 * (0.905 + 1.299) deg at 5 in, no cyclic coupling from it
  const Eigen::VectorXd mid = mixer_controls(m, Eigen::Vector4d(0.0, 0.0, 5.0, 0.0));
  CHECK(mid(2) * 180.0 / 3.14159265358979323846 == Approx(10.1111 + 3.5034 * 0.2025 * 5.0 * (0.905 + 1.299)));
}

TEST_CASE("UH-60A stick signs: forward stick with speed, disk tilt with stick", "[mixer][physics]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  auto trim_at = [&](double kt) {
    trim::FlightCondition f;
    f.speed = kt * 1.6878098571;
    const trim::HarmonicBalance hb(model, c.trim, f);
    const trim::TrimRun run = trim::run_trim(hb, {});
    REQUIRE(run.converged());
    return trim_summary_json(hb, run);
  };
  const auto hover = trim_at(1.0), fast = trim_at(100.0);
  CHECK(percent(fast, "longitudinal") > percent(hover, "longitudinal") + 10.0);
  for (const char* n : {"longitudinal", "lateral", "collective", "pedal"}) {
    CHECK(percent(hover, n) > 0.0);
    CHECK(percent(hover, n) < 100.0);
  }
  // beta = beta_0 + beta_1c cos psi + beta_1s sin psi, psi from aft counterclockwise from above:
  // forward tilt lowers the blade over the nose (beta_1c > 0), right tilt lowers it on the
  // right (psi = 90 deg, beta_1s < 0).
  const Eigen::Vector4d centre(5.0, 5.0, 5.0, 2.69);
  const auto [c0, s0] = cyclic_flapping(centre);
  const auto [cf, sf] = cyclic_flapping(centre + Eigen::Vector4d(1.0, 0.0, 0.0, 0.0));
  const auto [cr, sr] = cyclic_flapping(centre + Eigen::Vector4d(0.0, 1.0, 0.0, 0.0));
  CHECK(cf - c0 > 0.005);  // forward stick: disk forward
  CHECK(std::abs(sf - s0) < std::abs(cf - c0));
  CHECK(sr - s0 < -0.005);  // right stick: disk right
  CHECK(std::abs(cr - c0) < std::abs(sr - s0));
}

TEST_CASE("mixer errors name the key", "[mixer][case]") {
  const std::string base = test::read_source_file("cases/uh60a.toml");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    const auto p = t.find(from);
    REQUIRE(p != std::string::npos);
    t.replace(p, from.size(), to);
    return t;
  };
  struct Bad {
    std::string text;
    const char* key;
    const char* words;
  };
  const std::vector<Bad> bad = {
      {with("outputs = [\"-pitch_1s\"", "outputs = [\"-pitch_9s\""), "mixer.outputs[0]", "unknown control"},
      {with("travel_in = [10.0, 10.0, 10.0, 5.38]", "travel_in = [10.0, 10.0, 0.0, 5.38]"), "mixer.travel_in[2]",
       "> 0"},
      {with("swash = [[11.3413, -5.6706, -5.6706], [0.0, -5.6706, 5.6706]",
            "swash = [[0.0, 0.0, 0.0], [0.0, -5.6706, 5.6706]"),
       "mixer.genhel", "singular"},
      {with("travel_in = [10.0, 10.0, 10.0, 5.38]", "travel_in = [10.0, 10.0, 10.0, 5.38]\ngain_deg_per_in = [[1.0]]"),
       "mixer", "exactly one"},
  };
  for (const Bad& b : bad) {
    try {
      parse_case(b.text, "bad.toml");
      FAIL("no error for " << b.key);
    } catch (const CaseError& e) {
      CHECK(e.key() == b.key);
      CHECK(std::string(e.reason()).find(b.words) != std::string::npos);
    }
  }
}
