// The integration structure of the seed's figure 22 (sim/blocks.h, sim/closed_loop.h): user
// blocks with exact derivatives, the wiring's checks, the initial conditions of figure 23 in
// closed form, a rate-feedback loop around a fuselage yaw DOF against its exact solution, the
// closed-loop linear model against differences of the closed-loop right-hand side, and a pitch
// damper on the UH-60A changing the response as the closed-loop linear model predicts.
#include "ad/jacobian.h"
#include "core/layout.h"
#include "io/case_file.h"
#include "io/model_from_case.h"
#include "linear/modes.h"
#include "linear/trim_linearization.h"
#include "sim/closed_loop.h"
#include "support.h"
#include "trim/harmonic_balance.h"
#include "trim/trim_run.h"

#include <catch2/catch.hpp>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <complex>
#include <memory>

using namespace rotorad;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A nonlinear user block: x' = -x^3 + tanh(u0) - 0.5 x u1, y = [sin x0 + u0^2, x0 x1].
struct NonlinearDynamics {
  template <class T>
  void operator()(const VectorX<T>& x, const VectorX<T>& u, VectorX<T>& x_dot, VectorX<T>& y) const {
    using std::sin;
    using std::tanh;
    x_dot.resize(2);
    y.resize(2);
    x_dot(0) = -x(0) * x(0) * x(0) + tanh(u(0)) - 0.5 * x(0) * u(1);
    x_dot(1) = x(0) - 2.0 * x(1);
    y(0) = sin(x(0)) + u(0) * u(0);
    y(1) = x(0) * x(1);
  }
};

// A nonlinear actuator: x' = 10 (u - x), y = 2 x + x^3.
struct Cubic {
  template <class T>
  void operator()(const VectorX<T>& x, const VectorX<T>& u, VectorX<T>& x_dot, VectorX<T>& y) const {
    x_dot = 10.0 * (u - x);
    y.resize(1);
    y(0) = 2.0 * x(0) + x(0) * x(0) * x(0);
  }
};

std::shared_ptr<const sim::Block> nonlinear_block() {
  return std::make_shared<sim::BlockAdapter<NonlinearDynamics>>(NonlinearDynamics{}, "nonlinear", 2, 2, 2, true);
}

Eigen::MatrixXd m(std::initializer_list<std::initializer_list<double>> rows) {
  Eigen::MatrixXd r(rows.size(), rows.begin()->size());
  int i = 0;
  for (const auto& row : rows) {
    int j = 0;
    for (double v : row) r(i, j++) = v;
    ++i;
  }
  return r;
}

std::vector<std::string> output_names(const Model& model) {
  const auto n = layout_names(model.layout(), false, true, false);
  return {n.y.begin(), n.y.end()};
}

}  // namespace

