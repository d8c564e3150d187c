// The [tail] table of a case (docs/case-format.md): surfaces, their schedules, the tail rotor and its wake.
#include "io/case_sections.h"

#include "core/layout.h"
#include "core/tail_rotor.h"
#include "core/units.h"

#include <fmt/format.h>

namespace rotorad::case_reader {

namespace {

// Strictly increasing angles in (0, pi/2) for the break points of figures 14-15.
void check_break_angles(const Checker& c, const std::string& key, const std::vector<double>& a) {
  for (size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] > 0.0 && a[i] < kHalfPi))
      c.fail(key, fmt::format("break angles must lie in (0, pi/2) (entry {} = {})", i, a[i]));
    if (i > 0 && !(a[i] > a[i - 1]))
      c.fail(key, fmt::format("break angles must be strictly increasing (entry {} = {} after {})", i, a[i], a[i - 1]));
  }
}

void read_tail_surface(const Table& e, TailSurfaceParameters& s) {
  const Checker& c = e.checker();
  s.name = e.opt_string("name").value_or("");
  s.orientation = e.opt_float("orientation", 0.0);
  s.incidence = e.opt_float("incidence", 0.0);
  check_below_half_pi(c, e.key("incidence"), s.incidence);
  s.position = read_station_point(e);
  s.area = e.req_float("area");
  check_nonnegative(c, e.key("area"), s.area);
  const bool has_table = e.has("table");
  if (auto t = e.opt_table("table", {"alpha_deg", "lift", "drag"})) {
    std::vector<double> alpha;
    read_table_group(*t, "alpha_deg", alpha, {{"lift", &s.table_lift}, {"drag", &s.table_drag}});
    s.table_alpha_deg = alpha;
    if (alpha.front() > -90.0 || alpha.back() < 90.0) c.fail(t->key("alpha_deg"), "must cover -90 to 90 deg");
  }
  if (auto l = e.opt_table("lift", {"values", "angles"})) {
    const auto v = to_floats(c, l->require("values"), l->key("values"), 3, 3);
    const auto a = to_floats(c, l->require("angles"), l->key("angles"), 3, 3);
    check_break_angles(c, l->key("angles"), a);
    std::copy(v.begin(), v.end(), s.lift_values.begin());
    std::copy(a.begin(), a.end(), s.lift_angles.begin());
  } else if (!has_table) {
    c.fail(e.key("lift"), "missing required table (lift break points, or a coefficient table)");
  }
  if (auto d = e.opt_table("drag", {"values", "angles"})) {
    const auto v = to_floats(c, d->require("values"), d->key("values"), 6, 6);
    const auto a = to_floats(c, d->require("angles"), d->key("angles"), 4, 4);
    check_break_angles(c, d->key("angles"), a);
    for (size_t i = 0; i < v.size(); ++i)
      if (v[i] < 0.0) c.fail(d->key("values"), fmt::format("drag coefficients must be >= 0 (entry {} = {})", i, v[i]));
    std::copy(v.begin(), v.end(), s.drag_values.begin());
    std::copy(a.begin(), a.end(), s.drag_angles.begin());
  } else if (!has_table) {
    c.fail(e.key("drag"), "missing required table (drag break points, or a coefficient table)");
  }
  if (auto q = e.opt_table("loss", {"factor", "alpha", "beta", "alpha_width", "beta_width"})) {
    s.loss_factor = q->opt_float("factor", 0.0);
    if (s.loss_factor < 0.0 || s.loss_factor > 1.0)
      c.fail(q->key("factor"), fmt::format("must be in [0, 1] (got {})", s.loss_factor));
    s.loss_alpha = q->opt_float("alpha", 0.0);
    s.loss_beta = q->opt_float("beta", 0.0);
    s.loss_alpha_width = q->opt_float("alpha_width", 1.0);
    check_positive(c, q->key("alpha_width"), s.loss_alpha_width);
    s.loss_beta_width = q->opt_float("beta_width", 1.0);
    check_positive(c, q->key("beta_width"), s.loss_beta_width);
  }
}

