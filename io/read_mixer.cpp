// The [mixer] table of a case (docs/case-format.md): a direct gain, a GenHel chain or a GenHel rigging.
#include "io/case_sections.h"

#include "core/layout.h"
#include "core/units.h"

#include <fmt/format.h>

#include <cmath>

#include <Eigen/LU>

namespace rotorad::case_reader {

// Pilot inputs in inches to model controls (core/mixer.h). Either gain_deg_per_in and
// bias_deg directly, or the GEN HEL chain of the notional UH-60A data (docs/case-format.md):
//   servos = mix * diag(link) * inches
//   [c1, c2, c3] = swash * servos[0..2] + swash_bias_deg,   c4 = tail_gain * servos[3] + tail_bias_deg
// and outputs names the model control of each c_k, with a leading '-' for a sign change.

namespace {

// A blade-pitch angle of the rigging (a bias, a head travel limit), deg: within +-90 deg, beyond
// which a blade pitch means nothing (and 1e308 made the trim report infinite stick positions).
void check_pitch_angle_deg(const Checker& c, const std::string& key, double deg) {
  if (!(std::abs(deg) <= 90.0)) c.fail(key, fmt::format("must be within +-90 deg, a blade-pitch angle (got {})", deg));
}

// GenHel's mechanical rigging (core/mixer.h, docs/case-format.md): its gains, biases, mixing,
// swashplate phase, head travel limits and travel references, composed into the affine mixer by
// core's compose_genhel_rigging.
void read_genhel_rigging(const Table& g, MixerParameters& m) {
  const Checker& c = g.checker();
  const std::vector<std::string> expected{"longitudinal", "lateral", "collective", "pedal"};
  if (m.inputs != expected)
    c.fail(g.path().substr(0, g.path().rfind('.')) + ".inputs",
           "the rigging needs inputs = [\"longitudinal\", \"lateral\", \"collective\", \"pedal\"]");
  const Table k = g.req_table("gains", {"KXCTH0", "KXAA1S", "KXBB1S", "KXPTHR"});
  const Table b = g.req_table("biases_deg", {"BIAS_C", "BIAS_A", "BIAS_B", "BIAS_P"});
  const Table x = g.req_table("mixing", {"MIX_AC", "MIX_BC", "MIX_BP"});
  const Table lim = g.req_table("head_travel_limits_deg", {"A1S", "B1S", "THETA0", "THETTR"});
  GenHelRigging r;
  r.KXCTH0 = k.req_float("KXCTH0"), r.KXAA1S = k.req_float("KXAA1S"), r.KXBB1S = k.req_float("KXBB1S"),
  r.KXPTHR = k.req_float("KXPTHR");
  for (const char* name : {"KXCTH0", "KXAA1S", "KXBB1S", "KXPTHR"})
    if (k.req_float(name) == 0.0) c.fail(k.key(name), "must be non-zero");
  r.BIAS_C = b.req_float("BIAS_C"), r.BIAS_A = b.req_float("BIAS_A"), r.BIAS_B = b.req_float("BIAS_B"),
  r.BIAS_P = b.req_float("BIAS_P");
  for (const char* name : {"BIAS_C", "BIAS_A", "BIAS_B", "BIAS_P"})
    check_pitch_angle_deg(c, b.key(name), b.req_float(name));
  r.MIX_AC = x.req_float("MIX_AC"), r.MIX_BC = x.req_float("MIX_BC"), r.MIX_BP = x.req_float("MIX_BP");
  r.swashplate_phase_deg = g.req_float("swashplate_phase_deg");
  if (!(std::abs(r.swashplate_phase_deg) < 90.0))
    c.fail(g.key("swashplate_phase_deg"), fmt::format("must be within +-90 deg (got {})", r.swashplate_phase_deg));
  auto centre = [&](const char* name) {
    const auto v = to_floats(c, lim.require(name), lim.key(name), 2, 2);
    for (double limit : v) check_pitch_angle_deg(c, lim.key(name), limit);
    if (!(v[0] < v[1])) c.fail(lim.key(name), "expected [lower, upper] with lower < upper");
    return 0.5 * (v[0] + v[1]);
  };
  r.centre_A1S = centre("A1S"), r.centre_B1S = centre("B1S"), r.centre_THETA0 = centre("THETA0"),
  r.centre_THETTR = centre("THETTR");
  // "collective_down" (the default) or "centred": one string sets all three; a table
  // { longitudinal, lateral, pedal } sets each (a missing one is "collective_down").
  const std::vector<std::pair<std::string, bool>> references{{"collective_down", false}, {"centred", true}};
  if (const toml::node* n = g.find("travel_reference"); n && n->is_table()) {
    const Table t = g.sub(*n, g.key("travel_reference"), {"longitudinal", "lateral", "pedal"});
    r.centred_longitudinal = t.opt_enum("longitudinal", references, false);
    r.centred_lateral = t.opt_enum("lateral", references, false);
    r.centred_pedal = t.opt_enum("pedal", references, false);
  } else {
    r.centred_longitudinal = r.centred_lateral = r.centred_pedal = g.opt_enum("travel_reference", references, false);
  }
  compose_genhel_rigging(r, m.travel.head<4>(), m);
}

}  // namespace

void read_mixer(const Table& t, HelicopterParameters& h) {
  const Checker& c = t.checker();
  MixerParameters& m = h.mixer;
  {
    const std::string key = t.key("inputs");
    const toml::array& a = to_array(c, t.require("inputs"), key, "an array of names");
    if (a.empty()) c.fail(key, "expected at least one input name");
    for (size_t i = 0; i < a.size(); ++i) {
      m.inputs.push_back(to_str(c, *a.get(i), indexed(key, i)));
      if (std::count(m.inputs.begin(), m.inputs.end(), m.inputs.back()) > 1)
        c.fail(indexed(key, i), fmt::format("repeated name {}", in_quotes(m.inputs.back())));
    }
  }
  const size_t n = m.inputs.size();
  m.travel = to_float_vector(t, "travel_in", n);
  for (size_t i = 0; i < n; ++i) {
    if (!(m.travel(i) > 0.0)) c.fail(indexed(t.key("travel_in"), i), fmt::format("must be > 0 (got {})", m.travel(i)));
    if (!(m.travel(i) <= 100.0))  // a stick or pedal travel of 100 in is beyond any cockpit
      c.fail(indexed(t.key("travel_in"), i), fmt::format("must be within (0, 100] in (got {})", m.travel(i)));
  }
  // model control names the mixer may drive
  std::vector<std::string> known;
  for (const auto& type : blade_control_type_names())
    for (const auto& comp : multiblade_component_names(h.rotor.blade_count)) known.push_back(type + "_" + comp);
  for (const auto& f : fixed_control_names(h.tail_surface_count)) known.push_back(f);
  std::vector<double> sign;
  auto read_controls = [&](std::string_view k, bool signed_names) {
    const std::string key = t.key(k);
    const Table& holder = t;
    const toml::array& a = to_array(c, holder.require(k), key, "an array of control names");
    if (a.size() != n) c.fail(key, fmt::format("expected {} names (one per input), got {}", n, a.size()));
    for (size_t i = 0; i < a.size(); ++i) {
      std::string name = to_str(c, *a.get(i), indexed(key, i));
      double s = 1.0;
      if (signed_names && !name.empty() && name[0] == '-') s = -1.0, name = name.substr(1);
      if (std::find(known.begin(), known.end(), name) == known.end())
        c.fail(indexed(key, i), fmt::format("unknown control {}; expected one of {}", in_quotes(name), join(known)));
      if (std::find(m.controls.begin(), m.controls.end(), name) != m.controls.end())
        c.fail(indexed(key, i), fmt::format("repeated control {}", in_quotes(name)));
      m.controls.push_back(name);
      sign.push_back(s);
    }
  };
  const bool direct = t.has("gain_deg_per_in");
  const std::optional<Table> chain =
      t.opt_table("genhel", {"link", "mix", "swash", "swash_bias_deg", "tail_gain", "tail_bias_deg"});
  const std::optional<Table> rigging = t.opt_table("rigging", {"gains", "biases_deg", "mixing", "swashplate_phase_deg",
                                                               "head_travel_limits_deg", "travel_reference"});
  if (int(direct) + int(chain.has_value()) + int(rigging.has_value()) != 1)
    c.fail(t.path(), "give exactly one of gain_deg_per_in with bias_deg, a genhel table or a rigging table");
  if (rigging) {
    if (t.has("outputs") || t.has("controls"))
      c.fail(t.key(t.has("outputs") ? "outputs" : "controls"), "not with a rigging, which sets its controls");
    read_genhel_rigging(*rigging, m);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(m.gain);
    if (lu.rank() < static_cast<int>(n) || !m.gain.allFinite())
      c.fail(t.key("rigging"),
             "the mixer gain matrix is singular: stick positions could not be recovered from the controls");
    return;
  }
  if (direct && t.has("outputs")) c.fail(t.key("outputs"), "only with a genhel chain; a direct gain uses controls");
  if (!direct && t.has("controls")) c.fail(t.key("controls"), "not with a genhel chain, which names its outputs");
  if (direct) {
    read_controls("controls", false);
    m.gain = units::kRadPerDeg * to_float_matrix(c, t.require("gain_deg_per_in"), t.key("gain_deg_per_in"), n, n);
    m.bias = units::kRadPerDeg * to_float_vector(t, "bias_deg", n);
    for (size_t i = 0; i < n; ++i)
      check_pitch_angle_deg(c, indexed(t.key("bias_deg"), i), units::kDegPerRad * m.bias(i));
  } else {
    if (n != 4) c.fail(t.key("inputs"), fmt::format("the genhel chain has four inputs, got {}", n));
    read_controls("outputs", true);
    const Table& g = *chain;
    const Eigen::VectorXd link = to_float_vector(g, "link", 4);
    const Eigen::MatrixXd mix = to_float_matrix(c, g.require("mix"), g.key("mix"), 4, 4);
    const Eigen::MatrixXd swash = to_float_matrix(c, g.require("swash"), g.key("swash"), 3, 3);
    const Eigen::VectorXd swash_bias = to_float_vector(g, "swash_bias_deg", 3);
    const double tail_gain = g.req_float("tail_gain"), tail_bias = g.req_float("tail_bias_deg");
    for (int i = 0; i < 3; ++i) check_pitch_angle_deg(c, indexed(g.key("swash_bias_deg"), i), swash_bias(i));
    check_pitch_angle_deg(c, g.key("tail_bias_deg"), tail_bias);
    const Eigen::MatrixXd servos = mix * link.asDiagonal();  // servo per inch
    Eigen::MatrixXd out(4, 4);
    out.topRows(3) = swash * servos.topRows(3);
    out.row(3) = tail_gain * servos.row(3);
    Eigen::VectorXd bias(4);
    bias << swash_bias, tail_bias;
    m.gain = units::kRadPerDeg * Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(sign.data(), 4)).asDiagonal() * out;
    m.bias = units::kRadPerDeg * Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(sign.data(), 4)).cwiseProduct(bias);
  }
  if (m.controls.size() != n) c.fail(t.path(), "one control per input");
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(m.gain);
  if (lu.rank() < static_cast<int>(n) || !m.gain.allFinite())
    c.fail(direct ? t.key("gain_deg_per_in") : t.key("genhel"),
           "the mixer gain matrix is singular: stick positions could not be recovered from the controls");
}

}  // namespace rotorad::case_reader
