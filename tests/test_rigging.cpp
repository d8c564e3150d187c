// GenHel's mechanical rigging as uh60a-ballin's mixer (io/case_file.cpp, docs/model.md): the
// gains of the source in degrees per inch, the travels centred on the head travel limits (by either
// reference of the other inputs), the
// swashplate phase as an azimuth shift of the cyclic, and the phase's sign from physics: with the
// source's -9.7 deg a forward-stick step in hover tilts the disk forward with less lateral tilt
// than without a phase or with the opposite sign (the hinge offset and the inflow make the flap
// response lead a 90 deg lag; the phase takes that back).
#include "core/mixer.h"
#include "io/model_from_case.h"
#include "trim/harmonic_balance.h"
#include "trim/hybrid_solver.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace rotorad;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

int control_row(const MixerParameters& m, const std::string& name) {
  const auto it = std::find(m.controls.begin(), m.controls.end(), name);
  REQUIRE(it != m.controls.end());
  return static_cast<int>(it - m.controls.begin());
}

// d(control)/d(input) in deg per inch
double gain_deg(const MixerParameters& m, const std::string& control, int input) {
  return m.gain(control_row(m, control), input) / kDeg;
}

// Cosine and sine flapping (rad) of the isolated rotor in hover (fuselage held, rotor and inflow
// trimmed) at the given stick positions (inches), with the case's rigging.
Eigen::Vector2d hover_flapping(const Model& model, const Case& c, const Eigen::VectorXd& inches) {
  TrimSettings s = c.trim;
  s.selection.fixed_dofs.clear();
  s.selection.fixed_equations.clear();
  s.selection.blade_control_types.clear();
  s.selection.blade_control_components.clear();
  s.selection.fixed_controls.clear();
  trim::FlightCondition f;
  f.speed = 0.5;  // ft/s: hover, off the singular point of the inflow model
  trim::HarmonicBalance hb(model, s, f);
  const MixerParameters& m = model.parameters().mixer;
  const Eigen::VectorXd controls = mixer_controls(m, inches);
  for (size_t k = 0; k < m.controls.size(); ++k) hb.hold(trim::input_index(model.layout(), m.controls[k]), controls(k));
  const trim::TrimResult r = trim::solve_hybrid(hb, true, {1e-10, 400});
  REQUIRE(r.converged);
  const auto& names = hb.unknown_names();
  auto value = [&](const std::string& n) {
    const auto it = std::find(names.begin(), names.end(), n);
    REQUIRE(it != names.end());
    return r.V(it - names.begin());
  };
  return {value("flap_1c"), value("flap_1s")};
}

}  // namespace