void read_tail_rotor(const Table& e, TailRotorInstallation& tr) {
  const Checker& c = e.checker();
  tr.present = true;
  tr.position = read_station_point(e);
  tr.cant = e.opt_float("cant", 0.0);
  tr.tilt = e.opt_float("tilt", 0.0);
  // orientation angles: beyond half a turn they name an orientation one within it names (1e308
  // was accepted and reduced by the sines and cosines to some angle)
  for (const char* k : {"cant", "tilt"})
    if (const double v = k[0] == 'c' ? tr.cant : tr.tilt; !(std::abs(v) <= units::kPi))
      c.fail(e.key(k), fmt::format("must lie within +-pi rad (got {})", v));
  TailRotorParameters& p = tr.rotor;
  p.blade_count = check_int_range(c, e.key("blades"), e.req_int("blades"), 1, 12);
  auto positive = [&](std::string_view k, double& out) {
    out = e.req_float(k);
    check_positive(c, e.key(k), out);
  };
  positive("radius", p.radius);
  positive("omega", p.omega);
  positive("semichord", p.semichord);
  positive("lift_slope", p.lift_slope);
  p.twist = e.opt_float("twist", 0.0);
  p.tan_delta3 = e.opt_float("tan_delta3", 0.0);
  p.tip_loss = e.opt_float("tip_loss", 1.0);
  if (!(p.tip_loss > 0.0 && p.tip_loss <= 1.0))
    c.fail(e.key("tip_loss"), fmt::format("must be in (0, 1] (got {})", p.tip_loss));
  if (e.has("drag")) {
    const auto d = to_floats(c, e.require("drag"), e.key("drag"), 1, 3);
    p.drag_d0 = d[0];
    p.drag_d1 = d.size() > 1 ? d[1] : 0.0;
    p.drag_d2 = d.size() > 2 ? d[2] : 0.0;
  }
  p.hinge_offset = e.opt_float("hinge_offset", 0.0);
  check_nonnegative(c, e.key("hinge_offset"), p.hinge_offset);
  if (p.hinge_offset >= p.radius)
    c.fail(e.key("hinge_offset"), fmt::format("must be < radius = {} (got {})", p.radius, p.hinge_offset));
  positive("blade_flap_inertia", p.blade_flap_inertia);
  p.blade_mass = e.opt_float("blade_mass", 0.0);
  check_nonnegative(c, e.key("blade_mass"), p.blade_mass);
  p.blade_cg = e.opt_float("blade_cg", 0.0);
  check_nonnegative(c, e.key("blade_cg"), p.blade_cg);
  p.flap_spring = e.opt_float("flap_spring", 0.0);
  p.thrust_loss = e.opt_float("thrust_loss", 1.0);
  if (!(p.thrust_loss > 0.0 && p.thrust_loss <= 1.0))
    c.fail(e.key("thrust_loss"), fmt::format("must be in (0, 1] (got {})", p.thrust_loss));
  p.blockage_break = e.opt_float("blockage_break", 1.0);
  check_positive(c, e.key("blockage_break"), p.blockage_break);
  p.tolerance = e.opt_float("tolerance", 1e-4);
  // |g| <= tolerance in units of Omega R, g of the order of the inflow (0.01-0.1): a double
  // resolves it to about 1e-17, so a tolerance below 1e-14 is met only where g happens to round
  // to zero (1e-20 made eval at rest fail while a trim passed); above 0.1 it accepts any inflow
  if (!(p.tolerance >= 1e-14 && p.tolerance <= 0.1))
    c.fail(e.key("tolerance"), fmt::format("must be within [1e-14, 0.1] (got {})", p.tolerance));
  p.max_iterations = check_int_range(c, e.key("max_iterations"), e.opt_int("max_iterations", 40), 1, 1000);
  const double nu2 = tail_rotor_flap_frequency_squared(p);
  if (!(nu2 > 0.0))
    c.fail(e.key("flap_spring"),
           fmt::format("gives a non-positive rotating flap frequency squared ({})", derived(nu2)));
  if (!tail_rotor_parameters_valid(p)) c.fail(e.path(), "tail-rotor parameters are not valid");
}

