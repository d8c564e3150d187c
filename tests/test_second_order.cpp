// Second derivatives by forward-over-forward AD (ad/second_order.h) and the linear models' exact
// tangents built on them: the Jacobian's tangents against Richardson differences of
// exact AD Jacobians, the reduced models' tangents against differences of the reductions, the
// multiblade map's tangent, a closed form (vacuum lag frequency against the lag spring) to
// round-off, and the UH-60A's total dA/dp against the difference path.
#include "ad/jacobian.h"
#include "ad/parameter_seeding.h"
#include "ad/second_order.h"
#include "analysis/sensitivity.h"
#include "core/tail_rotor.h"
#include "io/case_file.h"
#include "io/case_parameter.h"
#include "io/model_from_case.h"
#include "linear/reduced_models.h"
#include "linear/trim_linearization.h"
#include "tests/support.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <complex>

using namespace rotorad;

namespace {

// The trim state of the UH-60A at 100 kt, blade-1 azimuth 50 deg, in nonrotating coordinates, and
// a tangent of it (the trim's own tangent along the lift slope, so that every DOF moves).
struct TrimPoint {
  Case c;
  std::shared_ptr<const Model> model;
  analysis::TrimSolution trim;
};
const TrimPoint& uh60a_100kt() {
  static const TrimPoint t = [] {
    TrimPoint p;
    p.c = load_case("uh60a");
    p.model = std::make_shared<const Model>(build_model(p.c));
    analysis::TrimOptions o;
    o.flight.speed_kt = 100.0;
    o.tolerance = 1e-11;
    p.trim = analysis::trim(p.c, *p.model, o);
    REQUIRE(p.trim.status == analysis::TrimStatus::kConverged);
    return p;
  }();
  return t;
}

double max_abs(const Eigen::MatrixXd& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }
// The largest output derivative of any parameter (a scale for rounding).
double ts_scale(const analysis::TrimSensitivity& ts) { return max_abs(ts.outputs_d_dp); }

}  // namespace

