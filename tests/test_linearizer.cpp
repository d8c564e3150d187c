// Linear models (linear/linearizer.h): closed-form flap roots in hover (gamma/16 damping, vacuum
// frequency with a spring), the multiblade shift of the cyclic roots by one per rev, the
// nonrotating hover model constant over azimuth and equal to its average, AD against central
// differences about the UH-60A 100 kt trim, named states with units, and selection errors.
#include "linear/frequency_response.h"
#include "linear/modes.h"
#include "linear/trim_linearization.h"
#include "io/model_from_case.h"
#include "tests/support.h"
#include "trim/trim_run.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>

using namespace rotorad;
using cd = std::complex<double>;

namespace {

constexpr double kPi = 3.14159265358979323846;

Selection flap_only() {
  Selection s;
  s.rotor_dofs = {kFlap};
  return s;
}

HelicopterParameters hover_rotor(double omega, double density, double spring) {
  HelicopterParameters p = test::simple_helicopter(3, HingeSequence::kFlpt);
  auto& r = p.rotor;
  r.omega = omega;
  r.radius = 1.0;
  r.aero.x1 = 0.0;
  r.aero.x2 = 1.0;
  r.aero.drag = {0.0, 0.0, 0.0};
  r.aero.semichord = 0.004;  // a small chord keeps the aerodynamic spring of b / R small
  p.environment.air_density = density;
  r.inflow.model = InflowModel::kNone;
  r.springs.stiffness = Eigen::Vector3d(0.0, spring, 0.0);
  return p;
}

double lock_number(const HelicopterParameters& p) {
  const auto& r = p.rotor;
  const double I = r.blade_inertia(1, 1) + r.blade_mass * r.blade_cg.x() * r.blade_cg.x();
  return p.environment.air_density * r.aero.lift_slope * 2.0 * r.aero.semichord * std::pow(r.radius, 4) / I;
}

std::vector<cd> eigenvalues(const linear::StateSpace& s) {
  std::vector<cd> out;
  for (const auto& m : linear::modes(s)) out.push_back(m.eigenvalue);
  return out;
}

// Every expected root has a computed one within tol, and the counts match.
void check_roots(const std::vector<cd>& got, std::vector<cd> expected, double tol) {
  REQUIRE(got.size() == expected.size());
  for (const cd& g : got) {
    auto best = std::min_element(expected.begin(), expected.end(),
                                 [&](const cd& a, const cd& b) { return std::abs(a - g) < std::abs(b - g); });
    INFO("root " << g << ", nearest expected " << *best);
    CHECK(std::abs(*best - g) <= tol);
    expected.erase(best);
  }
}

}  // namespace

TEST_CASE("hover flap roots: damping gamma/16 per rev, frequency one per rev", "[linear][physics]") {
  const double omega = 27.0;
  const HelicopterParameters p = hover_rotor(omega, 30.0, 0.0);
  const Model model(p);
  const double g16 = lock_number(p) / 16.0;
  INFO("Lock number " << lock_number(p));
  REQUIRE(g16 > 0.2);
  const cd root = omega * cd(-g16, std::sqrt(1.0 - g16 * g16));
  SECTION("rotating: every blade has the isolated-blade roots") {
    const linear::Linearizer lin(model, flap_only(), linear::Frame::kRotating);
    const auto s = lin.linearize(test::spinning_state(model));
    REQUIRE(s.A.rows() == 6);
    std::vector<cd> expected;
    for (int k = 0; k < 3; ++k) expected.push_back(root), expected.push_back(std::conj(root));
    check_roots(eigenvalues(s), expected, 0.01 * omega);
    for (const cd& l : eigenvalues(s)) CHECK(l.real() == Approx(-g16 * omega).epsilon(1e-9));
  }
  SECTION("nonrotating: collective unchanged, cyclic roots shifted by +-1 per rev") {
    const linear::Linearizer lin(model, flap_only(), linear::Frame::kNonrotating);
    const auto s = lin.linearize(lin.from_rotating(test::spinning_state(model)));
    const cd shift(0.0, omega);
    check_roots(eigenvalues(s),
                {root, std::conj(root), root + shift, std::conj(root + shift), root - shift, std::conj(root - shift)},
                0.01 * omega);
    for (const cd& l : eigenvalues(s)) CHECK(l.real() == Approx(-g16 * omega).epsilon(1e-9));
    CHECK(s.states[0].name == "flap_0");
    CHECK(s.states[3].name == "flap_0_dot");
    CHECK(s.states[0].unit == "rad");
    CHECK(s.states[3].frame == "nonrotating");
  }
}