TEST_CASE("the rigging reproduces GenHel's gains in degrees per inch", "[rigging][mixer]") {
  const Case c = load_case("uh60a-ballin");
  const MixerParameters& m = c.helicopter.mixer;
  REQUIRE(m.inputs == std::vector<std::string>{"longitudinal", "lateral", "collective", "pedal"});
  enum { kLon, kLat, kCol, kPed };
  // collective: KXCTH0 = 1.60 deg/in at the blades and at the tail rotor
  CHECK(gain_deg(m, "pitch_0", kCol) == Approx(1.60));
  CHECK(gain_deg(m, "theta_0TR", kCol) == Approx(1.60));
  // pedal: KXPTHR = -5.539 deg/in (right pedal, less tail-rotor pitch)
  CHECK(gain_deg(m, "theta_0TR", kPed) == Approx(-5.539));
  CHECK(gain_deg(m, "pitch_0", kLon) == 0.0);
  CHECK(gain_deg(m, "pitch_0", kPed) == 0.0);
  // cyclic magnitudes: KXBB1S = 2.83 deg/in, KXAA1S = 1.60 deg/in, whatever the phase
  const Eigen::Vector2d lon(gain_deg(m, "pitch_1c", kLon), gain_deg(m, "pitch_1s", kLon));
  const Eigen::Vector2d lat(gain_deg(m, "pitch_1c", kLat), gain_deg(m, "pitch_1s", kLat));
  CHECK(lon.norm() == Approx(2.83));
  CHECK(lat.norm() == Approx(1.60));
  // the blade pitch is lowest, per inch of forward (right) stick, 9.7 deg after the advancing side
  // (after the tail): theta_1c cos psi + theta_1s sin psi is minimal at atan2(-theta_1s, -theta_1c)
  CHECK(std::atan2(-lon(1), -lon(0)) / kDeg == Approx(90.0 + 9.7));
  CHECK(std::atan2(-lat(1), -lat(0)) / kDeg == Approx(9.7));
  // mixing: collective into the cyclic (MIX_BC 0.29, MIX_AC -0.16 of THOSUM) and pedal into the
  // longitudinal cyclic (MIX_BP -0.2936 of THRSUM), in the B1S and A1S of the source
  const double c_ = std::cos(-9.7 * kDeg), s_ = std::sin(-9.7 * kDeg);
  // recover A1S and B1S per inch: theta_1c = -A cos - B sin, theta_1s = A sin - B cos
  auto a1s_b1s = [&](int input) {
    const double t1c = gain_deg(m, "pitch_1c", input), t1s = gain_deg(m, "pitch_1s", input);
    return Eigen::Vector2d(-c_ * t1c + s_ * t1s, -s_ * t1c - c_ * t1s);
  };
  CHECK(a1s_b1s(kCol)(0) == Approx(-0.16 * 1.60));
  CHECK(a1s_b1s(kCol)(1) == Approx(0.29 * 1.60));
  CHECK(a1s_b1s(kPed)(1) == Approx(-0.2936 * -5.539));
  CHECK(a1s_b1s(kLon)(1) == Approx(2.83));  // forward stick (inches from the aft end) raises B1S
  CHECK(a1s_b1s(kLat)(0) == Approx(1.60));  // right stick raises A1S
}

TEST_CASE("the travels are centred on the head travel limits, by either reference", "[rigging][mixer]") {
  const double c_ = std::cos(-9.7 * kDeg), s_ = std::sin(-9.7 * kDeg);
  enum { kLon, kLat, kCol, kPed };
  // "centred": every input at the centre of its travel gives every head angle at the centre of
  // its limits, the mixing included
  {
    const Case c = load_case("uh60a-ballin", {"mixer.rigging.travel_reference=\"centred\""});
    const MixerParameters& m = c.helicopter.mixer;
    Eigen::VectorXd mid(4);
    mid << 5.0, 5.0, 5.0, 2.69;
    const Eigen::VectorXd ctl = mixer_controls(m, mid);
    const double t1c = ctl(control_row(m, "pitch_1c")) / kDeg, t1s = ctl(control_row(m, "pitch_1s")) / kDeg;
    CHECK(ctl(control_row(m, "pitch_0")) / kDeg == Approx(17.9));    // 9.9..25.9
    CHECK(ctl(control_row(m, "theta_0TR")) / kDeg == Approx(20.5));  // 4.5..36.5
    CHECK(-c_ * t1c + s_ * t1s == Approx(0.0).margin(1e-12));        // A1S, -8..8
    CHECK(-s_ * t1c - c_ * t1s == Approx(1.9));                      // B1S, -12.5..16.3
  }
  // "collective_down" (the earlier rule): the collective full down, and the pedal at GenHel's
  // XP = 0 for B1S
  const Case c = load_case("uh60a-ballin", {"mixer.rigging.travel_reference=\"collective_down\""});
  const MixerParameters& m = c.helicopter.mixer;
  Eigen::VectorXd mid(4);
  mid << 5.0, 5.0, 0.0, 2.69;
  const Eigen::VectorXd ctl = mixer_controls(m, mid);
  CHECK(ctl(control_row(m, "pitch_0")) / kDeg == Approx(9.9));
  Eigen::VectorXd up = mid;
  up(kCol) = 10.0;
  CHECK(mixer_controls(m, up)(control_row(m, "pitch_0")) / kDeg == Approx(25.9));
  const double t1c = ctl(control_row(m, "pitch_1c")) / kDeg, t1s = ctl(control_row(m, "pitch_1s")) / kDeg;
  const double a1s = -c_ * t1c + s_ * t1s, b1s = -s_ * t1c - c_ * t1s;
  CHECK(a1s == Approx(0.0).margin(1e-12));  // the centre of +-8 deg
  // the centre of -12.5..16.3 deg, and the pedal's mixing at the pedal's centre, where GenHel's
  // XP = (20.5 - 21.9) / -5.539 in (THETTR at the centre of 4.5..36.5 deg)
  CHECK(b1s == Approx(1.9 + (-0.2936 * -5.539) * (20.5 - 21.9) / -5.539));
  CHECK(ctl(control_row(m, "theta_0TR")) / kDeg == Approx(20.5));
  // the reference moves where an input reads on its travel, not its gains
  const MixerParameters& centred =
      load_case("uh60a-ballin", {"mixer.rigging.travel_reference=\"centred\""}).helicopter.mixer;
  CHECK((centred.gain - m.gain).cwiseAbs().maxCoeff() == 0.0);
  CHECK((centred.bias - m.bias).cwiseAbs().maxCoeff() > 0.0);
}