TEST_CASE("the Jacobian's tangents by second-order AD equal Richardson differences of exact Jacobians",
          "[second-order][ad]") {
  const TrimPoint& t = uh60a_100kt();
  const Model& model = *t.model;
  if (!ad::has_second_order()) {  // a ROTORAD_FEW_SCALARS build: refused, never a wrong answer
    CHECK_THROWS_AS(ad::jacobian_tangents(model, {}, Eigen::VectorXd::Zero(model.layout().size_x()),
                                          Eigen::MatrixXd::Zero(model.layout().size_x(), 1), {0}),
                    std::logic_error);
    return;
  }
  const Layout& L = model.layout();
  const linear::Linearizer lin(model, t.c.linearization.selection, linear::Frame::kNonrotating);
  const double psi = 50.0 * 3.14159265358979323846 / 180.0;
  const Eigen::VectorXd XR = t.trim.balance->state_at(t.trim.result.V, psi);
  const Eigen::VectorXd X = lin.from_rotating(XR);
  // two tangents: the harmonics moved by a smooth pattern, with the profile drag d0 (seeded as
  // tangent 0) and with the lift slope (tangent 1)
  Eigen::VectorXd dV(t.trim.result.V.size());
  for (Eigen::Index i = 0; i < dV.size(); ++i) dV(i) = 0.01 * std::cos(0.7 * static_cast<double>(i));
  const Eigen::VectorXd dXR = t.trim.balance->state_tangents_at(t.trim.result.V, dV, psi).col(0);
  const Eigen::VectorXd dX = lin.from_rotating_tangent(XR, dXR);
  Eigen::MatrixXd dXs(L.size_x(), 2);
  dXs.col(0) = dX;
  dXs.col(1) = dX;
  const Model seeded =
      ad::seeded_copy(model, {ad::ModelCoefficient::kSectionDrag0, ad::ModelCoefficient::kSectionLiftSlope});
  std::vector<int> columns;
  for (int i = 0; i < L.size_x(); ++i) columns.push_back(i);
  const Representation rep = lin.representation();
  const ad::JacobianTangents j = ad::jacobian_tangents(seeded, rep, X, dXs, columns);

  // the values and the Jacobian itself are the first-order AD ones
  Eigen::MatrixXd dE, dY;
  Eigen::VectorXd E, Y;
  ad::jacobian(model, rep, X, columns, dE, dY, &E, &Y);
  CHECK(max_abs(j.E - E) <= 1e-12 * (1.0 + max_abs(E)));
  CHECK(max_abs(j.dE - dE) <= 1e-12 * max_abs(dE));
  CHECK(max_abs(j.dY - dY) <= 1e-12 * max_abs(dY));

  // d/ds J(X + s dX, p + s) by Richardson on exact first-order Jacobians, p = d0 or a
  const double a0 = model.parameters().rotor.aero.lift_slope;
  const double c0 = model.parameters().rotor.aero.drag[0];
  for (int tangent = 0; tangent < 2; ++tangent) {
    INFO("tangent " << tangent);
    const auto jacobian_at = [&](double s) {
      const Model m = tangent == 0 ? ad::coefficient_copy(model, ad::ModelCoefficient::kSectionDrag0, c0 + s)
                                   : ad::coefficient_copy(model, ad::ModelCoefficient::kSectionLiftSlope, a0 + s);
      Eigen::MatrixXd e, y;
      ad::jacobian(m, rep, X + s * dX, columns, e, y);
      Eigen::MatrixXd both(e.rows() + y.rows(), e.cols());
      both << e, y;
      return both;
    };
    const double h = 1e-3;
    const Eigen::MatrixXd d1 = (jacobian_at(h) - jacobian_at(-h)) / (2.0 * h);
    const Eigen::MatrixXd d2 = (jacobian_at(h / 2) - jacobian_at(-h / 2)) / h;
    const Eigen::MatrixXd reference = (4.0 * d2 - d1) / 3.0;
    Eigen::MatrixXd exact(reference.rows(), reference.cols());
    exact << j.dE_t[static_cast<size_t>(tangent)], j.dY_t[static_cast<size_t>(tangent)];
    const double scale = max_abs(reference);
    REQUIRE(scale > 0.0);
    CHECK(max_abs(exact - reference) <= 1e-7 * scale);
    // and a tangent that is not there fails: the other tangent's derivative differs
    Eigen::MatrixXd other(reference.rows(), reference.cols());
    other << j.dE_t[static_cast<size_t>(1 - tangent)], j.dY_t[static_cast<size_t>(1 - tangent)];
    CHECK(max_abs(other - reference) > 1e-4 * scale);
  }
}