void read_tail_wake(const Table& e, TailWakeParameters& w, double radius) {
  const Checker& c = e.checker();
  w.enabled = e.opt_bool("enabled", true);
  auto bounds = [&](std::string_view k, std::array<double, 4>& out) {
    if (!e.has(k)) return;
    const auto v = to_floats(c, e.require(k), e.key(k), 4, 4);
    if (!(v[0] < v[1] && v[1] < 0.0 && 0.0 < v[2] && v[2] < v[3]))
      c.fail(e.key(k), "must be lower bound < lower < 0 < upper < upper bound");
    // offsets of a wake angle from the one that points the wake at the element: beyond half a
    // turn either way they mean nothing (+-1e308 made the table's points non-finite)
    if (!(v[0] >= -units::kPi && v[3] <= units::kPi))
      c.fail(e.key(k), fmt::format("must lie within +-pi rad (got [{}, {}])", v[0], v[3]));
    std::copy(v.begin(), v.end(), out.begin());
  };
  bounds("alpha_bounds", w.alpha_bounds);
  bounds("beta_bounds", w.beta_bounds);
  w.end_divisions = check_int_range(c, e.key("end_divisions"), e.opt_int("end_divisions", w.end_divisions), 1, 50);
  w.middle_divisions =
      check_int_range(c, e.key("middle_divisions"), e.opt_int("middle_divisions", w.middle_divisions), 1, 100);
  w.gap = e.opt_float("gap", w.gap);
  check_positive(c, e.key("gap"), w.gap);
  if (!(w.gap < -w.alpha_bounds[1] && w.gap < w.alpha_bounds[2]))
    c.fail(e.key("gap"), fmt::format("must be smaller than the middle alpha bounds (got {})", w.gap));
  if (e.has("speeds")) {
    w.speeds = to_floats(c, e.require("speeds"), e.key("speeds"), 1, 100);
    for (size_t i = 0; i < w.speeds.size(); ++i)
      if (!(w.speeds[i] > 0.0) || (i > 0 && !(w.speeds[i] > w.speeds[i - 1])))
        c.fail(e.key("speeds"), "must be positive and strictly increasing");
  }
  w.quadrature_points =
      check_int_range(c, e.key("quadrature_points"), e.opt_int("quadrature_points", w.quadrature_points), 4, 64);
  w.r1 = e.opt_float("r1", 0.0);
  check_nonnegative(c, e.key("r1"), w.r1);
  if (w.r1 >= radius) c.fail(e.key("r1"), fmt::format("must be < rotor.radius = {} (got {})", radius, w.r1));
  w.table_file = e.opt_string("table_file").value_or("");
}