TEST_CASE(
    "a travel reference per mixed input: uh60a-ballin's lateral stops at the head limits with the collective down",
    "[rigging][mixer]") {
  const double c_ = std::cos(-9.7 * kDeg), s_ = std::sin(-9.7 * kDeg);
  enum { kLon, kLat, kCol, kPed };
  const MixerParameters& built = load_case("uh60a-ballin").helicopter.mixer;
  const MixerParameters& centred =
      load_case("uh60a-ballin", {"mixer.rigging.travel_reference=\"centred\""}).helicopter.mixer;
  const MixerParameters& down =
      load_case("uh60a-ballin", {"mixer.rigging.travel_reference=\"collective_down\""}).helicopter.mixer;
  auto head = [&](const MixerParameters& m, const Eigen::VectorXd& x) {  // THETA0, THETTR, A1S, B1S (deg)
    const Eigen::VectorXd ctl = mixer_controls(m, x);
    const double t1c = ctl(control_row(m, "pitch_1c")) / kDeg, t1s = ctl(control_row(m, "pitch_1s")) / kDeg;
    return Eigen::Vector4d(ctl(control_row(m, "pitch_0")) / kDeg, ctl(control_row(m, "theta_0TR")) / kDeg,
                           -c_ * t1c + s_ * t1s, -s_ * t1c - c_ * t1s);
  };
  // the lateral stops give the A1S head limits with the collective full down (GenHel's XA = 0 at
  // the left stop: BIAS_A is the lower limit)
  Eigen::VectorXd x(4);
  x << 3.0, 0.0, 0.0, 1.0;
  CHECK(head(built, x)(2) == Approx(-8.0));
  x(kLat) = 10.0;
  CHECK(head(built, x)(2) == Approx(8.0));
  // at any stick position, each head angle is the one its own input's reference gives: A1S as with
  // all travels "collective_down", THETTR and B1S as with all "centred", THETA0 as with either
  for (const double lon : {0.0, 4.0, 10.0})
    for (const double col : {0.0, 6.5, 10.0}) {
      x << lon, 7.5, col, 4.0;
      const Eigen::Vector4d h = head(built, x), hc = head(centred, x), hd = head(down, x);
      CHECK(h(0) == Approx(hc(0)));
      CHECK(h(0) == Approx(hd(0)));
      CHECK(h(1) == Approx(hc(1)));
      CHECK(h(2) == Approx(hd(2)));
      CHECK(h(3) == Approx(hc(3)));
      CHECK(std::abs(h(2) - hc(2)) > 1.0);  // the lateral references differ by 0.8 in, 1.28 deg
    }
  // the gains do not depend on the references
  CHECK((built.gain - centred.gain).cwiseAbs().maxCoeff() == 0.0);
  // one input's reference alone (the others default to "collective_down")
  const MixerParameters& lat_centred =
      load_case("uh60a-ballin", {"mixer.rigging.travel_reference={lateral = \"centred\"}"}).helicopter.mixer;
  x << 2.0, 3.0, 4.0, 1.5;
  CHECK(head(lat_centred, x)(2) == Approx(head(centred, x)(2)));
  CHECK(head(lat_centred, x)(3) == Approx(head(down, x)(3)));
  CHECK(head(lat_centred, x)(1) == Approx(head(down, x)(1)));
}