TEST_CASE("the second-order jet's rules equal Eigen's nested AutoDiffScalar", "[second-order][ad]") {
  // every operation and function of core/second_order_jet.h on two inputs (x: Jacobian direction
  // 0 and tangent 0, y: direction 1 and tangent 1, plus cross terms from their mix), against the
  // nested AutoDiffScalar that carries the same numbers
  using Nested = Eigen::AutoDiffScalar<Eigen::Matrix<AutoDiffN<2>, 2, 1>>;
  using Jet = SecondOrderJet<2, 2>;
  const auto nested = [](double v, int k) {
    Nested a;
    a.value() = AutoDiffN<2>(v, 2, k);
    a.derivatives().setConstant(AutoDiffN<2>(0.0, Eigen::Vector2d::Zero()));
    a.derivatives()(k) = AutoDiffN<2>(1.0, Eigen::Vector2d::Zero());
    return a;
  };
  const auto jet = [](double v, int k) {
    Jet a(v);
    a.t(k) = 1.0;
    a.j(k) = 1.0;
    return a;
  };
  const auto f = [](const auto& x, const auto& y) {
    using std::acos;
    using std::asin;
    using std::cos;
    using std::exp;
    using std::log;
    using std::sin;
    using std::sqrt;
    using std::tan;
    using T = std::decay_t<decltype(x)>;
    // (arguments as T: Eigen's nested type takes no expressions in its functions; it has no atan
    // and no pow of a nested value: those are checked against closed forms below)
    const T a = sin(T(x * y)) + cos(T(x - y)) * tan(T(0.3 * y)) + sqrt(T(x * x + 2.0)) / (1.0 + y * y);
    const T b = exp(T(0.2 * x)) * log(T(y + 3.0)) - asin(T(0.1 * x)) + acos(T(0.2 * y));
    const T c = abs_t(T(x - 2.0)) + atan2_t(y, x) + 2.0 / (x + 4.0) - 3.0 * y;
    T d = a * b - c / a;
    d += 1.5;
    d -= y;
    d *= 0.7;
    d /= 1.0 + x * x;
    return d;
  };
  for (const auto& [xv, yv] : {std::pair{0.4, 0.9}, std::pair{-0.7, 1.3}, std::pair{1.1, -0.5}}) {
    INFO("x = " << xv << ", y = " << yv);
    const Nested n = f(nested(xv, 0), nested(yv, 1));
    const Jet g = f(jet(xv, 0), jet(yv, 1));
    CHECK(g.v == Approx(n.value().value()).epsilon(1e-14));
    for (int k = 0; k < 2; ++k) {
      CHECK(g.t(k) == Approx(n.value().derivatives()(k)).epsilon(1e-13));
      CHECK(g.j(k) == Approx(n.derivatives()(k).value()).epsilon(1e-13));
      for (int t = 0; t < 2; ++t) CHECK(g.jt(k, t) == Approx(n.derivatives()(k).derivatives()(t)).epsilon(1e-12));
    }
  }
  // atan and pow: with x moving along direction 0 and tangent 0, jt = f''(x)
  for (const double xv : {0.3, -1.2, 2.5}) {
    const Jet a = atan(jet(xv, 0)), p = pow(jet(std::abs(xv), 0), 1.5);
    CHECK(a.j(0) == Approx(1.0 / (1.0 + xv * xv)).epsilon(1e-14));
    CHECK(a.jt(0, 0) == Approx(-2.0 * xv / ((1.0 + xv * xv) * (1.0 + xv * xv))).epsilon(1e-14));
    CHECK(p.jt(0, 0) == Approx(0.75 / std::sqrt(std::abs(xv))).epsilon(1e-14));
    CHECK(a.jt(1, 0) == 0.0);  // direction 1 does not move x
  }
  // atan2 at the origin: derivatives 0, not NaN (as atan2_t's)
  const Jet z = atan2_t(jet(0.0, 0), jet(0.0, 1));
  CHECK(z.v == 0.0);
  CHECK(z.j.allFinite());
  CHECK(z.jt.allFinite());
}

TEST_CASE("the tail rotor's inflow solve gives exact second derivatives with two chord steps",
          "[second-order][tail-rotor]") {
  // the UH-60A's tail rotor in forward flight; inputs x = (air velocity in T, collective), a
  // tangent d of them: d/ds of the Jacobian of (thrust, torque, F_x, M_y) against Richardson of
  // exact first-order Jacobians at x +- h d. One chord step (the first-order count) would leave the
  // tangents wrong at O(1): the first derivatives' own error is second order.
  const TrimPoint& t = uh60a_100kt();
  const TailRotorParameters& p = t.model->parameters().tail_rotor.rotor;
  const double rho = t.model->parameters().environment.air_density;
  const Eigen::Vector4d x(-150.0, 20.0, 35.0, 0.15), d(10.0, -5.0, 8.0, 0.02);
  const auto jacobian_at = [&](double s) {  // AutoDiffN<8>, 4 directions
    using A = AutoDiffN<8>;
    Vec3<A> v;
    for (int i = 0; i < 3; ++i) v(i) = A(x(i) + s * d(i), 8, i);
    const A th(x(3) + s * d(3), 8, 3);
    const TailRotorResult<A> r = tail_rotor_loads<A>(p, v, th, rho);
    REQUIRE(r.converged);
    Eigen::Matrix4d J;
    const A* out[4] = {&r.thrust, &r.torque, &r.force_T.x(), &r.moment_T.y()};
    for (int k = 0; k < 4; ++k) J.row(k) = out[k]->derivatives().head<4>().transpose();
    return J;
  };
  const double h = 1e-3;
  const Eigen::Matrix4d reference =
      (4.0 * (jacobian_at(h / 2) - jacobian_at(-h / 2)) / h - (jacobian_at(h) - jacobian_at(-h)) / (2.0 * h)) / 3.0;
  // (header-only: the scalar type exists in every build, so this runs in ROTORAD_FEW_SCALARS builds too)
  using S = SecondOrderScalar;
  const auto input = [&](int i) {
    S a(x(i));
    a.t(0) = d(i);
    a.j(i) = 1.0;
    return a;
  };
  const Vec3<S> v(input(0), input(1), input(2));
  const TailRotorResult<S> r = tail_rotor_loads<S>(p, v, input(3), rho);
  REQUIRE(r.converged);
  Eigen::Matrix4d exact;
  const S* out[4] = {&r.thrust, &r.torque, &r.force_T.x(), &r.moment_T.y()};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j) exact(k, j) = out[k]->jt(j, 0);
  for (int k = 0; k < 4; ++k) {
    INFO("output " << k);
    const double scale = reference.row(k).cwiseAbs().maxCoeff();
    REQUIRE(scale > 0.0);
    CHECK((exact.row(k) - reference.row(k)).cwiseAbs().maxCoeff() <= 1e-6 * scale);
  }
}

