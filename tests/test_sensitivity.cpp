// Parameter sensitivities (analysis/sensitivity.h): the eigenvalue-derivative formula on matrices
// with known eigenvalues, closed forms through the whole chain (hover flap damping against air
// density, vacuum lag frequency against the lag spring, momentum inflow against weight), and the
// total derivatives against central differences of whole re-trims and re-linearizations.
#include "ad/second_order.h"
#include "analysis/sensitivity.h"
#include "core/fuselage_aero.h"
#include "core/section_aero_greenberg.h"
#include "io/case_parameter.h"
#include "io/matrix_export.h"
#include "io/model_from_case.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <nlohmann/json.hpp>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <limits>

using namespace rotorad;

namespace {

using cd = std::complex<double>;

// A programmatic parameter: rebuild the case with `set` applied.
template <class Set>
analysis::CaseParameter parameter(const Case& c, const std::string& name, double value, Set set) {
  analysis::CaseParameter p;
  p.name = name;
  p.value = value;
  p.rebuild = [c, set](double v) {
    analysis::RebuiltCase r;
    r.c = c;
    set(r.c.helicopter, v);
    r.model = std::make_shared<const Model>(r.c.helicopter);
    return r;
  };
  return p;
}

// An isolated rotor (fuselage clamped) of `blades` blades with only the rotor DOF `dof` in the
// trim and the linear model.
Case isolated_rotor(int blades, int dof) {
  Case c;
  c.source = "test";
  c.helicopter = test::simple_helicopter(blades, HingeSequence::kFlpt);
  c.trim.selection.rotor_dofs = {dof};
  c.trim.harmonics = 2;
  c.trim.azimuth_points = 12;
  c.linearization.selection.rotor_dofs = {dof};
  c.linearization.azimuth_points = 6;
  return c;
}

// The case keys as parameters the model carries as AD inputs (required), and the same with their
// coefficient unmarked, so that the sensitivities difference them.
std::pair<std::vector<analysis::CaseParameter>, std::vector<analysis::CaseParameter>> seeded_and_differenced(
    const std::string& name, const std::shared_ptr<const Model>& model, const std::vector<std::string>& keys) {
  std::vector<analysis::CaseParameter> params, differenced;
  for (const auto& k : keys) {
    params.push_back(case_parameter(name, {}, k, model));
    INFO(k);
    REQUIRE(params.back().coefficient);
    REQUIRE(ad::can_seed(*model, *params.back().coefficient));
    differenced.push_back(params.back());
    differenced.back().coefficient.reset();
  }
  return {params, differenced};
}

cd nearest(const Eigen::VectorXcd& v, cd z) {
  cd best = v(0);
  for (Eigen::Index i = 1; i < v.size(); ++i)
    if (std::abs(v(i) - z) < std::abs(best - z)) best = v(i);
  return best;
}

}  // namespace

TEST_CASE("eigenvalue derivatives of a damped oscillator match the closed form", "[sensitivity][linear]") {
  // x'' + c x' + k x = 0: lambda = (-c +- sqrt(c^2 - 4k)) / 2, d lambda/dk = -+ 1/sqrt(c^2 - 4k)
  const double k = 4.0, c = 0.6;
  Eigen::MatrixXd A(2, 2), dA(2, 2);
  A << 0.0, 1.0, -k, -c;
  dA << 0.0, 0.0, -1.0, 0.0;
  const auto e = linear::eigen_decomposition(A);
  REQUIRE(e.simple[0]);
  REQUIRE(e.simple[1]);
  const Eigen::VectorXcd dl = linear::eigenvalue_derivatives(e, dA);
  const cd s = std::sqrt(cd(c * c - 4.0 * k));
  for (int i = 0; i < 2; ++i) {
    const cd l = e.eigenvalues(i);
    const cd expected = std::abs(l - (-c + s) / 2.0) < 1e-12 ? -1.0 / s : 1.0 / s;
    CHECK(std::abs(dl(i) - expected) < 1e-13);
    // frequency^2 = k: d|lambda|/dk = 1/(2 sqrt k); damping ratio c/(2 sqrt k): d zeta/dk = -c/(4 k^1.5)
    CHECK(linear::frequency_derivative(l, dl(i)) == Approx(0.5 / std::sqrt(k)).epsilon(1e-12));
    CHECK(linear::damping_derivative(l, dl(i)) == Approx(-c / (4.0 * std::pow(k, 1.5))).epsilon(1e-12));
  }
}

TEST_CASE("a defective eigenvalue is refused; a semisimple group has the group's derivatives",
          "[sensitivity][linear]") {
  Eigen::MatrixXd jordan(2, 2), repeated = Eigen::MatrixXd::Identity(3, 3), dA = Eigen::MatrixXd::Ones(3, 3);
  jordan << -1.0, 1.0, 0.0, -1.0;
  repeated(2, 2) = 2.0;
  const auto ej = linear::eigen_decomposition(jordan);
  CHECK_FALSE(ej.simple[0]);
  CHECK_FALSE(ej.semisimple[0]);  // one eigenvector for the double eigenvalue: defective
  CHECK(std::isnan(linear::eigenvalue_derivatives(ej, dA.topLeftCorner(2, 2))(0).real()));
  CHECK(ej.reason[0].find("defective") != std::string::npos);
  const auto er = linear::eigen_decomposition(repeated);
  CHECK_FALSE(er.simple[0]);  // 1, 1: semisimple (two eigenvectors)
  REQUIRE(er.semisimple[0]);
  REQUIRE(er.semisimple[1]);
  CHECK(er.group[0] == std::vector<Eigen::Index>{0, 1});
  REQUIRE(er.simple[2]);  // 2 is simple: its derivative is w^H dA v = 1
  const Eigen::VectorXcd d = linear::eigenvalue_derivatives(er, dA);
  CHECK(d(2).real() == Approx(1.0).epsilon(1e-14));
  // the group along dA: the eigenvalues of dA's top-left block ones(2, 2), 0 and 2, ascending
  CHECK(std::abs(d(0) - 0.0) < 1e-14);
  CHECK(std::abs(d(1) - 2.0) < 1e-14);
  // against the split of the perturbed eigenvalues: 1 + h mu_k + O(h^2)
  const double h = 1e-7;
  const auto ep = linear::eigen_decomposition(repeated + h * dA);
  std::vector<double> split;
  for (Eigen::Index i = 0; i < 3; ++i)
    if (std::abs(ep.eigenvalues(i) - 1.0) < 0.1) split.push_back((ep.eigenvalues(i).real() - 1.0) / h);
  std::sort(split.begin(), split.end());
  REQUIRE(split.size() == 2);
  CHECK(split[0] == Approx(d(0).real()).margin(1e-5));
  CHECK(split[1] == Approx(d(1).real()).margin(1e-5));
  // a complex semisimple pair group (a rotation block twice): the group's derivatives match the split
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(4, 4), dR(4, 4);
  R << 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0;
  dR << 0.3, -0.2, 0.1, 0.5, 0.2, 0.1, -0.4, 0.3, 0.7, -0.1, 0.2, 0.6, -0.3, 0.4, 0.5, -0.2;
  const auto e4 = linear::eigen_decomposition(R);
  const Eigen::VectorXcd d4 = linear::eigenvalue_derivatives(e4, dR);
  const auto e4p = linear::eigen_decomposition(R + h * dR);
  for (Eigen::Index i = 0; i < 4; ++i) {
    REQUIRE(e4.semisimple[static_cast<size_t>(i)]);
    // some member of the perturbed split matches each group derivative
    double best = 1e300;
    for (Eigen::Index j = 0; j < 4; ++j)
      best = std::min(best, std::abs((e4p.eigenvalues(j) - e4.eigenvalues(i)) / h - d4(i)));
    CHECK(best < 1e-5);
  }
}

