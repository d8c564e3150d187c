// The trim load budget (trim/moment_budget.h): its components rebuild the fixed equations'
// revolution-averaged residual to round-off (at a trim and away from it), its main-rotor line is
// the hub loads that evaluate reports, its main-rotor parts add up to that line, and at a trim
// the total vanishes against the components; the CLI prints it in JSON and text.
#include "core/helicopter.h"
#include "io/budget_json.h"
#include "io/model_from_case.h"
#include "support.h"
#include "trim/moment_budget.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace rotorad;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Revolution averages of the fixed equations E(f_eq .. f_eq + 5) at the trim's azimuths, and of
// the hub loads that evaluate reports (force, moment about the hub).
struct Averages {
  Eigen::VectorXd E_fixed = Eigen::VectorXd::Zero(6);
  Eigen::Vector3d hub_force = Eigen::Vector3d::Zero(), hub_moment = Eigen::Vector3d::Zero();
};

Averages averages(const trim::HarmonicBalance& hb, const Eigen::VectorXd& V) {
  const Model& model = hb.model();
  const Layout& L = model.layout();
  Averages a;
  const int M = hb.azimuth_points();
  Eigen::VectorXd E(L.size_e()), Y(L.size_y());
  for (int m = 0; m < M; ++m) {
    const Eigen::VectorXd X = hb.state_at(V, 2.0 * kPi * m / M);
    RotorSummary<double> s;
    evaluate<double>(model, trim::HarmonicBalance::representation(), X, E, Y, &s);
    a.E_fixed += E.segment(L.f_eq(), 6) / M;
    a.hub_force += s.hub_force_F / M;
    a.hub_moment += s.hub_moment_F / M;
  }
  return a;
}

double scale_of(const trim::MomentBudget& b) {
  double s = 0.0;
  for (const auto& e : b.components)
    s = std::max({s, e.force_F.cwiseAbs().maxCoeff(), e.moment_F.cwiseAbs().maxCoeff()});
  return s;
}

void check_budget(const trim::HarmonicBalance& hb, const Eigen::VectorXd& V) {
  const trim::MomentBudget b = trim::moment_budget(hb, V);
  const Averages a = averages(hb, V);
  const double scale = scale_of(b);
  REQUIRE(scale > 0.0);
  // the components rebuild the averaged fixed equations (moments about the Euler axes, forces in I)
  for (int i = 0; i < 3; ++i) {
    CHECK(b.residual_moment(i) == Approx(a.E_fixed(i)).margin(1e-11 * scale));
    CHECK(b.residual_force(i) == Approx(a.E_fixed(3 + i)).margin(1e-11 * scale));
  }
  // the main rotor is the hub's loads, moved to the c.g.
  const trim::BudgetEntry* mr = trim::find_entry(b.components, "main_rotor");
  REQUIRE(mr);
  const Model& model = hb.model();
  const Eigen::Vector3d p_ch = model.p_mh_F() - model.p_mc_F();
  for (int i = 0; i < 3; ++i) {
    CHECK(mr->force_F(i) == Approx(a.hub_force(i)).margin(1e-11 * scale));
    CHECK(mr->moment_F(i) == Approx((a.hub_moment + p_ch.cross(a.hub_force))(i)).margin(1e-11 * scale));
    CHECK(b.hub_moment_F(i) == Approx(a.hub_moment(i)).margin(1e-11 * scale));
  }
  // the main rotor's parts add up to it
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
  for (const auto& e : b.main_rotor_parts) f += e.force_F, m += e.moment_F;
  CHECK((f - mr->force_F).norm() <= 1e-11 * scale);
  CHECK((m - mr->moment_F).norm() <= 1e-11 * scale);
}

}  // namespace