TEST_CASE("vacuum flap frequency with a hinge offset and a spring", "[linear][physics]") {
  // nu^2 = 1 + e S_b / I_b + K / (I_b Omega^2), S_b and I_b the blade's first and second mass
  // moments about the flap hinge
  const double omega = 20.0;
  for (const auto& [e, K] : {std::pair{0.0, 30.0}, std::pair{0.08, 0.0}, std::pair{0.05, 12.0}}) {
    HelicopterParameters p = hover_rotor(omega, 0.0, K);
    p.rotor.first_offset = e;
    const Model model(p);
    const auto& r = p.rotor;
    const double S = r.blade_mass * r.blade_cg.x();
    const double I = r.blade_inertia(1, 1) + r.blade_mass * r.blade_cg.x() * r.blade_cg.x();
    const double nu = std::sqrt(1.0 + e * S / I + K / (I * omega * omega));
    const linear::Linearizer lin(model, flap_only(), linear::Frame::kRotating);
    const auto s = lin.linearize(test::spinning_state(model));
    std::vector<cd> expected;
    for (int k = 0; k < 3; ++k) expected.push_back(cd(0.0, nu * omega)), expected.push_back(cd(0.0, -nu * omega));
    INFO("e " << e << ", K " << K << ", nu " << nu);
    check_roots(eigenvalues(s), expected, 1e-9 * omega);
  }
}

TEST_CASE("UH-60A linear models about trim", "[linear][physics]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  auto trimmed = [&](double kt) {
    trim::FlightCondition f;
    f.speed = kt * 1.6878098571;
    auto hb = std::make_unique<trim::HarmonicBalance>(model, c.trim, f);
    const trim::TrimRun run = trim::run_trim(*hb, {});
    REQUIRE(run.converged());
    return std::make_pair(std::move(hb), run.result.V);
  };
  const linear::Linearizer nonrot(model, c.linearization.selection, linear::Frame::kNonrotating);
  const linear::Linearizer rot(model, c.linearization.selection, linear::Frame::kRotating);

  SECTION("100 kt: AD and central differences agree to difference accuracy") {
    const auto [hb, V] = trimmed(100.0);
    const auto ad = linear::linearize_trim(nonrot, *hb, V, 0.2);
    const auto fd = linear::linearize_trim(nonrot, *hb, V, 0.2, linear::Derivatives::kCentralDifference, 1e-6);
    for (const auto* m : {&ad.A, &ad.B}) REQUIRE(m->allFinite());
    const double scale_a = ad.A.cwiseAbs().maxCoeff(), scale_b = ad.B.cwiseAbs().maxCoeff();
    CHECK((ad.A - fd.A).cwiseAbs().maxCoeff() <= 1e-5 * scale_a);
    CHECK((ad.B - fd.B).cwiseAbs().maxCoeff() <= 1e-5 * scale_b);
    CHECK((ad.C - fd.C).cwiseAbs().maxCoeff() <= 1e-5 * (1.0 + ad.C.cwiseAbs().maxCoeff()));
    // names: the seed's state order with units in ft, s
    CHECK(linear::index_of(ad.states, "flap_1c") >= 0);
    CHECK(linear::index_of(ad.states, "R_mx_dot") >= 0);
    CHECK(ad.states[linear::index_of(ad.states, "R_mx_dot")].unit == "ft/s");
    CHECK(linear::index_of(ad.inputs, "pitch_1s") >= 0);
    CHECK(linear::index_of(ad.outputs, "q") >= 0);
  }
}