// A surface's incidence schedule (core/parameters.h): airspeed in knots, the input's position as a
// fraction of its travel, incidence and limits in degrees (+ trailing edge down = nose up, the
// sense of a_y + i_TS), converted to the case's units and radians. airspeed = "true" (default) or
// "equivalent": the airspeed the table is read at, the equivalent one with the case's air density
// against the standard sea-level density.
void read_incidence_schedule(const Table& e, UnitSystem units, double air_density, IncidenceSchedule& s) {
  const Checker& c = e.checker();
  if (units == UnitSystem::kNondimensional)
    c.fail(e.path(), "a schedule in knots needs a dimensional case (units SI or ft-slug-s)");
  const double kt = units == UnitSystem::kSI ? 0.514444444 : 1.687809857;  // case speed unit per knot
  auto increasing = [&](std::string_view k) {
    auto v = to_floats(c, e.require(k), e.key(k), 2, 200);
    for (size_t i = 1; i < v.size(); ++i)
      if (!(v[i] > v[i - 1]))
        c.fail(e.key(k), fmt::format("must be strictly increasing (entry {} = {} after {})", i, v[i], v[i - 1]));
    return v;
  };
  const auto speeds = increasing("airspeed_kt");
  if (speeds.front() < 0.0) c.fail(e.key("airspeed_kt"), "must be >= 0");
  s.position = increasing("position");
  const Eigen::MatrixXd table =
      to_float_matrix(c, e.require("incidence_deg"), e.key("incidence_deg"), speeds.size(), s.position.size());
  const auto limits = to_floats(c, e.require("limits_deg"), e.key("limits_deg"), 2, 2);
  if (!(limits[0] < limits[1]) || std::abs(limits[0]) >= 90.0 || std::abs(limits[1]) >= 90.0)
    c.fail(e.key("limits_deg"), "expected [lower, upper] with -90 < lower < upper < 90");
  s.input = e.opt_string("input").value_or("collective");
  const std::vector<std::pair<std::string, bool>> references{{"true", false}, {"equivalent", true}};
  if (e.opt_enum("airspeed", references, false)) {
    const double rho_sl = units == UnitSystem::kSI ? 1.225 : 0.0023769;  // ISA sea level, kg/m^3 or slug/ft^3
    if (!(air_density > 0.0)) c.fail(e.key("airspeed"), "the equivalent airspeed needs environment.air_density > 0");
    s.airspeed_scale = std::sqrt(air_density / rho_sl);
  } else {
    s.airspeed_scale = 1.0;
  }
  s.airspeed.clear();
  for (double v : speeds) s.airspeed.push_back(v * kt);
  s.incidence.clear();
  for (Eigen::Index i = 0; i < table.rows(); ++i)
    for (Eigen::Index j = 0; j < table.cols(); ++j) s.incidence.push_back(table(i, j) * units::kRadPerDeg);
  s.min = limits[0] * units::kRadPerDeg;
  s.max = limits[1] * units::kRadPerDeg;
}

}  // namespace

void read_tail(const Table& t, HelicopterParameters& h) {
  const Checker& c = t.checker();
  if (auto w = t.opt_table("wake", {"enabled", "alpha_bounds", "beta_bounds", "end_divisions", "middle_divisions",
                                    "gap", "speeds", "quadrature_points", "r1", "table_file"}))
    read_tail_wake(*w, h.tail_wake, h.rotor.radius);
  if (auto r = t.opt_table("rotor", {"station",        "buttline",   "waterline",     "cant",
                                     "tilt",           "blades",     "radius",        "omega",
                                     "semichord",      "lift_slope", "twist",         "tan_delta3",
                                     "tip_loss",       "drag",       "hinge_offset",  "blade_flap_inertia",
                                     "blade_mass",     "blade_cg",   "flap_spring",   "thrust_loss",
                                     "blockage_break", "tolerance",  "max_iterations"}))
    read_tail_rotor(*r, h.tail_rotor);
  if (const toml::node* n = t.find("surfaces")) {
    const std::string key = t.key("surfaces");
    const toml::array& a = to_array(c, *n, key, "an array of tables");
    if (a.size() > 5) c.fail(key, fmt::format("at most five tail surfaces (got {})", a.size()));
    for (size_t i = 0; i < a.size(); ++i) {
      const Table e = t.sub(*a.get(i), indexed(key, i),
                            {"name", "orientation", "incidence", "station", "buttline", "waterline", "area", "lift",
                             "drag", "table", "loss", "schedule"});
      TailSurfaceParameters s;
      read_tail_surface(e, s);
      if (auto sc =
              e.opt_table("schedule", {"airspeed_kt", "position", "incidence_deg", "limits_deg", "input", "airspeed"}))
        read_incidence_schedule(*sc, h.units, h.environment.air_density, s.schedule);
      if (s.name.empty()) s.name = fmt::format("surface_{}", i + 1);
      h.tail_surfaces.push_back(std::move(s));
    }
  }
  h.tail_surface_count = static_cast<int>(h.tail_surfaces.size());
}

}  // namespace rotorad::case_reader
