// The operation tables of a case ([trim], [linearization], [integration]) and its [[blocks]].
#include "io/case_sections.h"

#include "core/layout.h"
#include "core/units.h"

#include <fmt/format.h>

namespace rotorad::case_reader {

namespace {

// Names of one selection key: each must be a string, known and not repeated. Returns the
// indices into `known`.
std::vector<int> read_names(const Table& t, std::string_view k, const std::vector<std::string>& known,
                            const std::string& hint, std::vector<std::string>* as_strings = nullptr) {
  std::vector<int> out;
  const toml::node* n = t.find(k);
  if (!n) return out;
  const Checker& c = t.checker();
  const std::string key = t.key(k);
  const toml::array& a = to_array(c, *n, key, "an array of names");
  std::vector<std::string> seen;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string ekey = indexed(key, i);
    const std::string name = to_str(c, *a.get(i), ekey);
    const auto it = std::find(known.begin(), known.end(), name);
    if (it == known.end())
      c.fail(ekey, fmt::format("unknown name {}{}; expected one of {}", in_quotes(name), hint,
                               known.empty() ? std::string("(none)") : join(known)));
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      c.fail(ekey, fmt::format("repeated name {}", in_quotes(name)));
    seen.push_back(name);
    out.push_back(static_cast<int>(it - known.begin()));
  }
  if (as_strings) *as_strings = seen;
  return out;
}

}  // namespace

Selection read_selection(const Table& t, const SelectionContext& ctx) {
  const Checker& c = t.checker();
  Selection s;
  s.rotor_dofs = read_names(t, "rotor_dofs", rotor_dof_type_names(), "");
  s.fixed_dofs = read_names(t, "fixed_dofs", fixed_dof_names(), "");
  s.fixed_rate_dofs = read_names(t, "fixed_rate_dofs", fixed_dof_names(), "");
  s.fixed_equations = read_names(t, "fixed_equations", fixed_dof_names(), "");
  s.augmented = read_names(t, "augmented", augmented_state_names(3), "");
  if (!s.augmented.empty() && ctx.inflow != InflowModel::kPittPeters)
    c.fail(t.key("augmented"), fmt::format("augmented states need rotor.inflow.model = \"pitt-peters\" (got {})",
                                           in_quotes(to_string(ctx.inflow))));
  s.blade_control_types = read_names(t, "blade_control_types", blade_control_type_names(), "");
  read_names(t, "blade_control_components", multiblade_component_names(ctx.blade_count),
             fmt::format(" for {} blades", ctx.blade_count), &s.blade_control_components);
  s.fixed_controls = read_names(t, "fixed_controls", fixed_control_names(ctx.tail_surfaces),
                                fmt::format(" ({} tail surfaces)", ctx.tail_surfaces));
  return s;
}

// Every operation but eval starts from a trim: a case without [trim], or one whose selection
// adjusts nothing (a file cut after "[trim]", --set trim.rotor_dofs=[] ...), has nothing to
// solve and is refused here, by key, instead of reaching the solver.
void check_trim_selection(const Checker& c, const TrimSettings& t, bool present) {
  const Selection& s = t.selection;
  const size_t unknowns = s.fixed_dofs.size() + s.fixed_rate_dofs.size() + s.augmented.size() +
                          s.blade_control_types.size() * s.blade_control_components.size() + s.fixed_controls.size() +
                          s.rotor_dofs.size();
  if (!present)
    c.fail("trim", "missing required table (the trim selection: rotor_dofs, fixed_dofs, controls, equations)");
  if (unknowns == 0)
    c.fail("trim",
           "the trim selection is empty: it adjusts no unknown (select rotor_dofs, fixed_dofs, "
           "fixed_rate_dofs, augmented, blade_control_types with blade_control_components, or "
           "fixed_controls)");
  const size_t equations = s.rotor_dofs.size() + s.fixed_equations.size() + s.augmented.size();
  if (equations == 0)
    c.fail("trim",
           "the trim selection is empty: it has no equation to satisfy (select fixed_equations, "
           "rotor_dofs or augmented)");
}

namespace {

// [[blocks]]: linear blocks of the integration structure (seed figure 22). The sizes come from
// the matrices given (zero matrices may be omitted) or the signal names; the wiring against the
// selected signals of the model is checked where the blocks are used (sim/closed_loop.h).
std::vector<std::string> read_signal_names(const Table& t, std::string_view k) {
  std::vector<std::string> out;
  const toml::node* n = t.find(k);
  if (!n) return out;
  const Checker& c = t.checker();
  const std::string key = t.key(k);
  const toml::array& a = to_array(c, *n, key, "an array of signal names");
  for (size_t i = 0; i < a.size(); ++i) {
    out.push_back(to_str(c, *a.get(i), indexed(key, i)));
    if (out.back().empty()) c.fail(indexed(key, i), "must be non-empty");
    if (std::count(out.begin(), out.end(), out.back()) > 1)
      c.fail(indexed(key, i), fmt::format("repeated name {}", in_quotes(out.back())));
  }
  return out;
}

}  // namespace