TEST_CASE("hover flap eigenvalues: d Re(lambda)/d rho = -gamma Omega / (16 rho)", "[sensitivity][physics]") {
  // flap only, e = 0, no spring, zero pitch and inflow: every flap eigenvalue of the three-blade
  // rotor in nonrotating coordinates has the real part -gamma Omega/16, linear in rho
  Case c = isolated_rotor(3, kFlap);
  auto& r = c.helicopter.rotor;
  r.omega = 27.0;
  r.aero.drag = {0.0, 0.0, 0.0};
  r.aero.semichord = 0.02;
  c.helicopter.environment.air_density = 3.0;
  const Model model(c.helicopter);
  const double rho = c.helicopter.environment.air_density;
  const auto p = parameter(c, "environment.air_density", rho,
                           [](HelicopterParameters& h, double v) { h.environment.air_density = v; });
  analysis::SensitivityOptions o;
  const analysis::SensitivityResult s = analysis::sensitivity(c, model, {p}, o);
  REQUIRE(s.eigenvalue_sensitivity);
  const auto& es = *s.eigenvalue_sensitivity;
  REQUIRE(es.decomposition.eigenvalues.size() == 6);
  const double I_beta = r.blade_inertia(1, 1) + r.blade_mass * r.blade_cg.x() * r.blade_cg.x();
  const double gamma = rho * r.aero.lift_slope * 2.0 * r.aero.semichord * std::pow(r.radius, 4) / I_beta;
  for (Eigen::Index i = 0; i < 6; ++i) {
    INFO("eigenvalue " << es.decomposition.eigenvalues(i));
    REQUIRE(es.decomposition.simple[static_cast<size_t>(i)]);
    CHECK(es.decomposition.eigenvalues(i).real() / r.omega == Approx(-gamma / 16.0).epsilon(1e-9));
    CHECK(es.d_dp(i, 0).real() / r.omega == Approx(-gamma / (16.0 * rho)).epsilon(1e-8));
  }
  // the trim does not move: the flap stays zero at any density
  CHECK(s.trim_sensitivity.d_dp.cwiseAbs().maxCoeff() < 1e-12);
  // the density as an AD input: the same closed form, without the differences' truncation
  auto seeded = p;
  seeded.coefficient = ad::ModelCoefficient::kAirDensity;
  REQUIRE(ad::can_seed(model, *seeded.coefficient));
  const analysis::SensitivityResult a = analysis::sensitivity(c, model, {seeded}, o);
  CHECK(a.parameters[0].partials == "ad");
  CHECK(a.parameters[0].linear == (ad::has_second_order() ? "ad" : "difference"));
  CHECK(a.model_rebuilds == 0);
  const auto& ea = *a.eigenvalue_sensitivity;
  for (Eigen::Index i = 0; i < 6; ++i) {
    INFO("eigenvalue " << ea.decomposition.eigenvalues(i));
    CHECK(ea.d_dp(i, 0).real() / r.omega ==
          Approx(-gamma / (16.0 * rho)).epsilon(ad::has_second_order() ? 1e-11 : 1e-8));
  }
}

TEST_CASE("identical blades in the rotating frame: each repeated flap root's group has -gamma Omega / (16 rho)",
          "[sensitivity][physics]") {
  // the hover rotor of the test above in rotating coordinates: three identical blades give each
  // flap eigenvalue three times (semisimple: one eigenvector per blade); every derivative of the
  // group is d Re(lambda)/d rho = -gamma Omega / (16 rho) (refused as "not differentiable" before)
  Case c = isolated_rotor(3, kFlap);
  auto& r = c.helicopter.rotor;
  r.omega = 27.0;
  r.aero.drag = {0.0, 0.0, 0.0};
  r.aero.semichord = 0.02;
  c.helicopter.environment.air_density = 3.0;
  const Model model(c.helicopter);
  const double rho = c.helicopter.environment.air_density;
  auto p = parameter(c, "environment.air_density", rho,
                     [](HelicopterParameters& h, double v) { h.environment.air_density = v; });
  const double I_beta = r.blade_inertia(1, 1) + r.blade_mass * r.blade_cg.x() * r.blade_cg.x();
  const double gamma = rho * r.aero.lift_slope * 2.0 * r.aero.semichord * std::pow(r.radius, 4) / I_beta;
  analysis::SensitivityOptions o;
  o.linearize.frame = linear::Frame::kRotating;
  for (const bool seeded : {false, true}) {  // differenced dA, and the second-order forms
    INFO((seeded ? "seeded" : "differenced"));
    if (seeded) p.coefficient = ad::ModelCoefficient::kAirDensity;
    const analysis::SensitivityResult s = analysis::sensitivity(c, model, {p}, o);
    const auto& es = *s.eigenvalue_sensitivity;
    REQUIRE(es.decomposition.eigenvalues.size() == 6);
    for (Eigen::Index i = 0; i < 6; ++i) {
      INFO("eigenvalue " << es.decomposition.eigenvalues(i));
      REQUIRE(es.decomposition.semisimple[static_cast<size_t>(i)]);
      CHECK(es.decomposition.group[static_cast<size_t>(i)].size() == 3);
      CHECK(es.d_dp(i, 0).real() / r.omega == Approx(-gamma / (16.0 * rho)).epsilon(1e-7));
    }
  }
}