TEST_CASE("user blocks: exact AD Jacobians, sizes and linear blocks", "[sim][blocks]") {
  const auto b = nonlinear_block();
  const Eigen::Vector2d x(0.3, -0.7), u(0.4, 1.1);
  const sim::BlockLinearization L = sim::linearize_block(*b, x, u);
  // central differences of the double evaluation
  const double h = 1e-6;
  Eigen::VectorXd xp, yp, xm, ym;
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector2d x1 = x, x2 = x, u1 = u, u2 = u;
    (j < 2 ? x1(j) : u1(j - 2)) += h;
    (j < 2 ? x2(j) : u2(j - 2)) -= h;
    sim::evaluate_block(*b, x1, u1, xp, yp);
    sim::evaluate_block(*b, x2, u2, xm, ym);
    const Eigen::VectorXd dx = (xp - xm) / (2 * h), dy = (yp - ym) / (2 * h);
    const Eigen::VectorXd ad_dx = j < 2 ? Eigen::VectorXd(L.A.col(j)) : Eigen::VectorXd(L.B.col(j - 2));
    const Eigen::VectorXd ad_dy = j < 2 ? Eigen::VectorXd(L.C.col(j)) : Eigen::VectorXd(L.D.col(j - 2));
    CHECK((dx - ad_dx).cwiseAbs().maxCoeff() < 1e-8);
    CHECK((dy - ad_dy).cwiseAbs().maxCoeff() < 1e-8);
  }
  CHECK(L.A(0, 0) == Approx(-3 * 0.09 - 0.5 * 1.1));  // closed form of one entry

  const auto lin =
      sim::linear_block("lin", m({{-2.0}}), m({{1.0, 3.0}}), m({{4.0}, {5.0}}), m({{0.0, 0.0}, {0.0, 1.0}}));
  const sim::BlockLinearization Ll =
      sim::linearize_block(*lin, Eigen::VectorXd::Constant(1, 0.2), Eigen::Vector2d(1, 2));
  CHECK(Ll.A(0, 0) == -2.0);
  CHECK(Ll.B(0, 1) == 3.0);
  CHECK(Ll.C(1, 0) == 5.0);
  CHECK(Ll.D(1, 1) == 1.0);
  CHECK(lin->has_feedthrough());
  CHECK_FALSE(sim::zero_block("z", 2, 3)->has_feedthrough());
  CHECK_THROWS_WITH(sim::linear_block("bad", m({{1.0}}), m({{1.0}, {2.0}}), m({{1.0}}), m({{0.0}})),
                    Catch::Contains("bad") && Catch::Contains("B has 2 rows"));
  CHECK_THROWS_WITH(sim::linear_block("bad", m({{NAN}}), m({{1.0}}), m({{1.0}}), m({{0.0}})),
                    Catch::Contains("finite"));
}

TEST_CASE("block wiring: defaults, names and the checks of figure 22", "[sim][blocks]") {
  const sim::PlantSignals plant{{"pitch_0", "pitch_1s", "theta_0TR"}, {"a_z", "q", "r"}, {"theta_y", "theta_y_dot"}};
  {  // the default open loop: identity P and A, commands = the controls, no block states
    const sim::BlockWiring w(sim::BlockDiagram{}, plant);
    CHECK(w.states() == 0);
    CHECK(w.command_names() == plant.controls);
    const auto ic = sim::block_initial_conditions(w, Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::VectorXd(0));
    CHECK((ic.u_P - Eigen::Vector3d(0.1, -0.2, 0.3)).norm() == 0.0);
  }
  sim::BlockDiagram d;
  d.S = {sim::linear_block("gyro", m({{-50.0}}), m({{50.0}}), m({{1.0}}), m({{0.0}})), {"q"}, {}};
  d.C = {sim::linear_block("damper", Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0), m({{0.2}})),
         {},
         {"pitch_1s"}};
  const sim::BlockWiring w(d, plant);
  CHECK(w.states() == 1);
  CHECK(w.state_names() == std::vector<std::string>{"S_x1"});
  CHECK(w.feedback_to_actuator() == std::vector<int>{1});
  CHECK(w.sensor_output_names() == std::vector<std::string>{"S_1"});

  auto fails = [&](sim::BlockDiagram bad, const std::string& text) {
    INFO(text);
    CHECK_THROWS_WITH(sim::BlockWiring(bad, plant), Catch::Contains(text));
  };
  sim::BlockDiagram bad = d;
  bad.S.inputs = {"q_dot"};
  fails(bad, "unknown signal \"q_dot\" of G");
  bad = d;
  bad.C.outputs = {"pitch_9"};
  fails(bad, "unknown signal \"pitch_9\"");
  bad = d;
  bad.S.block = sim::linear_block("leaky", m({{-50.0}}), m({{50.0}}), m({{1.0}}), m({{0.5}}));
  fails(bad, "may not depend on its input");
  bad = d;
  bad.S.inputs = {};
  fails(bad, "name the 1 signals of G");
  bad = d;
  bad.A = {sim::identity_block("A2", 2), {}, {}};
  fails(bad, "has 2 outputs (the controls it drives), and there are 3");
  // more commands than driven controls: the Newton solve of figure 23 is not square
  bad = d;
  bad.P = {sim::linear_block("P4", Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 4), Eigen::MatrixXd(3, 0),
                             Eigen::MatrixXd::Ones(3, 4)),
           {"a", "b", "c", "d"},
           {}};
  const sim::BlockWiring w4(bad, plant);
  CHECK_THROWS_WITH(sim::block_initial_conditions(w4, Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(1)),
                    Catch::Contains("as many commands"));
}

