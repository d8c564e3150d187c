// Physics of trimmed states: hover thrust equal to the weight and the inflow of momentum theory
// (flt-rotor and uh60a); nb-fold symmetry of the hover trim (no cyclic blade motion); and the
// seed's figure 26: the Table 8 rotor's blade equilibrium over azimuth with both reverse-flow
// formulations, where torsion differs strongly and flap and lag little.
#include "io/model_from_case.h"
#include "io/trim_json.h"
#include "trim/trim_run.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace rotorad;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Trimmed {
  Case c;
  Model model;
  trim::TrimRun run;
  nlohmann::json report;  // io/trim_json.h
};

Trimmed trim_case(const std::string& name, double speed, const std::vector<std::string>& overrides = {}) {
  Case c = load_case(name, overrides);
  Model model = build_model(c);
  trim::FlightCondition f;
  f.speed = speed;
  const trim::HarmonicBalance hb(model, c.trim, f);
  trim::TrimRun run = trim::run_trim(hb, {});
  nlohmann::json report = trim_summary_json(hb, run);
  INFO(report.dump(1));
  REQUIRE(run.converged());
  return {std::move(c), std::move(model), std::move(run), std::move(report)};
}

double weight_coefficient(const HelicopterParameters& p) {
  const auto& r = p.rotor;
  const double weight = (p.fuselage.mass + r.blade_count * r.blade_mass + r.hub_mass) * p.environment.gravity;
  const double OR = r.omega * r.radius;
  return weight / (p.environment.air_density * kPi * r.radius * r.radius * OR * OR);
}

// Blade-1 response of one DOF type over azimuth from the report's harmonics.
double harmonic_value(const nlohmann::json& h, const std::string& type, int nh, double psi) {
  double v = h[type + "_0"].get<double>();
  for (int n = 1; n <= nh; ++n)
    v += h[type + "_" + std::to_string(n) + "c"].get<double>() * std::cos(n * psi) +
         h[type + "_" + std::to_string(n) + "s"].get<double>() * std::sin(n * psi);
  return v;
}

}  // namespace

TEST_CASE("hover trims: thrust balances the weight, inflow from momentum theory", "[trim][physics]") {
  for (const char* name : {"flt-rotor", "uh60a"}) {
    DYNAMIC_SECTION(name) {
      const double speed = std::string(name) == "uh60a" ? 0.5 : 0.0;  // ft/s / Omega R
      const Trimmed t = trim_case(name, speed);
      const auto& j = t.report;
      const double ct = j["power"]["thrust_coefficient"].get<double>();
      const double cw = weight_coefficient(t.c.helicopter);
      // flt-rotor has no aerodynamic fuselage; the UH-60A's download on the fuselage and tail and
      // the tail-rotor's vertical component take a few percent more
      if (std::string(name) == "flt-rotor")
        CHECK(ct == Approx(cw).epsilon(0.005));
      else
        CHECK(ct == Approx(cw).epsilon(0.05));
      // Pitt-Peters in hover: lambda_0 = C_T / (2 lambda), i.e. momentum theory
      const double lambda0 = j["inflow"]["lambda_0"].get<double>();
      CHECK(std::abs(lambda0) == Approx(std::sqrt(ct / 2.0)).epsilon(0.02));
    }
  }
}

TEST_CASE("hover trim of the isolated rotor has no cyclic blade motion", "[trim][physics][symmetry]") {
  const Trimmed t = trim_case("flt-rotor", 0.0);
  for (const auto& [name, value] : t.report["harmonics"].items())
    if (name.size() > 2 && name.substr(name.size() - 2) != "_0") CHECK(std::abs(value.get<double>()) < 1e-8);
}

TEST_CASE("figure 26: reverse-flow formulation changes torsion, hardly flap and lag", "[trim][physics][seed]") {
  // mu = 0.3 (the seed's advance ratio is not legible); nhTRM = 6 as in Table 8
  const Trimmed mirrored = trim_case("flt-rotor", 0.3, {"rotor.aero.reverse_flow=\"mirrored\""});
  const Trimmed omitted = trim_case("flt-rotor", 0.3, {"rotor.aero.reverse_flow=\"sign-omitted\""});
  const int nh = mirrored.c.trim.harmonics;
  auto relative_change = [&](const std::string& type) {
    double peak = 0.0, diff = 0.0;
    for (int k = 0; k < 72; ++k) {
      const double psi = 2.0 * kPi * k / 72;
      const double a = harmonic_value(mirrored.report["harmonics"], type, nh, psi);
      const double b = harmonic_value(omitted.report["harmonics"], type, nh, psi);
      peak = std::max(peak, std::abs(a));
      diff = std::max(diff, std::abs(a - b));
    }
    return diff / peak;  // largest difference relative to the response's size (the figure's scale)
  };
  const double flap = relative_change("flap"), lag = relative_change("lag"), torsion = relative_change("torsion");
  INFO("flap " << flap << ", lag " << lag << ", torsion " << torsion);
  CHECK(torsion > 0.1);
  CHECK(flap < 0.4 * torsion);
  CHECK(lag < 0.4 * torsion);
}