TEST_CASE("vacuum lag frequency: d(nu^2)/dK = 1/(I Omega^2)", "[sensitivity][physics]") {
  // one blade (rotating coordinates, no repeated roots), lag only, no air: lambda = +- i nu Omega
  Case c = isolated_rotor(1, kLag);
  auto& r = c.helicopter.rotor;
  r.omega = 20.0;
  r.first_offset = 0.05;
  r.springs.stiffness = Vec3d(0.0, 0.0, 30.0);
  const Model model(c.helicopter);
  const auto p = parameter(c, "rotor.springs.stiffness[2]", r.springs.stiffness(2),
                           [](HelicopterParameters& h, double v) { h.rotor.springs.stiffness(2) = v; });
  analysis::SensitivityOptions o;
  o.linearize.frame = linear::Frame::kRotating;
  const analysis::SensitivityResult s = analysis::sensitivity(c, model, {p}, o);
  const auto& es = *s.eigenvalue_sensitivity;
  REQUIRE(es.decomposition.eigenvalues.size() == 2);
  const double I_lag = r.blade_inertia(2, 2) + r.blade_mass * r.blade_cg.x() * r.blade_cg.x();
  for (Eigen::Index i = 0; i < 2; ++i) {
    const cd l = es.decomposition.eigenvalues(i);
    CHECK(std::abs(l.real()) < 1e-10);
    // nu^2 Omega^2 = |lambda|^2: d(nu^2)/dK = 2 |lambda| d|lambda|/dK / Omega^2
    const double dnu2 = 2.0 * std::abs(l) * es.frequency_d_dp(i, 0) / (r.omega * r.omega);
    CHECK(dnu2 == Approx(1.0 / (I_lag * r.omega * r.omega)).epsilon(1e-8));
  }
}

TEST_CASE("a parameter at the bound of its range is differenced on its one open side", "[sensitivity][physics]") {
  // the lag spring at K = 0, whose case refuses K < 0 (as the loader does for a negative
  // stiffness): the forward scheme still gives d(nu^2)/dK = 1/(I Omega^2)
  Case c = isolated_rotor(1, kLag);
  auto& r = c.helicopter.rotor;
  r.omega = 20.0;
  r.first_offset = 0.05;
  const Model model(c.helicopter);
  auto p = parameter(c, "rotor.springs.stiffness[2]", 0.0,
                     [](HelicopterParameters& h, double v) { h.rotor.springs.stiffness(2) = v; });
  const auto unbounded = p.rebuild;
  p.rebuild = [unbounded](double v) {
    if (v < 0.0) throw CaseError("test", "rotor.springs.stiffness[2]", "must be >= 0");
    return unbounded(v);
  };
  analysis::SensitivityOptions o;
  o.linearize.frame = linear::Frame::kRotating;
  const analysis::SensitivityResult s = analysis::sensitivity(c, model, {p}, o);
  REQUIRE(s.parameters[0].scheme == "forward");
  CHECK(s.model_rebuilds == 3);  // the nominal point is not rebuilt
  const auto& es = *s.eigenvalue_sensitivity;
  const double I_lag = r.blade_inertia(2, 2) + r.blade_mass * r.blade_cg.x() * r.blade_cg.x();
  for (Eigen::Index i = 0; i < 2; ++i) {
    const double dnu2 = 2.0 * std::abs(es.decomposition.eigenvalues(i)) * es.frequency_d_dp(i, 0) / (r.omega * r.omega);
    CHECK(dnu2 == Approx(1.0 / (I_lag * r.omega * r.omega)).epsilon(1e-7));
  }
  // refused on both sides: the case's error, naming the key
  p.rebuild = [](double) -> analysis::RebuiltCase { throw CaseError("test", "rotor.springs.stiffness[2]", "frozen"); };
  CHECK_THROWS_AS(analysis::sensitivity(c, model, {p}, o), CaseError);
}

TEST_CASE("a parameter that changes the linear model's states is refused, naming it", "[sensitivity]") {
  const Case c = load_case("uh60a");
  const auto model = std::make_shared<const Model>(build_model(c, ModelBuildOptions{DownwashCache::kReadOnly}));
  REQUIRE_FALSE(c.linearization.selection.augmented.empty());
  analysis::CaseParameter p;
  p.name = "custom.inflow_states";
  p.value = 1.0;
  p.rebuild = [c, model](double v) {  // the same model and trim; above 1 the inflow states leave the linear model
    Case moved = c;
    if (v > 1.0) moved.linearization.selection.augmented.clear();
    return analysis::RebuiltCase{moved, model};
  };
  analysis::SensitivityOptions o;
  o.linearize.trim.flight.speed_kt = 60.0;
  for (const auto of : {analysis::SensitivityOf::kEigenvalues, analysis::SensitivityOf::kLinear}) {
    o.of = of;
    INFO(rotorad::to_string(of));
    try {
      analysis::sensitivity(c, *model, {p}, o);
      FAIL("no error");
    } catch (const OptionError& e) {
      CHECK_THAT(e.what(), Catch::Contains("custom.inflow_states") && Catch::Contains("states"));
    }
  }
  // and with the states kept it goes through (the check can pass)
  p.rebuild = [c, model](double) { return analysis::RebuiltCase{c, model}; };
  o.of = analysis::SensitivityOf::kEigenvalues;
  CHECK_NOTHROW(analysis::sensitivity(c, *model, {p}, o));
}

TEST_CASE("hover inflow follows momentum theory: d lambda_0 = d C_T / (4 lambda_0)", "[sensitivity][physics]") {
  const std::string name = "uh60a";
  const Case c = load_case(name);
  const Model model = build_model(c, ModelBuildOptions{DownwashCache::kReadOnly});
  analysis::SensitivityOptions o;
  o.of = analysis::SensitivityOf::kTrim;
  o.linearize.trim.tolerance = 1e-11;
  const auto s = analysis::sensitivity(c, model, {case_parameter(name, {}, "fuselage.mass")}, o);
  const auto& ts = s.trim_sensitivity;
  const auto at = [&](const std::string& n) {
    for (size_t i = 0; i < ts.outputs.size(); ++i)
      if (ts.outputs[i] == n) return static_cast<Eigen::Index>(i);
    FAIL("no output " << n);
    return Eigen::Index{-1};
  };
  const double l0 = ts.output_values(at("lambda_0")), ct = ts.output_values(at("thrust_coefficient"));
  // steady Pitt/Peters in hover is momentum theory, lambda_0 = sqrt(C_T/2)
  REQUIRE(l0 == Approx(std::sqrt(ct / 2.0)).epsilon(1e-6));
  const double dl0 = ts.outputs_d_dp(at("lambda_0"), 0), dct = ts.outputs_d_dp(at("thrust_coefficient"), 0);
  CHECK(dct > 0.0);
  // (the outputs of a seeded parameter are exact: 1e-12 in the run that set this bound, where the
  // differences along the tangent needed 1e-6)
  CHECK(dl0 == Approx(dct / (4.0 * l0)).epsilon(1e-10));
}