TEST_CASE("initial conditions of the blocks (figure 23) in closed form", "[sim][blocks]") {
  // P: lag x' = -x + u, y = x; A: x' = -20 x + 20 u, y = 2 x (DC gain 2); S: x' = 50 (u - x),
  // y = x; C: y = K u. At rest: x_S = u_S0, y_C = K u_S0, x_A = u_G0 / 2 = u_A = y_P + y_C,
  // x_P = y_P = u_P.
  const double K = -0.3, u_G0 = 0.17, u_S0 = 0.05;
  sim::BlockDiagram d;
  d.P = {sim::linear_block("P", m({{-1.0}}), m({{1.0}}), m({{1.0}}), m({{0.0}})), {}, {}};
  d.A = {sim::linear_block("A", m({{-20.0}}), m({{20.0}}), m({{2.0}}), m({{0.0}})), {}, {"pitch_1s"}};
  d.S = {sim::linear_block("S", m({{-50.0}}), m({{50.0}}), m({{1.0}}), m({{0.0}})), {"q"}, {}};
  d.C = {sim::linear_block("C", Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0), m({{K}})), {}, {}};
  const sim::PlantSignals plant{{"pitch_0", "pitch_1s"}, {"q"}, {}};
  const sim::BlockWiring w(d, plant);
  REQUIRE(w.states() == 3);
  const auto ic = sim::block_initial_conditions(w, Eigen::Vector2d(0.3, u_G0), Eigen::VectorXd::Constant(1, u_S0));
  const double x_A = u_G0 / 2.0, y_P = x_A - K * u_S0;
  CHECK(ic.x_blocks(w.offset(sim::BlockRole::kPrecompensator)) == Approx(y_P).epsilon(1e-12));
  CHECK(ic.x_blocks(w.offset(sim::BlockRole::kActuator)) == Approx(x_A).epsilon(1e-12));
  CHECK(ic.x_blocks(w.offset(sim::BlockRole::kSensor)) == Approx(u_S0).epsilon(1e-12));
  CHECK(ic.u_P(0) == Approx(y_P).epsilon(1e-12));
  CHECK(ic.iterations > 0);
  // a sensor at a large trim value with a large feedback gain (a governor on psi' = 27 rad/s):
  // x_S = u_S0 and the command absorbs the feedback offset
  {
    sim::BlockDiagram g;
    g.S = {sim::linear_block("rpm", m({{-20.0}}), m({{20.0}}), m({{1.0}}), m({{0.0}})), {"q"}, {}};
    g.C = {sim::linear_block("gov", Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0), m({{-2e4}})),
           {},
           {"pitch_1s"}};
    const sim::BlockWiring wg(g, plant);
    const auto icg = sim::block_initial_conditions(wg, Eigen::Vector2d(0.3, 0.1), Eigen::VectorXd::Constant(1, 27.0));
    CHECK(icg.x_blocks(0) == Approx(27.0).epsilon(1e-14));
    CHECK(icg.u_P(1) == Approx(0.1 + 2e4 * 27.0).epsilon(1e-14));
    CHECK(icg.u_P(0) == Approx(0.3).epsilon(1e-14));
  }
  // a nonlinear actuator (user block): y = 2 x + x^3 at rest x = u, solved by Newton
  sim::BlockDiagram dn;
  dn.A = {std::make_shared<sim::BlockAdapter<Cubic>>(Cubic{}, "cubic", 1, 1, 1, false), {}, {"pitch_1s"}};
  const sim::BlockWiring wn(dn, plant);
  const auto icn = sim::block_initial_conditions(wn, Eigen::Vector2d(0.3, 0.5), Eigen::VectorXd(0));
  const double x = icn.x_blocks(0);
  CHECK(2 * x + x * x * x == Approx(0.5).epsilon(1e-12));
  CHECK(icn.u_P(0) == Approx(x).epsilon(1e-12));
}