TEST_CASE("the multiblade map's tangent is the map's derivative; a tangent moving the azimuth is refused",
          "[second-order][linear]") {
  const TrimPoint& t = uh60a_100kt();
  const linear::Linearizer lin(*t.model, t.c.linearization.selection, linear::Frame::kNonrotating);
  const Layout& L = t.model->layout();
  const Eigen::VectorXd XR = t.trim.balance->state_at(t.trim.result.V, 0.3);
  Eigen::VectorXd dXR = Eigen::VectorXd::Zero(XR.size());
  for (int i = 0; i < L.f(); ++i) dXR(i) = std::sin(1.0 + i);  // rotor DOF, rates, accelerations
  dXR(L.x()) = 0.5;                                            // and an inflow state, copied
  const Eigen::VectorXd d = lin.from_rotating_tangent(XR, dXR);
  const double h = 1e-4;
  const Eigen::VectorXd fd = (lin.from_rotating(XR + h * dXR) - lin.from_rotating(XR - h * dXR)) / (2.0 * h);
  CHECK((d - fd).cwiseAbs().maxCoeff() <= 1e-8 * d.cwiseAbs().maxCoeff());
  CHECK(d(L.x()) == 0.5);
  dXR(L.f() + kPsi) = 1.0;
  CHECK_THROWS_AS(lin.from_rotating_tangent(XR, dXR), std::invalid_argument);
}