std::vector<BlockParameters> read_blocks(const Table& root) {
  std::vector<BlockParameters> out;
  const toml::node* n = root.find("blocks");
  if (!n) return out;
  const Checker& c = root.checker();
  const toml::array& a = to_array(c, *n, "blocks", "an array of tables ([[blocks]])");
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string bkey = indexed("blocks", i);
    const Table t = root.sub(*a.get(i), bkey, {"role", "name", "A", "B", "C", "D", "inputs", "outputs"});
    BlockParameters b;
    b.key = bkey;
    b.role = t.req_string("role");
    if (b.role != "P" && b.role != "A" && b.role != "S" && b.role != "C")
      c.fail(t.key("role"), fmt::format("unknown role {}; expected P (precompensation), A (actuator/mixer), "
                                        "S (sensor) or C (feedback)",
                                        in_quotes(b.role)));
    for (const auto& other : out)
      if (other.role == b.role)
        c.fail(t.key("role"),
               fmt::format("a second {} block (the first is {}); combine them into one", b.role, other.key));
    b.name = t.opt_string("name").value_or(b.role);
    b.inputs = read_signal_names(t, "inputs");
    b.outputs = read_signal_names(t, "outputs");
    std::optional<Eigen::MatrixXd> M[4];
    const char* names[4] = {"A", "B", "C", "D"};
    for (int k = 0; k < 4; ++k)
      if (const toml::node* m = t.find(names[k])) M[k] = read_any_matrix(c, *m, t.key(names[k]));
    // sizes: states from A, B or C; inputs from B, D or the input names; outputs from C, D or the output names
    auto pick = [&](std::initializer_list<std::pair<int, bool>> from, int names_count, const char* what) -> long {
      long v = -1;
      std::string source;
      for (auto [k, rows] : from) {
        if (!M[k] || M[k]->size() == 0) continue;
        const long s = rows ? M[k]->rows() : M[k]->cols();
        if (v >= 0 && s != v)
          c.fail(t.key(names[k]),
                 fmt::format("has {} {}, {} has {} ({})", s, rows ? "rows" : "columns", source, v, what));
        v = s, source = names[k];
      }
      if (names_count >= 0 && v >= 0 && names_count != v)
        c.fail(t.key(what), fmt::format("names {} {}, the matrices have {}", names_count, what, v));
      return v >= 0 ? v : names_count;
    };
    if (M[0] && M[0]->size() && M[0]->rows() != M[0]->cols())
      c.fail(t.key("A"), fmt::format("must be square (got {}x{})", M[0]->rows(), M[0]->cols()));
    long nx = pick({{0, true}, {1, true}, {2, false}}, -1, "states");
    if (nx < 0) nx = 0;
    const long nu = pick({{1, false}, {3, false}}, b.inputs.empty() ? -1 : long(b.inputs.size()), "inputs");
    const long ny = pick({{2, true}, {3, true}}, b.outputs.empty() ? -1 : long(b.outputs.size()), "outputs");
    if (nu < 0) c.fail(bkey, "cannot tell the number of inputs: give B or D, or name the inputs");
    if (ny < 0) c.fail(bkey, "cannot tell the number of outputs: give C or D, or name the outputs");
    if (nx == 0 && !(M[3] && M[3]->size()) && nu > 0 && ny > 0)
      c.fail(bkey, "a block without states needs D (its output would be zero)");
    auto full = [&](int k, long rows, long cols) {
      if (M[k] && M[k]->size()) return *M[k];
      return Eigen::MatrixXd(Eigen::MatrixXd::Zero(rows, cols));
    };
    b.A = full(0, nx, nx), b.B = full(1, nx, nu), b.C = full(2, ny, nx), b.D = full(3, ny, nu);
    if (b.role == "S" && (b.D.array() != 0.0).any())
      c.fail(t.key("D"), "a sensor's output may not depend on its input (seed figure 22): D must be zero");
    if (b.role == "S" && b.inputs.empty())
      c.fail(bkey, "a sensor names the signals of the model it reads (inputs = [\"q\", ...])");
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace rotorad::case_reader