TEST_CASE("total derivatives agree with central differences of re-trims and re-linearizations", "[sensitivity]") {
  const std::string name = "uh60a";
  const Case c = load_case(name);
  const Model model = build_model(c, ModelBuildOptions{DownwashCache::kReadOnly});
  analysis::SensitivityOptions o;
  o.linearize.trim.flight.speed_kt = 100.0;
  o.linearize.trim.tolerance = 1e-12;
  o.linearize.reduce = analysis::Reduction::kBody8;
  const std::vector<std::string> keys{"fuselage.cg.station", "rotor.blade.mass", "tail.surfaces[0].area"};
  std::vector<analysis::CaseParameter> params;
  for (const auto& k : keys) params.push_back(case_parameter(name, {}, k));
  const auto s = analysis::sensitivity(c, model, params, o);
  const auto& es = *s.eigenvalue_sensitivity;
  CHECK(!s.linear_sensitivity);  // the eigenvalues' derivatives only: dA/dp is --of linear's
  o.of = analysis::SensitivityOf::kLinear;
  const auto s_linear = analysis::sensitivity(c, model, params, o);
  for (size_t k = 0; k < keys.size(); ++k) {
    const double h = 1e-4 * std::abs(params[k].value);
    std::array<analysis::LinearModel, 2> lm;
    for (int side = 0; side < 2; ++side) {
      const auto rc = params[k].rebuild(params[k].value + (side == 0 ? h : -h));
      lm[side] = analysis::linearize(rc.c, *rc.model, o.linearize);
    }
    INFO(keys[k]);
    // the trim's unknowns
    const Eigen::VectorXd fd_V = (lm[0].trim.result.V - lm[1].trim.result.V) / (2.0 * h);
    const double scale_V = std::max(fd_V.cwiseAbs().maxCoeff(), 1e-12);
    CHECK((fd_V - s.trim_sensitivity.d_dp.col(static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff() / scale_V < 1e-5);
    // dA/dp of the body model
    const Eigen::MatrixXd fd_A = (lm[0].model.A - lm[1].model.A) / (2.0 * h);
    const Eigen::MatrixXd& dA = s_linear.linear_sensitivity->A[k];
    CHECK((fd_A - dA).cwiseAbs().maxCoeff() / fd_A.cwiseAbs().maxCoeff() < 1e-5);
    // every simple eigenvalue
    Eigen::VectorXcd plus(lm[0].modes.size()), minus(lm[1].modes.size());
    for (size_t i = 0; i < lm[0].modes.size(); ++i) plus(static_cast<Eigen::Index>(i)) = lm[0].modes[i].eigenvalue;
    for (size_t i = 0; i < lm[1].modes.size(); ++i) minus(static_cast<Eigen::Index>(i)) = lm[1].modes[i].eigenvalue;
    for (Eigen::Index i = 0; i < es.decomposition.eigenvalues.size(); ++i) {
      const cd l = es.decomposition.eigenvalues(i);
      const cd fd = (nearest(plus, l) - nearest(minus, l)) / (2.0 * h);
      INFO("eigenvalue " << l << ": fd " << fd << ", sensitivity " << es.d_dp(i, static_cast<Eigen::Index>(k)));
      CHECK(std::abs(fd - es.d_dp(i, static_cast<Eigen::Index>(k))) <= 1e-5 * std::max(std::abs(fd), 1e-3));
    }
  }
}

TEST_CASE("case keys as parameters: numeric keys by name, clear errors for the rest", "[sensitivity][io]") {
  CHECK(case_number("uh60a", {}, "fuselage.cg.station") == Approx(29.583));
  CHECK(case_number("uh60a", {"fuselage.cg.station=30.5"}, "fuselage.cg.station") == 30.5);
  CHECK(case_number("uh60a", {}, "tail.surfaces[0].area") > 0.0);
  const auto reason = [](const std::string& key) {
    try {
      case_number("uh60a", {}, key);
    } catch (const CaseError& e) {
      CHECK(e.key() == key);
      return e.reason();
    }
    return std::string("(no error)");
  };
  CHECK(reason("rotor.blade.nonsense").find("not in the case") != std::string::npos);
  CHECK(reason("case.name").find("a string") != std::string::npos);
  CHECK(reason("rotor.aero.drag").find("an array") != std::string::npos);
  CHECK(reason("tail.surfaces[9].area").find("out of range") != std::string::npos);
  CHECK(reason("rotor..mass").find("invalid key path") != std::string::npos);
  // a count is not a continuous parameter: the case refuses the perturbed value, naming the key
  const auto blades = case_parameter("uh60a", {}, "rotor.blades");
  try {
    blades.rebuild(blades.value * 1.001);
    FAIL("a fractional blade count was accepted");
  } catch (const CaseError& e) {
    CHECK(e.key() == "rotor.blades");
  }
}

TEST_CASE("rotorad sensitivity: ranked table, JSON, files and exit codes", "[sensitivity][cli]") {
  const auto ok = test::run_cli(
      "sensitivity uh60a --speed 100 --reduce body8 --param environment.air_density "
      "--param fuselage.cg.station --json");
  REQUIRE(ok.exit_code == 0);
  const auto j = nlohmann::json::parse(ok.output);
  CHECK(j["of"] == "eigenvalues");
  CHECK(j["parameters"].size() == 2);
  CHECK(j["eigenvalues"].size() == 8);
  CHECK(j["linear"]["A"].size() == 8);
  CHECK(!j["linear"].contains("derivatives"));  // (dA/dp: --of linear)
  const auto with_derivatives = test::run_cli(
      "sensitivity uh60a --speed 100 --reduce body8 --of linear "
      "--param fuselage.cg.station --json");
  REQUIRE(with_derivatives.exit_code == 0);
  CHECK(nlohmann::json::parse(with_derivatives.output)["linear"]["derivatives"].size() == 1);
  const auto table = test::run_cli("sensitivity uh60a --speed 100 --reduce body8 --param fuselage.cg.station");
  CHECK(table.exit_code == 0);
  CHECK(table.output.find("p dlambda/dp") != std::string::npos);
  const std::string dir = test::write_temp_file("sens.keep", "");
  for (const char* ext : {".mat", ".csv", ".json"}) {
    const std::string out = dir + ext;
    CHECK(test::run_cli("sensitivity uh60a --speed 60 --of trim --param fuselage.mass --out " + out).exit_code == 0);
    CHECK(std::filesystem::exists(out));
    CHECK(std::filesystem::file_size(out) > 100);
  }
  // the .mat file holds the named matrices with the shapes the page documents
  const ExportSet mat = read_mat(dir + ".mat");
  const auto find = [&](const std::string& n) -> const Eigen::MatrixXd* {
    for (const auto& [name, m] : mat.matrices)
      if (name == n) return &m;
    return nullptr;
  };
  REQUIRE(find("dV_dp"));
  CHECK(find("dV_dp")->cols() == 1);
  REQUIRE(find("parameter_values"));
  CHECK((*find("parameter_values"))(0, 0) == Approx(492.13));
  CHECK(test::run_cli("sensitivity uh60a --param fuselage.mass --relative-step 0.5").exit_code == 2);
  const auto bad = test::run_cli("sensitivity uh60a --param rotor.nonsense");
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("rotor.nonsense") != std::string::npos);
  CHECK(test::run_cli("sensitivity uh60a --param name").exit_code == 2);
  CHECK(test::run_cli("sensitivity uh60a --param fuselage.mass --objective power").exit_code == 2);
  // a trim that does not converge gives no sensitivities
  CHECK(test::run_cli("sensitivity uh60a --speed 400 --max-iterations 20 --param fuselage.mass").exit_code == 1);
}

TEST_CASE("model partials dE/dp: the flap damping moment is linear in the air density", "[sensitivity][model]") {
  // at a state with a flap rate and no other motion, the flap equation's aerodynamic part is
  // proportional to rho: dE/drho = E_aero / rho, and E at rho = 0 carries no aerodynamic part
  Case c = isolated_rotor(3, kFlap);
  c.helicopter.environment.air_density = 2.0;
  c.helicopter.rotor.aero.drag = {0.0, 0.0, 0.0};
  const Model model(c.helicopter);
  const Layout& L = model.layout();
  Eigen::VectorXd X = test::spinning_state(model);
  X(L.rd() + L.blade_index(kFlap, 0)) = 0.3;
  const auto p = parameter(c, "environment.air_density", 2.0,
                           [](HelicopterParameters& h, double v) { h.environment.air_density = v; });
  const auto m = analysis::model_sensitivity(model, {p}, X, Representation{});
  Eigen::VectorXd E(L.size_e()), Y(L.size_y()), E0(L.size_e()), Y0(L.size_y());
  evaluate<double>(model, Representation{}, X, E, Y);
  HelicopterParameters vacuum = c.helicopter;
  vacuum.environment.air_density = 0.0;
  evaluate<double>(Model(vacuum), Representation{}, X, E0, Y0);
  const int i = L.blade_index(kFlap, 0);
  REQUIRE(std::abs(E(i) - E0(i)) > 1e-3);
  CHECK(m.dE_dp(i, 0) == Approx((E(i) - E0(i)) / 2.0).epsilon(1e-10));
  CHECK_THROWS_AS(analysis::model_sensitivity(model, {p}, X, Representation{}, 0.5), OptionError);
}

TEST_CASE("--of model: the UH-60A's blade loads at its 100 kt trim state are linear in the air density",
          "[sensitivity][model]") {
  // With the state held (the inflow states too), the blades' aerodynamic loads are proportional to
  // rho and nothing else in their equations depends on it (C_T, and so the inflow equations, is
  // rho-free at fixed loads per rho), so the rotor and inflow rows are affine in rho:
  // rho dE/drho = E(2 rho) - E(rho) exactly. The fixed-DOF rows are not: the quasi-static tail
  // rotor's flapping follows its Lock number; they are checked against central differences.
  const Case c = load_case("uh60a");
  const auto model = std::make_shared<const Model>(build_model(c));
  analysis::SensitivityOptions o;
  o.of = analysis::SensitivityOf::kModel;
  o.linearize.trim.flight.speed_kt = 100.0;
  o.linearize.azimuth_deg = 30.0;
  const auto density = case_parameter("uh60a", {}, "environment.air_density", model);
  const auto s = analysis::sensitivity(c, *model, {density}, o);
  REQUIRE(s.model_partials);
  CHECK(s.parameters[0].partials == "ad");  // the density is seeded (Model::seeded_value)
  const auto& mp = *s.model_partials;
  CHECK(mp.azimuth_deg == 30.0);
  CHECK(mp.equations.size() == static_cast<size_t>(mp.dE_dp.rows()));
  CHECK(mp.outputs.size() == static_cast<size_t>(mp.dY_dp.rows()));
  CHECK(mp.inputs.size() == static_cast<size_t>(mp.X.size()));
  CHECK_FALSE(s.linear);  // the model's partials and the trim's, no linear model
  const double rho = density.value;
  const Layout& L = model->layout();
  const auto E_at = [&](double value) {
    Eigen::VectorXd E(L.size_e()), Y(L.size_y());
    evaluate<double>(*density.rebuild(value).model, trim::HarmonicBalance::representation(), mp.X, E, Y);
    return E;
  };
  const Eigen::VectorXd dE = E_at(2.0 * rho) - mp.E;
  double blade_max = 0.0;
  for (int i = 0; i < L.size_e(); ++i) {
    const bool blade_or_inflow = i < L.nr || i >= L.nr + L.nf;  // E = (r_eq, f_eq, x_eq)
    INFO(mp.equations[static_cast<size_t>(i)]);
    if (blade_or_inflow) {
      blade_max = std::max(blade_max, std::abs(rho * mp.dE_dp(i, 0)));
      CHECK(std::abs(rho * mp.dE_dp(i, 0) - dE(i)) <= 1e-9 * (1.0 + std::abs(dE(i))));
    }
  }
  CHECK(blade_max > 1e4);  // the blades' aerodynamic flap moments
  const double h = 1e-4 * rho;
  const Eigen::VectorXd central = (E_at(rho + h) - E_at(rho - h)) / (2.0 * h);
  CHECK((mp.dE_dp.col(0) - central).cwiseAbs().maxCoeff() <= 1e-6 * (1.0 + central.cwiseAbs().maxCoeff()));
  // the CLI writes them; an unknown --of is refused
  const auto dir = std::filesystem::temp_directory_path() / "rotorad-test-sensitivity-model";
  std::filesystem::create_directories(dir);
  const auto out = (dir / "m.json").string();
  const auto r = test::run_cli("sensitivity uh60a --speed 100 --of model --param environment.air_density --out " + out);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("model partial derivatives at the trim state") != std::string::npos);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  CHECK(j["of"] == "model");
  CHECK(j["model"]["equations"].size() == mp.equations.size());
  CHECK(j["model"]["equations"][0].contains("d_dp"));
  CHECK(test::run_cli("sensitivity uh60a --of power --param fuselage.mass").exit_code == 2);
  std::filesystem::remove_all(dir);
}