TEST_CASE("quasi-static, body8 and pilot-input models carry their tangents exactly", "[second-order][linear]") {
  // a 13-state model: the nine fuselage states body8 needs and four rotor states, outputs u_cg ...
  // r (independent of the inputs) and one more; a tangent of every matrix
  linear::StateSpace m;
  for (const char* n : {"theta_x", "theta_y", "theta_z", "theta_x_dot", "theta_y_dot", "theta_z_dot", "R_mx_dot",
                        "R_my_dot", "R_mz_dot"})
    m.states.push_back({n, "rad", "euler"});
  for (const char* n : {"flap_0", "flap_1c", "flap_0_dot", "lambda_0"})
    m.states.push_back({n, "rad", std::string(n) == "lambda_0" ? "disk" : "nonrotating"});
  m.inputs = {{"theta_0", "rad", "nonrotating"}, {"theta_1c", "rad", "nonrotating"}};
  for (const char* n : {"u_cg", "v_cg", "w_cg", "p", "q", "r", "a_z"}) m.outputs.push_back({n, "ft/s", "body"});
  const auto smooth = [](int rows, int cols, double phase) {
    Eigen::MatrixXd x(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        x(i, j) = std::sin(phase + 1.3 * i * i + 0.7 * j + 0.37 * i * j) + (i == j ? 3.0 : 0.0);
    return x;
  };
  m.A = smooth(13, 13, 0.1) - 6.0 * Eigen::MatrixXd::Identity(13, 13);
  m.B = smooth(13, 2, 0.2);
  m.C = smooth(7, 13, 0.3);
  m.D = smooth(7, 2, 0.4);
  // u_cg ... r do not depend on the inputs, nor on the rotor states (so not on the inputs after
  // the quasi-static reduction either: body8's condition)
  m.D.topRows(6).setZero();
  m.C.block(0, 9, 6, 4).setZero();
  linear::StateSpaceTangent dm{smooth(13, 13, 1.1), smooth(13, 2, 1.2), smooth(7, 13, 1.3), smooth(7, 2, 1.4)};
  dm.D.topRows(6).setZero();
  dm.C.block(0, 9, 6, 4).setZero();
  MixerParameters mixer;
  mixer.inputs = {"XA", "XB"};
  mixer.controls = {"theta_0", "theta_1c"};
  mixer.gain.resize(2, 2);
  mixer.gain << 0.1, 0.02, -0.03, 0.2;
  const auto moved = [&](double s) {
    linear::StateSpace x = m;
    x.A += s * dm.A, x.B += s * dm.B, x.C += s * dm.C, x.D += s * dm.D;
    return x;
  };
  const auto reduce = [&](const linear::StateSpace& x, std::vector<linear::StateSpaceTangent>* t) {
    return linear::body8(linear::quasi_static(linear::with_pilot_inputs(x, mixer, t), t), t);
  };
  std::vector<linear::StateSpaceTangent> tangents{dm};
  const linear::StateSpace r = reduce(m, &tangents);
  const double h = 1e-4;
  const linear::StateSpace p1 = reduce(moved(h), nullptr), m1 = reduce(moved(-h), nullptr);
  const linear::StateSpace p2 = reduce(moved(h / 2), nullptr), m2 = reduce(moved(-h / 2), nullptr);
  const auto richardson = [&](Eigen::MatrixXd linear::StateSpace::*member) {
    const Eigen::MatrixXd d1 = (p1.*member - m1.*member) / (2.0 * h), d2 = (p2.*member - m2.*member) / h;
    return Eigen::MatrixXd((4.0 * d2 - d1) / 3.0);
  };
  const Eigen::MatrixXd dA = richardson(&linear::StateSpace::A), dB = richardson(&linear::StateSpace::B);
  REQUIRE(tangents.size() == 1);
  CHECK(tangents[0].A.rows() == 8);
  CHECK(max_abs(tangents[0].A - dA) <= 1e-8 * max_abs(dA));
  CHECK(max_abs(tangents[0].B - dB) <= 1e-8 * max_abs(dB));
  CHECK(max_abs(tangents[0].C) == 0.0);  // C = I, D = 0 whatever the parameter
  CHECK(max_abs(tangents[0].D) == 0.0);
  CHECK(r.A.rows() == 8);
  // without the tangent of C (which moves body8's transform) the answer would differ
  std::vector<linear::StateSpaceTangent> no_c{dm};
  no_c[0].C.setZero();
  reduce(m, &no_c);
  CHECK(max_abs(no_c[0].A - dA) > 1e-3 * max_abs(dA));
}

TEST_CASE("vacuum lag frequency by second-order AD: d(nu^2)/dK = 1/(I Omega^2) to round-off",
          "[second-order][physics]") {
  const bool exact = ad::has_second_order();  // (else the difference path, to its truncation)
  Case c;
  c.source = "test";
  c.helicopter = test::simple_helicopter(1, HingeSequence::kFlpt);
  c.trim.selection.rotor_dofs = {kLag};
  c.trim.harmonics = 2;
  c.trim.azimuth_points = 12;
  c.linearization.selection.rotor_dofs = {kLag};
  c.linearization.azimuth_points = 6;
  auto& r = c.helicopter.rotor;
  r.omega = 20.0;
  r.first_offset = 0.05;
  r.springs.stiffness = Vec3d(0.0, 0.0, 30.0);
  const Model model(c.helicopter);
  analysis::CaseParameter p;
  p.name = "rotor.springs.stiffness[2]";
  p.value = r.springs.stiffness(2);
  p.coefficient = ad::ModelCoefficient::kSpringStiffnessZ;
  p.rebuild = [c](double v) {
    analysis::RebuiltCase rc;
    rc.c = c;
    rc.c.helicopter.rotor.springs.stiffness(2) = v;
    rc.model = std::make_shared<const Model>(rc.c.helicopter);
    return rc;
  };
  REQUIRE(ad::can_seed(model, *p.coefficient));
  analysis::SensitivityOptions o;
  o.linearize.frame = linear::Frame::kRotating;
  const analysis::SensitivityResult s = analysis::sensitivity(c, model, {p}, o);
  CHECK(s.parameters[0].linear == (exact ? "ad" : "difference"));
  CHECK(s.parameters[0].partials == "ad");
  CHECK(s.model_rebuilds == 0);
  const auto& es = *s.eigenvalue_sensitivity;
  REQUIRE(es.decomposition.eigenvalues.size() == 2);
  const double I_lag = r.blade_inertia(2, 2) + r.blade_mass * r.blade_cg.x() * r.blade_cg.x();
  for (Eigen::Index i = 0; i < 2; ++i) {
    const std::complex<double> l = es.decomposition.eigenvalues(i);
    const double dnu2 = 2.0 * std::abs(l) * es.frequency_d_dp(i, 0) / (r.omega * r.omega);
    CHECK(dnu2 == Approx(1.0 / (I_lag * r.omega * r.omega)).epsilon(exact ? 1e-12 : 1e-8));
  }
}

TEST_CASE("UH-60A 100 kt body8: exact dA/dp by second-order AD equals the differences along the trim's tangent",
          "[second-order][sensitivity]") {
  const std::string name = "uh60a";
  const TrimPoint& t = uh60a_100kt();
  std::vector<analysis::CaseParameter> exact{case_parameter(name, {}, "rotor.aero.lift_slope", t.model),
                                             case_parameter(name, {}, "rotor.springs.lag_damper.damping", t.model),
                                             case_parameter(name, {}, "fuselage.mass", t.model),
                                             case_parameter(name, {}, "tail.surfaces[0].area", t.model),
                                             case_parameter(name, {}, "fuselage.inertia.iyy", t.model),
                                             case_parameter(name, {}, "environment.air_density", t.model),
                                             case_parameter(name, {}, "rotor.blade.mass", t.model),
                                             case_parameter(name, {}, "rotor.first_offset", t.model),
                                             case_parameter(name, {}, "rotor.blade.cg[0]", t.model),
                                             case_parameter(name, {}, "rotor.aero.twist_slope", t.model),
                                             case_parameter(name, {}, "fuselage.cg.station", t.model),
                                             case_parameter(name, {}, "rotor.aero.semichord", t.model),
                                             case_parameter(name, {}, "fuselage.shaft_tilt.pitch", t.model)};
  std::vector<analysis::CaseParameter> differenced = exact;
  for (auto& p : differenced) p.coefficient.reset();
  analysis::SensitivityOptions o;
  o.of = analysis::SensitivityOf::kLinear;
  o.linearize.trim.flight.speed_kt = 100.0;
  o.linearize.trim.tolerance = 1e-11;
  o.linearize.reduce = analysis::Reduction::kBody8;
  const auto a = analysis::sensitivity(t.c, *t.model, exact, o);
  const auto d = analysis::sensitivity(t.c, *t.model, differenced, o);
  if (!ad::has_second_order()) {  // a ROTORAD_FEW_SCALARS build differences along the tangent
    for (const auto& p : a.parameters) CHECK(p.linear == "difference");
    return;
  }
  const size_t n_seeded = exact.size() - 1;  // twelve seeded: three passes of four
  for (size_t k = 0; k < n_seeded; ++k) {
    INFO(exact[k].name);
    CHECK(a.parameters[k].linear == "ad");
  }
  // the shaft tilt moves the geometry the downwash tables are built from: rebuilt and differenced
  CHECK(a.parameters[n_seeded].linear == "difference");
  CHECK(d.parameters[0].linear == "difference");
  CHECK(a.model_rebuilds == 4);  // the shaft tilt's four; the coefficients' copies are not rebuilt cases
  for (size_t k = 0; k < exact.size(); ++k) {
    INFO(exact[k].name);
    const Eigen::MatrixXd& A = a.linear_sensitivity->A[k];
    CHECK(max_abs(A - d.linear_sensitivity->A[k]) <= 1e-7 * max_abs(A));
    CHECK(max_abs(a.linear_sensitivity->B[k] - d.linear_sensitivity->B[k]) <=
          1e-7 * max_abs(a.linear_sensitivity->B[k]));
    // the outputs' derivatives: exact for the seeded, against the differences along the tangent
    // (whose rounding shows at 1e-7 of the lag damper's small ones)
    const Eigen::VectorXd oa = a.trim_sensitivity.outputs_d_dp.col(static_cast<Eigen::Index>(k));
    const Eigen::VectorXd od = d.trim_sensitivity.outputs_d_dp.col(static_cast<Eigen::Index>(k));
    if (exact[k].name == "fuselage.inertia.iyy") {
      // a steady trim without angular rates does not see the fuselage's inertia: exactly zero by
      // AD, the differences' rounding otherwise
      CHECK(a.trim_sensitivity.d_dp.col(static_cast<Eigen::Index>(k)).cwiseAbs().maxCoeff() == 0.0);
      CHECK(oa.cwiseAbs().maxCoeff() == 0.0);
      CHECK(od.cwiseAbs().maxCoeff() <= 1e-9 * ts_scale(d.trim_sensitivity));
    } else {
      CHECK((oa - od).cwiseAbs().maxCoeff() <= 1e-6 * oa.cwiseAbs().maxCoeff());
    }
  }
  // averaged over the period in nonrotating coordinates without reduction too
  o.of = analysis::SensitivityOf::kLinear;
  o.linearize.reduce = analysis::Reduction::kNone;
  const auto full = analysis::sensitivity(t.c, *t.model, {exact[0]}, o);
  const auto full_d = analysis::sensitivity(t.c, *t.model, {differenced[0]}, o);
  const Eigen::MatrixXd& A = full.linear_sensitivity->A[0];
  CHECK(full.parameters[0].linear == "ad");
  CHECK(max_abs(A - full_d.linear_sensitivity->A[0]) <= 1e-7 * max_abs(A));
  CHECK(max_abs(full.linear_sensitivity->C[0] - full_d.linear_sensitivity->C[0]) <=
        1e-7 * max_abs(full.linear_sensitivity->C[0]));
  // at one azimuth in rotating coordinates
  o.linearize.azimuth_deg = 30.0;
  o.linearize.frame = linear::Frame::kRotating;
  const auto at = analysis::sensitivity(t.c, *t.model, {exact[1]}, o);
  const auto at_d = analysis::sensitivity(t.c, *t.model, {differenced[1]}, o);
  CHECK(at.parameters[0].linear == "ad");
  CHECK(max_abs(at.linear_sensitivity->A[0] - at_d.linear_sensitivity->A[0]) <=
        1e-7 * max_abs(at.linear_sensitivity->A[0]));
  // (D's derivative is small beside the rest: the differences' rounding shows at 5e-7 of it)
  CHECK(max_abs(at.linear_sensitivity->D[0] - at_d.linear_sensitivity->D[0]) <=
        1e-6 * max_abs(at.linear_sensitivity->D[0]));
}

TEST_CASE("UH-60A eigenvalue derivatives as bilinear forms w dA v equal those of the exact dA/dp",
          "[second-order][sensitivity]") {
  const std::string name = "uh60a";
  const TrimPoint& t = uh60a_100kt();
  // six seeded parameters and two differenced ones (rebuilt cases: the rotor speed moves the trim
  // states' azimuth rate, the shaft tilt the downwash tables' geometry): two passes of the
  // second-order scalar, the second with two coefficients and two tangents of the state only
  std::vector<analysis::CaseParameter> params;
  for (const char* k :
       {"rotor.aero.lift_slope", "environment.air_density", "fuselage.cg.station", "tail.surfaces[0].area",
        "rotor.blade.mass", "rotor.springs.lag_damper.damping", "rotor.omega", "fuselage.shaft_tilt.pitch"})
    params.push_back(case_parameter(name, {}, k, t.model));
  const size_t n_seeded = 6;
  analysis::SensitivityOptions o;
  o.linearize.trim.flight.speed_kt = 100.0;
  o.linearize.trim.tolerance = 1e-11;
  struct Setting {
    const char* what;
    analysis::Reduction reduce;
    linear::Frame frame;
    std::optional<double> azimuth_deg;
  };
  const Setting settings[] = {
      {"body8, averaged", analysis::Reduction::kBody8, linear::Frame::kNonrotating, std::nullopt},
      {"quasi-static, averaged", analysis::Reduction::kQuasiStatic, linear::Frame::kNonrotating, std::nullopt},
      {"unreduced, averaged", analysis::Reduction::kNone, linear::Frame::kNonrotating, std::nullopt},
      {"unreduced, rotating at 30 deg", analysis::Reduction::kNone, linear::Frame::kRotating, 30.0}};
  for (const Setting& st : settings) {
    INFO(st.what);
    o.linearize.reduce = st.reduce;
    o.linearize.frame = st.frame;
    o.linearize.azimuth_deg = st.azimuth_deg;
    o.of = analysis::SensitivityOf::kEigenvalues;
    const auto e = analysis::sensitivity(t.c, *t.model, params, o);
    o.of = analysis::SensitivityOf::kLinear;
    const auto l = analysis::sensitivity(t.c, *t.model, params, o);
    const auto& es = *e.eigenvalue_sensitivity;
    const Eigen::Index n = es.decomposition.eigenvalues.size();
    REQUIRE(n == l.linear->model.A.rows());
    if (!ad::has_second_order()) {
      for (const auto& p : e.parameters) CHECK(p.linear == "difference");
      continue;
    }
    CHECK(e.model_rebuilds == 8);
    int compared = 0;
    for (size_t k = 0; k < params.size(); ++k) {
      INFO(params[k].name);
      CHECK(e.parameters[k].linear == (k < n_seeded ? "ad" : "difference"));
      // (the differenced ones: the forms' partials at the held trim against differences along the
      // trim's tangent, both Richardson-extrapolated, O(h^4))
      const double tolerance = k < n_seeded ? 1e-9 : 1e-8;  // (3e-10 at most in the run that set it)
      const Eigen::VectorXcd from_dA = linear::eigenvalue_derivatives(es.decomposition, l.linear_sensitivity->A[k]);
      const Eigen::VectorXcd bilinear = es.d_dp.col(static_cast<Eigen::Index>(k));
      double scale = 0.0;
      const auto has_derivative = [&](Eigen::Index i) {
        return es.decomposition.simple[static_cast<size_t>(i)] || es.decomposition.semisimple[static_cast<size_t>(i)];
      };
      for (Eigen::Index i = 0; i < n; ++i)
        if (has_derivative(i)) scale = std::max(scale, std::abs(from_dA(i)));
      for (Eigen::Index i = 0; i < n; ++i) {
        if (!has_derivative(i)) {
          CHECK(std::isnan(bilinear(i).real()));
          continue;
        }
        INFO("eigenvalue " << es.decomposition.eigenvalues(i) << ": w dA v " << from_dA(i) << ", bilinear "
                           << bilinear(i));
        CHECK(std::abs(bilinear(i) - from_dA(i)) <= tolerance * scale);
        ++compared;
      }
    }
    CHECK(compared >= 8 * static_cast<int>(params.size()));
  }
}

TEST_CASE("a case document parsed once builds the cases its overrides describe", "[io][sensitivity]") {
  const CaseDocument doc("uh60a", {"rotor.blade.mass=7.0"});
  CHECK(doc.number("rotor.blade.mass") == 7.0);
  const Case a = doc.build({"rotor.aero.lift_slope=6.0"});
  const Case b = load_case("uh60a", {"rotor.blade.mass=7.0", "rotor.aero.lift_slope=6.0"});
  CHECK(a.helicopter.rotor.aero.lift_slope == 6.0);
  CHECK(a.helicopter.rotor.blade_mass == b.helicopter.rotor.blade_mass);
  CHECK(a.helicopter.rotor.blade_mass == 7.0);
  // the document is unchanged by a build
  CHECK(doc.build().helicopter.rotor.aero.lift_slope == load_case("uh60a").helicopter.rotor.aero.lift_slope);
  CHECK_THROWS_AS(doc.build({"rotor.aero.lift_slope=-1.0"}), CaseError);
  CHECK_THROWS_AS(doc.number("rotor.no_such_key"), CaseError);
  CHECK_THROWS_AS(CaseDocument("uh60a", {"rotor.blade.mass=\"heavy\""}), CaseError);
}