TEST_CASE("yaw-rate feedback on a free fuselage matches the exact closed-loop solution", "[sim][blocks][physics]") {
  // A rotor on the rotor-speed DOF in vacuum on a fuselage free in yaw, blades clamped: the drive
  // torque Tq acts between them, theta_z'' = alpha Tq exactly (no aerodynamics, a vertical
  // shaft: no gyroscopic coupling). Rate gyro S: x_S' = (r - x_S) / tau; feedback C: Tq = K x_S
  // with alpha K = -c; a torque command step R. The closed loop is linear,
  //   [theta_z'', x_S'] = [[0, alpha K], [1/tau, -1/tau]] [theta_z', x_S] + [alpha R, 0],
  // whose solution comes from the matrix exponential. Without C the rate ramps at alpha R.
  HelicopterParameters p = test::simple_helicopter(4, HingeSequence::kFlpt);
  p.rotor.hub_inertia = Eigen::Vector3d(0.3, 0.3, 0.7).asDiagonal();
  const Model model(p);
  const Layout& L = model.layout();
  Selection s;
  s.fixed_dofs = {kThetaZ};
  s.fixed_rate_dofs = {kThetaZ, kPsi};
  s.fixed_equations = {kThetaZ, kPsi};
  s.fixed_controls = {kTorque};
  const Eigen::VectorXd X0 = test::spinning_state(model);
  const sim::Simulator G(model, s, X0);
  REQUIRE(G.state_names() == std::vector<std::string>{"theta_z", "psi", "theta_z_dot", "psi_dot"});
  // alpha from the 2 x 2 mass matrix of (theta_z, psi) and the torque's column
  Eigen::MatrixXd dE, dY;
  ad::jacobian(model, sim::Simulator::representation(), X0, {L.fdd() + kThetaZ, L.fdd() + kPsi, L.u() + kTorque}, dE,
               dY);
  Eigen::Matrix2d Mz;
  Mz << dE(L.f_eq() + kThetaZ, 0), dE(L.f_eq() + kThetaZ, 1), dE(L.f_eq() + kPsi, 0), dE(L.f_eq() + kPsi, 1);
  const Eigen::Vector2d acc = -Mz.inverse() * Eigen::Vector2d(dE(L.f_eq() + kThetaZ, 2), dE(L.f_eq() + kPsi, 2));
  const double alpha = acc(0);
  REQUIRE(std::abs(alpha) > 1e-3);
  const double c = 2.0, tau = 0.05, K = -c / alpha, R = 1.0 / alpha;  // alpha R = 1 rad/s^2

  sim::BlockDiagram d;
  d.S = {sim::linear_block("gyro", m({{-1.0 / tau}}), m({{1.0 / tau}}), m({{1.0}}), m({{0.0}})), {"theta_z_dot"}, {}};
  d.C = {sim::linear_block("yaw damper", Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0), m({{K}})),
         {},
         {}};
  const auto names = output_names(model);
  const sim::ClosedLoopSimulator cl(G, d, names);
  REQUIRE(cl.size() == 5);
  CHECK(cl.initial_conditions().x_blocks.norm() == 0.0);
  const Eigen::VectorXd dr = Eigen::VectorXd::Constant(1, R);
  const sim::OdeRhs f = [&](double t, const Eigen::VectorXd& w, Eigen::VectorXd& dw) { cl.derivative(t, w, dr, dw); };
  sim::RkOptions o;
  o.rtol = o.atol = 1e-9;
  const auto times = sim::output_grid(0.0, 3.0, 7);
  const auto sol = sim::integrate(f, 0.0, cl.initial_state(), times, o);
  Eigen::Matrix3d M;
  M << 0.0, alpha * K, alpha * R, 1.0 / tau, -1.0 / tau, 0.0, 0.0, 0.0, 0.0;
  for (size_t k = 0; k < sol.t.size(); ++k) {
    const Eigen::Vector3d exact = (M * sol.t[k]).exp() * Eigen::Vector3d(0.0, 0.0, 1.0);
    INFO("t = " << sol.t[k]);
    CHECK(sol.z[k](2) == Approx(exact(0)).margin(1e-7));  // theta_z'
    CHECK(sol.z[k](4) == Approx(exact(1)).margin(1e-7));  // the gyro's state
  }
  // the loop settles at the rate where the feedback cancels the command, -R / K = 1 / c
  CHECK(sol.z.back()(2) == Approx(1.0 / c).epsilon(0.02));
  // open loop: the rate ramps
  const sim::OdeRhs fo = [&](double t, const Eigen::VectorXd& z, Eigen::VectorXd& dz) { G.derivative(t, z, dr, dz); };
  const auto open = sim::integrate(fo, 0.0, G.initial_state(), times, o);
  CHECK(open.z.back()(2) == Approx(3.0).epsilon(1e-6));

  // the closed-loop linear model has the eigenvalues of M's upper block (plus theta_z's zero)
  const linear::Linearizer lin(model, s, linear::Frame::kRotating);
  const linear::StateSpace Gss = lin.linearize(lin.from_rotating(X0));
  const sim::BlockWiring w(d, sim::plant_signals(Gss));
  const linear::StateSpace Css = sim::closed_loop_model(Gss, w, cl.initial_conditions());
  const Eigen::VectorXcd ev = Css.A.eigenvalues();
  const Eigen::VectorXcd expected = M.topLeftCorner<2, 2>().eigenvalues();
  for (int i = 0; i < expected.size(); ++i) {
    double best = INFINITY;
    for (int j = 0; j < ev.size(); ++j) best = std::min(best, std::abs(ev(j) - expected(i)));
    CHECK(best < 1e-9 * std::abs(expected(i)));
  }
  CHECK(Css.B(linear::index_of(Css.states, "theta_z_dot"), 0) ==
        Approx(alpha).epsilon(1e-12));  // the command drives theta_z'' through the plant
}