TEST_CASE("section coefficients are AD inputs: exact partials of the model at a held state",
          "[sensitivity][model][ad]") {
  // At a held state the blades' section loads are affine in a, d0, d1, d2, m0 and m1 (eq. 99-104),
  // so the rotor and inflow rows are too: E(p + dp) - E(p) = dp dE/dp to round-off. The fixed-DOF
  // rows are not (the main rotor's wake at the tail follows its thrust): there the seeded
  // derivatives are checked against the Richardson differences of rebuilt models.
  const std::string name = "uh60a";
  const std::vector<std::string> overrides{"rotor.aero.camber_moment=[-0.01, 0.02]"};  // uh60a has none
  const Case c = load_case(name, overrides);
  const auto model = std::make_shared<const Model>(build_model(c));
  const std::vector<std::string> keys{"rotor.aero.lift_slope",       "rotor.aero.drag[0]",
                                      "rotor.aero.drag[1]",          "rotor.aero.drag[2]",
                                      "rotor.aero.camber_moment[0]", "rotor.aero.camber_moment[1]"};
  std::vector<analysis::CaseParameter> params;
  for (const auto& k : keys) {
    params.push_back(case_parameter(name, overrides, k, model));
    REQUIRE(params.back().coefficient);
  }
  analysis::SensitivityOptions o;
  o.of = analysis::SensitivityOf::kModel;
  o.linearize.trim.flight.speed_kt = 100.0;
  o.linearize.azimuth_deg = 50.0;
  const auto s = analysis::sensitivity(c, *model, params, o);
  const auto& mp = *s.model_partials;
  const Layout& L = model->layout();
  std::vector<analysis::CaseParameter> differenced = params;
  for (auto& p : differenced) p.coefficient.reset();
  const auto rd = analysis::model_sensitivity(*model, differenced, mp.X, trim::HarmonicBalance::representation());
  for (size_t k = 0; k < keys.size(); ++k) {
    INFO(keys[k]);
    CHECK(s.parameters[k].partials == "ad");
    CHECK(rd.parameters[k].partials == "difference");
    const double dp = params[k].value != 0.0 ? 0.5 * params[k].value : 1e-2;
    Eigen::VectorXd E(L.size_e()), Y(L.size_y());
    evaluate<double>(*params[k].rebuild(params[k].value + dp).model, trim::HarmonicBalance::representation(), mp.X, E,
                     Y);
    const Eigen::VectorXd difference = (E - mp.E) / dp;
    const Eigen::VectorXd dE = mp.dE_dp.col(static_cast<Eigen::Index>(k));
    const double scale = dE.cwiseAbs().maxCoeff();
    REQUIRE(scale > 0.0);
    for (int i = 0; i < L.size_e(); ++i) {
      INFO(mp.equations[static_cast<size_t>(i)]);
      if (i < L.nr || i >= L.nr + L.nf)  // rotor and inflow rows: affine
        CHECK(std::abs(dE(i) - difference(i)) <= 1e-9 * scale);
      CHECK(std::abs(dE(i) - rd.dE_dp(i, static_cast<Eigen::Index>(k))) <= 1e-7 * scale);
    }
    const Eigen::VectorXd dY = mp.dY_dp.col(static_cast<Eigen::Index>(k));
    CHECK((dY - rd.dY_dp.col(static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff() <=
          1e-7 * std::max(dY.cwiseAbs().maxCoeff(), 1e-12));
  }
  // the library's model partials at a state take the same path
  const auto m = analysis::model_sensitivity(*model, params, mp.X, trim::HarmonicBalance::representation());
  CHECK((m.dE_dp - mp.dE_dp).cwiseAbs().maxCoeff() == 0.0);
  for (const auto& p : m.parameters) CHECK(p.partials == "ad");
}

TEST_CASE("trim sensitivities with the exact section partials equal those of the differenced ones",
          "[sensitivity][ad]") {
  const std::string name = "uh60a";
  const Case c = load_case(name);
  const auto model = std::make_shared<const Model>(build_model(c));
  analysis::SensitivityOptions o;
  o.of = analysis::SensitivityOf::kTrim;
  o.linearize.trim.flight.speed_kt = 100.0;
  o.linearize.trim.tolerance = 1e-12;
  std::vector<analysis::CaseParameter> exact{case_parameter(name, {}, "rotor.aero.lift_slope", model),
                                             case_parameter(name, {}, "rotor.aero.drag[2]", model)};
  std::vector<analysis::CaseParameter> differenced = exact;
  for (auto& p : differenced) p.coefficient.reset();
  const auto a = analysis::sensitivity(c, *model, exact, o);
  const auto d = analysis::sensitivity(c, *model, differenced, o);
  for (Eigen::Index k = 0; k < 2; ++k) {
    CHECK(a.parameters[static_cast<size_t>(k)].partials == "ad");
    CHECK(d.parameters[static_cast<size_t>(k)].partials == "difference");
    const Eigen::VectorXd da = a.trim_sensitivity.d_dp.col(k), dd = d.trim_sensitivity.d_dp.col(k);
    CHECK((da - dd).cwiseAbs().maxCoeff() <= 1e-8 * da.cwiseAbs().maxCoeff());
    const Eigen::VectorXd oa = a.trim_sensitivity.outputs_d_dp.col(k), od = d.trim_sensitivity.outputs_d_dp.col(k);
    CHECK((oa - od).cwiseAbs().maxCoeff() <= 1e-7 * oa.cwiseAbs().maxCoeff());
  }
  // a replaced section model is not the one the coefficients describe: differenced
  Model custom = *model;
  GreenbergSection g;
  g.p = custom.parameters().rotor.aero;
  g.density = custom.parameters().environment.air_density;
  g.velocity_epsilon = custom.velocity_epsilon();
  custom.set_section_aero_model(std::make_shared<SectionAeroModelAdapter<GreenbergSection>>(g, "user"));
  const auto u = analysis::sensitivity(c, custom, exact, o);
  for (const auto& p : u.parameters) CHECK(p.partials == "difference");
  CHECK((u.trim_sensitivity.d_dp - d.trim_sensitivity.d_dp).cwiseAbs().maxCoeff() <=
        1e-6 * d.trim_sensitivity.d_dp.cwiseAbs().maxCoeff());
}

TEST_CASE("springs, dampers and the lag damper are AD inputs: exact partials at a held state",
          "[sensitivity][model][ad]") {
  // The hinge moments are affine in every spring and damper coefficient and in the lag damper's
  // stiffness, damping and zero angle (eq. 84-91, Howlett's damper), and nothing else depends on
  // them: every row of E follows E(p + dp) - E(p) = dp dE/dp to round-off. The damper's arm enters
  // squared; it is checked against the Richardson differences of rebuilt models.
  struct Probe {
    std::string name;
    std::vector<std::string> keys;
  };
  const std::vector<Probe> probes{
      {"flt-rotor",  // nonorthogonal springs
       {"rotor.springs.stiffness[0]", "rotor.springs.stiffness[1]", "rotor.springs.stiffness[2]",
        "rotor.springs.damping[0]", "rotor.springs.damping[1]", "rotor.springs.damping[2]"}},
      {"bousman",  // orthogonal springs
       {"rotor.springs.stiffness[0]", "rotor.springs.stiffness[1]", "rotor.springs.stiffness[2]",
        "rotor.springs.damping[1]", "rotor.springs.damping[2]"}},
      {"uh60a",  // the lag damper user model
       {"rotor.springs.lag_damper.stiffness", "rotor.springs.lag_damper.damping", "rotor.springs.lag_damper.zero_angle",
        "rotor.springs.lag_damper.arm"}},
  };
  for (const auto& probe : probes) {
    const Case c = load_case(probe.name);
    const auto model = std::make_shared<const Model>(build_model(c));
    const Layout& L = model->layout();
    const Eigen::VectorXd X = test::random_state(*model, 7, 0.05);
    std::vector<analysis::CaseParameter> params, differenced;
    for (const auto& k : probe.keys) {
      params.push_back(case_parameter(probe.name, {}, k, model));
      INFO(probe.name << " " << k);
      REQUIRE(params.back().coefficient);
      REQUIRE(ad::can_seed(*model, *params.back().coefficient));
      differenced.push_back(params.back());
      differenced.back().coefficient.reset();
    }
    const auto m = analysis::model_sensitivity(*model, params, X, Representation{});
    const auto d = analysis::model_sensitivity(*model, differenced, X, Representation{});
    Eigen::VectorXd E0(L.size_e()), Y0(L.size_y());
    evaluate<double>(*model, Representation{}, X, E0, Y0);
    for (size_t k = 0; k < probe.keys.size(); ++k) {
      INFO(probe.name << " " << probe.keys[k]);
      CHECK(m.parameters[k].partials == "ad");
      const Eigen::VectorXd dE = m.dE_dp.col(static_cast<Eigen::Index>(k));
      const double scale = dE.cwiseAbs().maxCoeff();
      REQUIRE(scale > 0.0);
      CHECK((dE - d.dE_dp.col(static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff() <= 1e-7 * scale);
      if (probe.keys[k].find(".arm") != std::string::npos) continue;
      const double dp = params[k].value != 0.0 ? 0.5 * params[k].value : 1e-2;
      Eigen::VectorXd E(L.size_e()), Y(L.size_y());
      evaluate<double>(*params[k].rebuild(params[k].value + dp).model, Representation{}, X, E, Y);
      CHECK(((E - E0) / dp - dE).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    }
  }
}

TEST_CASE("the fuselage's mass and inertia and the tail surfaces' areas are AD inputs: exact partials",
          "[sensitivity][model][ad]") {
  // The model reads these at evaluation time (Model::seeded_value): the fuselage's gravity and
  // d'Alembert loads are linear in its mass, principal moments and products of inertia (ixz: the
  // tensor's two entries, negated), a surface's loads in its area,
  // and nothing else depends on them, so every row of E and Y follows E(p + dp) - E(p) = dp dE/dp
  // to round-off, and the seeded derivatives equal the Richardson differences of rebuilt models.
  const std::string name = "uh60a";
  const Case c = load_case(name);
  const auto model = std::make_shared<const Model>(build_model(c));
  const Layout& L = model->layout();
  const Eigen::VectorXd X = test::random_state(*model, 11, 0.05);
  const std::vector<std::string> keys{"fuselage.mass",        "fuselage.inertia.ixx", "fuselage.inertia.iyy",
                                      "fuselage.inertia.izz", "fuselage.inertia.ixz", "tail.surfaces[0].area",
                                      "tail.surfaces[2].area"};
  const auto [params, differenced] = seeded_and_differenced(name, model, keys);
  // a surface the model does not have is not a coefficient it carries
  CHECK_FALSE(ad::can_seed(*model, ad::ModelCoefficient::kTailSurfaceArea4));
  const auto m = analysis::model_sensitivity(*model, params, X, Representation{});
  const auto d = analysis::model_sensitivity(*model, differenced, X, Representation{});
  Eigen::VectorXd E0(L.size_e()), Y0(L.size_y());
  evaluate<double>(*model, Representation{}, X, E0, Y0);
  for (size_t k = 0; k < keys.size(); ++k) {
    INFO(keys[k]);
    CHECK(m.parameters[k].partials == "ad");
    const Eigen::VectorXd dE = m.dE_dp.col(static_cast<Eigen::Index>(k)),
                          dY = m.dY_dp.col(static_cast<Eigen::Index>(k));
    const double scale = dE.cwiseAbs().maxCoeff();
    REQUIRE(scale > 0.0);
    CHECK((dE - d.dE_dp.col(static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff() <= 1e-7 * scale);
    // (Y holds the accelerations as inputs, so the fuselage's data do not reach it: dY = 0 where
    // the differences leave their rounding)
    const double y_scale = std::max(dY.cwiseAbs().maxCoeff(), scale);
    CHECK((dY - d.dY_dp.col(static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff() <= 1e-7 * y_scale);
    const double dp = 0.5 * params[k].value;
    Eigen::VectorXd E(L.size_e()), Y(L.size_y());
    evaluate<double>(*params[k].rebuild(params[k].value + dp).model, Representation{}, X, E, Y);
    CHECK(((E - E0) / dp - dE).cwiseAbs().maxCoeff() <= 1e-9 * scale);
    CHECK(((Y - Y0) / dp - dY).cwiseAbs().maxCoeff() <= 1e-9 * y_scale);
    // the coefficient's copy is the rebuilt model
    Eigen::VectorXd Ec(L.size_e()), Yc(L.size_y());
    evaluate<double>(ad::coefficient_copy(*model, *params[k].coefficient, params[k].value + dp), Representation{}, X,
                     Ec, Yc);
    CHECK((Ec - E).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + E.cwiseAbs().maxCoeff()));
  }
  // a seed on the wrong parameter fails: the mass's derivative is not the inertia's
  CHECK((m.dE_dp.col(0) - m.dE_dp.col(1)).cwiseAbs().maxCoeff() > 1e-3 * m.dE_dp.col(0).cwiseAbs().maxCoeff());
}

TEST_CASE("the air density, the blade's mass, c.g., offset and twist, the semichord and the c.g. are AD inputs",
          "[sensitivity][model][ad]") {
  // These enter the loads nonlinearly (the tail rotor's Lock number and the inflow's C_T in the
  // density, the kinematics in the offsets and positions, the section in the semichord), so the
  // seeded partials are checked against Richardson differences of rebuilt models, and each
  // coefficient's copy against the rebuilt model it stands for.
  const std::string name = "uh60a";
  const Case c = load_case(name);
  const auto model = std::make_shared<const Model>(build_model(c));
  const Layout& L = model->layout();
  const Eigen::VectorXd X = test::random_state(*model, 12, 0.05);
  const std::vector<std::string> keys{"environment.air_density", "rotor.blade.mass",      "rotor.blade.cg[0]",
                                      "rotor.first_offset",      "rotor.aero.twist_root", "rotor.aero.twist_slope",
                                      "rotor.aero.semichord",    "fuselage.cg.station",   "fuselage.cg.buttline",
                                      "fuselage.cg.waterline"};
  const auto [params, differenced] = seeded_and_differenced(name, model, keys);
  const auto m = analysis::model_sensitivity(*model, params, X, Representation{});
  const auto d = analysis::model_sensitivity(*model, differenced, X, Representation{});
  for (size_t k = 0; k < keys.size(); ++k) {
    INFO(keys[k]);
    CHECK(m.parameters[k].partials == "ad");
    CHECK(d.parameters[k].partials == "difference");
    const Eigen::Index col = static_cast<Eigen::Index>(k);
    const Eigen::VectorXd dE = m.dE_dp.col(col), dY = m.dY_dp.col(col);
    const double scale = dE.cwiseAbs().maxCoeff();
    REQUIRE(scale > 0.0);
    CHECK((dE - d.dE_dp.col(col)).cwiseAbs().maxCoeff() <= 1e-7 * scale);
    const double y_scale = std::max(dY.cwiseAbs().maxCoeff(), scale);
    CHECK((dY - d.dY_dp.col(col)).cwiseAbs().maxCoeff() <= 1e-7 * y_scale);
    // and the fixed-DOF rows on their own scale, where the blades' rows do not hide the tail's
    const Eigen::VectorXd dE_f = dE.segment(L.nr, L.nf), dE_f_d = d.dE_dp.col(col).segment(L.nr, L.nf);
    CHECK((dE_f - dE_f_d).cwiseAbs().maxCoeff() <= 1e-7 * std::max(dE_f.cwiseAbs().maxCoeff(), 1e-6 * scale));
    // the coefficient's copy is the rebuilt model (also for a parameter at 0, the buttline)
    const double value = params[k].value + (params[k].value != 0.0 ? 0.3 * params[k].value : 0.1);
    Eigen::VectorXd E(L.size_e()), Y(L.size_y()), Ec(L.size_e()), Yc(L.size_y());
    evaluate<double>(*params[k].rebuild(value).model, Representation{}, X, E, Y);
    evaluate<double>(ad::coefficient_copy(*model, *params[k].coefficient, value), Representation{}, X, Ec, Yc);
    CHECK((Ec - E).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + E.cwiseAbs().maxCoeff()));
    CHECK((Yc - Y).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + Y.cwiseAbs().maxCoeff()));
    CHECK(ad::coefficient_copy(*model, *params[k].coefficient, value).parameters().environment.air_density ==
          (keys[k] == "environment.air_density" ? value : model->parameters().environment.air_density));
  }
  // a seed on the wrong parameter fails: the first offset's derivative is not the blade c.g.'s
  CHECK((m.dE_dp.col(3) - m.dE_dp.col(2)).cwiseAbs().maxCoeff() > 1e-3 * m.dE_dp.col(3).cwiseAbs().maxCoeff());
  // a model with its own fuselage aerodynamics cannot carry the density (its loads need not be
  // linear in it); its section coefficients it still carries
  Model custom = *model;
  custom.set_fuselage_aero_model(
      std::make_shared<FuselageAeroLoadsModelAdapter<DragAreaFuselageAero>>(DragAreaFuselageAero{10.0}, "user"));
  CHECK_FALSE(ad::can_seed(custom, ad::ModelCoefficient::kAirDensity));
  CHECK(ad::can_seed(custom, ad::ModelCoefficient::kSectionSemichord));
  // a case whose aerodynamic span ends at the tip (x2 defaults to R - e - f, which moves with the
  // offset when the case is rebuilt) cannot carry the first offset: it is differenced
  const auto at_tip = std::make_shared<const Model>(build_model(load_case(name, {"rotor.aero.x2=25.58"})));
  REQUIRE(at_tip->parameters().rotor.aero.x2 == at_tip->parameters().rotor.radius -
                                                    at_tip->parameters().rotor.first_offset -
                                                    at_tip->parameters().rotor.second_offset);
  CHECK_FALSE(ad::can_seed(*at_tip, ad::ModelCoefficient::kFirstOffset));
  CHECK(ad::can_seed(*at_tip, ad::ModelCoefficient::kBladeMass));
}