TEST_CASE("axisymmetric hover: the nonrotating model is constant over azimuth", "[linear][physics][symmetry]") {
  // Bousman's gimballed rotor in hover trims with no cyclic motion (test_harmonic_balance.cpp),
  // so in multiblade coordinates nothing depends on the azimuth. (The UH-60A's hover trim has
  // cyclic pitch, a shaft tilt and a lag damper geometry that make its model slightly periodic.)
  const Case c = load_case("bousman");
  const Model model = build_model(c);
  const trim::HarmonicBalance hb(model, c.trim, trim::FlightCondition{});
  const trim::TrimRun run = trim::run_trim(hb, {});
  REQUIRE(run.converged());
  const linear::Linearizer lin(model, c.linearization.selection, linear::Frame::kNonrotating);
  const auto a = linear::linearize_trim(lin, hb, run.result.V, 0.0);
  const auto scale = a.A.cwiseAbs().maxCoeff();
  for (const double psi : {0.37, 1.1, 2.0}) {
    const auto b = linear::linearize_trim(lin, hb, run.result.V, psi);
    CHECK((a.A - b.A).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    CHECK((a.B - b.B).cwiseAbs().maxCoeff() <= 1e-9 * a.B.cwiseAbs().maxCoeff());
    CHECK((a.C - b.C).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + a.C.cwiseAbs().maxCoeff()));
  }
  const auto avg = linear::averaged_model(lin, hb, run.result.V, c.linearization.azimuth_points);
  CHECK((avg.A - a.A).cwiseAbs().maxCoeff() <= 1e-9 * scale);
  CHECK(std::isnan(avg.azimuth));
  // while the rotating model of the same trim does depend on the azimuth (fuselage coupling)
  const linear::Linearizer rot(model, c.linearization.selection, linear::Frame::kRotating);
  const auto ra = linear::linearize_trim(rot, hb, run.result.V, 0.0),
             rb = linear::linearize_trim(rot, hb, run.result.V, 0.37);
  CHECK((ra.A - rb.A).cwiseAbs().maxCoeff() > 1e-6 * ra.A.cwiseAbs().maxCoeff());
}

TEST_CASE("selections that are not state-space models are refused", "[linear]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  Selection s = c.linearization.selection;
  s.fixed_rate_dofs = {kThetaY};  // theta_x and theta_z displacements without rates
  CHECK_THROWS_WITH(linear::Linearizer(model, s, linear::Frame::kNonrotating), Catch::Contains("without its rate"));
  s = c.linearization.selection;
  s.fixed_equations.pop_back();
  CHECK_THROWS_WITH(linear::Linearizer(model, s, linear::Frame::kNonrotating), Catch::Contains("equations"));
  s = c.linearization.selection;
  s.rotor_dofs.push_back(kTorsion);  // the UH-60A data have no torsional inertia
  const linear::Linearizer lin(model, s, linear::Frame::kNonrotating);
  CHECK_THROWS_WITH(lin.linearize(lin.from_rotating(rest_state(model))), Catch::Contains("singular"));
}

TEST_CASE("frequency response of a known system", "[linear]") {
  // a lightly damped second-order system x'' + 2 z w x' + w^2 x = u, output x
  linear::StateSpace s;
  const double w = 2.0, z = 0.1;
  s.A.resize(2, 2);
  s.A << 0.0, 1.0, -w * w, -2.0 * z * w;
  s.B = Eigen::Vector2d(0.0, 1.0);
  s.C = Eigen::RowVector2d(1.0, 0.0);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  s.states = {{"x", "m", "body"}, {"x_dot", "m/s", "body"}};
  s.inputs = {{"u", "N", "control"}};
  s.outputs = {{"x", "m", "body"}};
  const auto omega = linear::log_frequencies(0.01, 100.0, 401);
  const auto fr = linear::frequency_response(s, "u", "x", omega);
  for (size_t k = 0; k < omega.size(); ++k) {
    const cd h = 1.0 / cd(w * w - omega[k] * omega[k], 2.0 * z * w * omega[k]);
    CHECK(fr.magnitude_db[k] == Approx(20.0 * std::log10(std::abs(h))).margin(1e-9));
    CHECK(fr.phase_deg[k] == Approx(std::arg(h) * 180.0 / kPi).margin(1e-7));  // 0 to -180, no wrap
  }
  CHECK(fr.phase_deg.back() < -179.0);
  CHECK_THROWS_WITH(linear::frequency_response(s, "u", "y", omega), Catch::Contains("no output y"));
}