TEST_CASE("UH-60A pitch damper: the closed-loop linear model is the closed loop's exact Jacobian", "[sim][blocks]") {
  // In rotating coordinates at blade azimuth 0 the linear model of G is the Jacobian of the
  // simulator's z' at t = 0, so the combined model must equal central differences of the
  // closed-loop right-hand side in the states and the commands.
  const Case c = load_case("uh60a");
  const Model model(build_model(c));
  const test::Trimmed tr = test::trim_at_knots(model, c, 100.0);
  const sim::Simulator G(model, c.integration.selection, tr.hb->state_at(tr.V, 0.0));
  sim::BlockDiagram d;
  d.P = {sim::linear_block("prefilter", m({{-5.0}}), m({{5.0, 0.0, 0.0, 0.0}}), m({{0.0}, {0.2}, {0.0}, {0.0}}),
                           Eigen::MatrixXd::Identity(4, 4)),
         {},
         {}};
  d.A = {sim::linear_block("servo", -30.0 * Eigen::MatrixXd::Identity(4, 4), 30.0 * Eigen::MatrixXd::Identity(4, 4),
                           Eigen::MatrixXd::Identity(4, 4), Eigen::MatrixXd::Zero(4, 4)),
         {},
         {}};
  d.S = {sim::linear_block("gyros", -50.0 * Eigen::MatrixXd::Identity(2, 2), 50.0 * Eigen::MatrixXd::Identity(2, 2),
                           Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 2)),
         {"q", "theta_x_dot"},
         {"q_m", "p_m"}};
  d.C = {sim::linear_block("dampers", m({{-1.0}}), m({{1.0, 0.0}}), m({{0.1}, {0.0}}), m({{-0.2, 0.0}, {0.0, 0.1}})),
         {"q_m", "p_m"},
         {"pitch_1s", "pitch_1c"}};
  const sim::ClosedLoopSimulator cl(G, d, output_names(model));
  const int n = cl.size(), nr = 4;
  REQUIRE(n == G.size() + 1 + 4 + 2 + 1);

  // (at the accelerations the simulator solves for: the harmonic-balance trim's own differ by
  // its truncation, and the Jacobian with respect to q includes dM/dq times the acceleration)
  const linear::Linearizer lin(model, c.integration.selection, linear::Frame::kRotating);
  Eigen::VectorXd dz0, X_solved;
  G.derivative(0.0, G.initial_state(), Eigen::VectorXd::Zero(G.inputs()), dz0, &X_solved);
  const linear::StateSpace Gss = lin.linearize(lin.from_rotating(X_solved));
  REQUIRE(Gss.states.size() == G.state_names().size());
  for (size_t i = 0; i < Gss.states.size(); ++i) REQUIRE(Gss.states[i].name == G.state_names()[i]);
  const sim::BlockWiring w(d, sim::plant_signals(Gss));
  const linear::StateSpace Css = sim::closed_loop_model(Gss, w, cl.initial_conditions());
  REQUIRE(Css.A.rows() == n);
  REQUIRE(Css.B.cols() == nr);

  const Eigen::VectorXd w0 = cl.initial_state();
  Eigen::MatrixXd A_fd(n, n), B_fd(n, nr);
  Eigen::VectorXd fp, fm, r0 = Eigen::VectorXd::Zero(nr);
  for (int j = 0; j < n + nr; ++j) {
    Eigen::VectorXd wp = w0, wm = w0, rp = r0, rm = r0;
    const double h = 1e-6 * (1.0 + (j < n ? std::abs(w0(j)) : 0.0));
    (j < n ? wp(j) : rp(j - n)) += h;
    (j < n ? wm(j) : rm(j - n)) -= h;
    cl.derivative(0.0, wp, rp, fp);
    cl.derivative(0.0, wm, rm, fm);
    (j < n ? A_fd.col(j) : B_fd.col(j - n)) = (fp - fm) / (2 * h);
  }
  for (int i = 0; i < n; ++i) {
    const double scale = 1.0 + A_fd.row(i).cwiseAbs().maxCoeff();
    INFO("row " << i << " " << cl.state_names()[i]);
    CHECK((Css.A.row(i) - A_fd.row(i)).cwiseAbs().maxCoeff() < 1e-5 * scale);
    CHECK((Css.B.row(i) - B_fd.row(i)).cwiseAbs().maxCoeff() < 1e-5 * (1.0 + B_fd.row(i).cwiseAbs().maxCoeff()));
  }
  // and the blocks' part of A is not trivially zero
  CHECK(Css.A.bottomRightCorner(8, 8).cwiseAbs().maxCoeff() > 1.0);
  CHECK(Css.A.topRightCorner(G.size(), 8).cwiseAbs().maxCoeff() > 1e-3);
}