TEST_CASE("rigging errors name the key", "[rigging][case_file]") {
  CHECK_THROWS_WITH(load_case("uh60a-ballin", {"mixer.rigging.travel_reference=\"middle\""}),
                    Catch::Contains("mixer.rigging.travel_reference"));
  CHECK_THROWS_WITH(load_case("uh60a-ballin", {"mixer.rigging.travel_reference={lateral = \"middle\"}"}),
                    Catch::Contains("mixer.rigging.travel_reference.lateral"));
  CHECK_THROWS_WITH(load_case("uh60a-ballin", {"mixer.rigging.travel_reference={collective = \"centred\"}"}),
                    Catch::Contains("mixer.rigging.travel_reference.collective"));
  CHECK_THROWS_WITH(load_case("uh60a-ballin", {"mixer.rigging.travel_reference=3"}),
                    Catch::Contains("mixer.rigging.travel_reference"));
  CHECK_THROWS_WITH(load_case("uh60a-ballin", {"mixer.rigging.swashplate_phase_deg=120.0"}),
                    Catch::Contains("mixer.rigging.swashplate_phase_deg"));
  CHECK_THROWS_WITH(load_case("uh60a-ballin", {"mixer.rigging.gains.KXCTH0=0.0"}),
                    Catch::Contains("mixer.rigging.gains.KXCTH0"));
  CHECK_THROWS_WITH(
      load_case("uh60a-ballin", {"mixer.inputs=[\"lateral\", \"longitudinal\", \"collective\", \"pedal\"]"}),
      Catch::Contains("mixer.inputs"));
}

TEST_CASE("the swashplate phase's sign: a forward-stick step tilts the disk forward, not sideways",
          "[rigging][physics]") {
  Eigen::VectorXd base(4), step(4);
  base << 5.0, 5.0, 6.0, 2.69;
  step = base;
  step(0) += 0.5;  // half an inch forward
  auto off_axis = [&](double phase_deg) {
    const Case c = load_case("uh60a-ballin", {"mixer.rigging.swashplate_phase_deg=" + std::to_string(phase_deg)});
    const Model model = build_model(c);
    const Eigen::Vector2d d = hover_flapping(model, c, step) - hover_flapping(model, c, base);
    // beta_1c > 0 tips the disk forward (blade up over the tail); beta_1s > 0 tips it left
    INFO("phase " << phase_deg << ": d beta_1c " << d(0) / kDeg << " deg, d beta_1s " << d(1) / kDeg << " deg");
    CHECK(d(0) > 0.0);
    return std::atan2(d(1), d(0)) / kDeg;  // azimuth error of the tilt, deg
  };
  const double none = off_axis(0.0), source = off_axis(-9.7), opposite = off_axis(9.7);
  INFO("tilt direction error: none " << none << ", -9.7 " << source << ", +9.7 " << opposite);
  CHECK(std::abs(source) < std::abs(none));
  CHECK(std::abs(source) < std::abs(opposite));
  CHECK(std::abs(source) < 5.0);
}