TEST_CASE("budget components sum to the fixed equations' residual, at a trim and away from it", "[budget]") {
  const Case c = load_case("uh60a");
  const Model model = build_model(c);
  const test::Trimmed t = test::trim_at_knots(model, c, 100.0);
  SECTION("at the trim: the total vanishes against the components") {
    check_budget(*t.hb, t.V);
    const trim::MomentBudget b = trim::moment_budget(*t.hb, t.V);
    const double scale = scale_of(b);
    CHECK(b.total.force_F.norm() <= 1e-6 * scale);
    CHECK(b.total.moment_F.norm() <= 1e-6 * scale);
    // a 100 kt trim: the fuselage's weight, the rotor's lift and the stabilator's down-load are there
    const double weight = model.parameters().fuselage.mass * model.parameters().environment.gravity;
    CHECK(trim::find_entry(b.components, "gravity")->force_F.norm() == Approx(weight).epsilon(1e-12));
    CHECK(trim::find_entry(b.components, "main_rotor")->force_F(2) < -0.9 * weight);
    CHECK(trim::find_entry(b.components, "inertia")->force_F.norm() <= 1e-9 * weight);  // steady, straight
  }
  SECTION("away from the trim, the budget still adds up to the (non-zero) residual") {
    Eigen::VectorXd V = t.V;
    for (int i = 0; i < V.size(); ++i) V(i) += 0.01 * std::sin(1.0 + i);
    check_budget(*t.hb, V);
    const trim::MomentBudget b = trim::moment_budget(*t.hb, V);
    CHECK(b.residual_moment.norm() > 1e-3 * scale_of(b));
  }
  SECTION("the hinge-offset part of the hub moment is most of it (articulated rotor)") {
    const trim::MomentBudget b = trim::moment_budget(*t.hb, t.V);
    // the flap hinge carries no moment; the rest passes the lag damper and the pitch bearing
    // (the blades' aerodynamic and inertial pitching moments)
    const Eigen::Vector2d hub = b.hub_moment_F.head<2>(), offset = b.hinge_offset_moment_F.head<2>();
    CHECK((hub - offset).norm() <= 0.2 * hub.norm());
  }
}

TEST_CASE("budget JSON and text name every component", "[budget]") {
  trim::MomentBudget b;
  b.components = {{"main_rotor", {1, 2, 3}, {4, 5, 6}}, {"gravity", {-1, -2, -3}, {0, 0, 0}}};
  b.total = {"total", {0, 0, 0}, {4, 5, 6}};
  b.units = "ft-slug-s";
  const nlohmann::json j = budget_json(b);
  CHECK(j["components"].size() == 2);
  CHECK(j["components"][0]["name"] == "main_rotor");
  CHECK(j["components"][0]["moment"][1].get<double>() == 5.0);
  CHECK(j["total"]["moment"][2].get<double>() == 6.0);
  const std::string text = budget_table(b);
  CHECK(text.find("main_rotor") != std::string::npos);
  CHECK(text.find("total") != std::string::npos);
}

TEST_CASE("rotorad trim and linearize --json report the budget", "[budget][cli]") {
  const auto r = test::run_cli("trim uh60a --speed 100 --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.output);
  REQUIRE(j.contains("budget"));
  double sum_m = 0.0;
  for (const auto& e : j["budget"]["components"]) sum_m += e["moment"][1].get<double>();
  CHECK(sum_m == Approx(j["budget"]["total"]["moment"][1].get<double>()).margin(1e-6));
  std::vector<std::string> names;
  for (const auto& e : j["budget"]["components"]) names.push_back(e["name"]);
  for (const char* n : {"main_rotor", "fuselage_aero", "stabilator_left", "stabilator_right", "fin", "tail_rotor",
                        "gravity", "inertia"})
    CHECK(std::find(names.begin(), names.end(), n) != names.end());
  const auto text = test::run_cli("trim uh60a --speed 100");
  CHECK(text.output.find("load budget about the c.g.") != std::string::npos);
  const auto lin = test::run_cli("linearize uh60a --speed 100 --reduce body8 --json");
  REQUIRE(lin.exit_code == 0);
  CHECK(nlohmann::json::parse(lin.output)["trim"].contains("budget"));
}