TEST_CASE("UH-60A at 100 kt: a pitch-rate damper changes the response as the linear model predicts",
          "[sim][blocks][physics]") {
  // S: a pitch-rate gyro (20 ms lag) on the body rate q; C: pitch_1s = K q_m. A 0.2-deg
  // longitudinal-cyclic command step: the nonlinear closed loop follows the closed-loop A0
  // model, whose pitch mode the damper moves, and differs from the open loop by far more
  // than the nonlinear-linear gap.
  const Case c = load_case("uh60a");
  const Model model(build_model(c));
  const Layout& L = model.layout();
  const test::Trimmed tr = test::trim_at_knots(model, c, 100.0);
  const sim::Simulator G(model, c.integration.selection, tr.hb->state_at(tr.V, 0.0));
  const auto names = output_names(model);
  const int iq = static_cast<int>(std::find(names.begin(), names.end(), "q") - names.begin());
  REQUIRE(iq < L.size_y());
  sim::BlockDiagram d;
  d.S = {sim::linear_block("gyro", m({{-50.0}}), m({{50.0}}), m({{1.0}}), m({{0.0}})), {"q"}, {}};
  d.C = {sim::linear_block("damper", Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0), m({{-0.2}})),
         {},
         {"pitch_1s"}};
  const sim::ClosedLoopSimulator cl(G, d, names);
  const int i1s = 1;  // pitch_1s among the commands
  REQUIRE(cl.wiring().command_names()[i1s] == "pitch_1s");
  const double step = 0.2 * kPi / 180.0, tf = 4.0;
  Eigen::VectorXd dr = Eigen::VectorXd::Zero(4);
  dr(i1s) = step;
  sim::RkOptions o;
  o.rtol = o.atol = 1e-5;
  const auto times = sim::output_grid(0.0, tf, 41);
  Eigen::VectorXd dw, Y;
  const sim::OdeRhs fc = [&](double t, const Eigen::VectorXd& w, Eigen::VectorXd& out) {
    cl.derivative(t, w, dr, out);
  };
  const auto nl = sim::integrate(fc, 0.0, cl.initial_state(), times, o);
  std::vector<double> q_closed, q_open;
  for (size_t k = 0; k < nl.t.size(); ++k) {
    cl.derivative(nl.t[k], nl.z[k], dr, dw, nullptr, &Y);
    q_closed.push_back(Y(iq));
  }
  const sim::OdeRhs fo = [&](double t, const Eigen::VectorXd& z, Eigen::VectorXd& out) { G.derivative(t, z, dr, out); };
  const auto ol = sim::integrate(fo, 0.0, G.initial_state(), times, o);
  for (size_t k = 0; k < ol.t.size(); ++k) {
    G.derivative(ol.t[k], ol.z[k], dr, dw, nullptr, &Y);
    q_open.push_back(Y(iq));
  }
  // the closed-loop A0 model (nonrotating, averaged over the period) for the same command
  const linear::Linearizer lin(model, c.integration.selection, linear::Frame::kNonrotating);
  const linear::StateSpace Gss = linear::averaged_model(lin, *tr.hb, tr.V, c.linearization.azimuth_points);
  const sim::BlockWiring w(d, sim::plant_signals(Gss));
  const linear::StateSpace Css = sim::closed_loop_model(Gss, w, cl.initial_conditions());
  const int lq = linear::index_of(Css.outputs, "q");
  REQUIRE(lq >= 0);
  const sim::OdeRhs fl = [&](double, const Eigen::VectorXd& x, Eigen::VectorXd& out) { out = Css.A * x + Css.B * dr; };
  const auto ls = sim::integrate(fl, 0.0, Eigen::VectorXd::Zero(Css.A.rows()), times, o);
  const double q_trim = q_closed.front();
  double peak = 0.0, gap = 0.0, open_gap = 0.0;
  for (size_t k = 0; k < times.size(); ++k) {
    const double q_lin = (Css.C.row(lq) * ls.z[k] + Css.D.row(lq) * dr)(0);
    peak = std::max(peak, std::abs(q_lin));
    gap = std::max(gap, std::abs(q_closed[k] - q_trim - q_lin));
    open_gap = std::max(open_gap, std::abs(q_open[k] - q_closed[k]));
  }
  INFO("peak closed-loop q " << peak << " rad/s, nonlinear-linear gap " << gap << ", open-closed gap " << open_gap);
  CHECK(gap < 0.06 * peak);
  CHECK(open_gap > 0.5 * peak);
  // the damper's effect in the eigenvalues: the phugoid (the lowest-frequency oscillatory root)
  // is about twice as damped (open loop 0.13 rad/s at 0.17, closed 0.10 rad/s at 0.35)
  const Eigen::VectorXcd ev_open = Gss.A.eigenvalues(), ev_closed = Css.A.eigenvalues();
  auto phugoid_damping = [](const Eigen::VectorXcd& ev) {
    std::complex<double> best(0.0, INFINITY);
    for (int i = 0; i < ev.size(); ++i)
      if (ev(i).imag() > 1e-6 && ev(i).imag() < best.imag()) best = ev(i);
    return -best.real() / std::abs(best);
  };
  auto max_real = [](const Eigen::VectorXcd& ev) {
    double r = -INFINITY;
    for (int i = 0; i < ev.size(); ++i) r = std::max(r, ev(i).real());
    return r;
  };
  INFO("phugoid damping open " << phugoid_damping(ev_open) << ", closed " << phugoid_damping(ev_closed));
  CHECK(phugoid_damping(ev_closed) > 1.5 * phugoid_damping(ev_open));
  // the same damper with the wrong sign destabilises the loop (the check can fail)
  sim::BlockDiagram wrong = d;
  wrong.C.block =
      sim::linear_block("anti-damper", Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0), m({{0.2}}));
  const linear::StateSpace Wss =
      sim::closed_loop_model(Gss, sim::BlockWiring(wrong, sim::plant_signals(Gss)), cl.initial_conditions());
  CHECK(max_real(Wss.A.eigenvalues()) > max_real(ev_open) + 0.05);
}
