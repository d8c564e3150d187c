#include "io/downwash_tables.h"

#include "core/flat_wake.h"
#include "io/atomic_file.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace rotorad {

namespace {

constexpr const char* kFormat = "rotorad-downwash-1";

void append_divisions(std::vector<double>& g, double a, double b, int n, bool include_start) {
  for (int i = include_start ? 0 : 1; i <= n; ++i) g.push_back(a + (b - a) * i / n);
}

struct Element {
  std::string name;
  Vec3d p_hx_H;  // element position from the hub, in H
  Vec3d n_H;     // its normal (z_S or z_T), in H
};

std::vector<Element> elements(const Model& model) {
  std::vector<Element> out;
  const Mat3d C_HF = model.C_FH().transpose();
  const auto& P = model.parameters();
  for (size_t j = 0; j < model.tail_surfaces().size(); ++j) {
    const auto& g = model.tail_surfaces()[j];
    out.push_back({P.tail_surfaces[j].name, C_HF * (g.p_ms_F - model.p_mh_F()), C_HF * g.C_FS0.col(2)});
  }
  if (model.has_tail_rotor())
    out.push_back({"tail_rotor", C_HF * (model.p_mr_F() - model.p_mh_F()), C_HF * model.C_FT().col(2)});
  return out;
}

FlatWakeOptions wake_options(const Model& model) {
  const auto& w = model.parameters().tail_wake;
  FlatWakeOptions opt;
  opt.n_r = std::max(2, w.quadrature_points / 4);
  opt.r_panels = 4;
  opt.n_psi = 8;
  opt.psi_panels = std::max(4, 3 * w.quadrature_points / 2);
  opt.r_root = w.r1 / model.parameters().rotor.radius;
  return opt;
}

// The grid of one element's table (values not filled).
DownwashTable table_grid(const Model& model, const Element& e) {
  const auto& w = model.parameters().tail_wake;
  const Vec3d& p = e.p_hx_H;
  const double alpha0 = std::atan2(p.z(), std::hypot(p.x(), p.y()));
  const double beta0 = std::atan2(p.y(), -p.x());
  DownwashTable t;
  for (double a : downwash_angle_grid(w.alpha_bounds, w.end_divisions, w.middle_divisions, w.gap))
    t.alpha.push_back(alpha0 + a);
  for (double b : downwash_angle_grid(w.beta_bounds, w.end_divisions, w.middle_divisions, 0.0))
    t.beta.push_back(beta0 + b);
  t.speed = w.speeds;
  return t;
}

// What one node of an element's table needs, by value (a lazy table outlives the model that
// made it: models are copied and rebuilt).
struct NodeInputs {
  Element element;
  FlatWakeOptions options;
  double radius = 0.0, omega_r = 0.0;
  std::vector<double> alpha, beta, speed;
};

// The values at every speed of the node (alpha[ia], beta[ib]).
void compute_node(const NodeInputs& in, size_t ia, size_t ib, double* out) {
  const double a = in.alpha[ia], b = in.beta[ib];
  // wake frame: x_V downstream along the hub air velocity, z_V the perpendicular in its
  // vertical plane pointing down, y_V = z_V x x_V
  const Vec3d h(-std::cos(b), std::sin(b), 0.0);
  const Vec3d x_V = std::cos(a) * h + std::sin(a) * Vec3d::UnitZ();
  const Vec3d z_V = -std::sin(a) * h + std::cos(a) * Vec3d::UnitZ();
  const Vec3d y_V = z_V.cross(x_V);
  Mat3d C_VH;
  C_VH.row(0) = x_V;
  C_VH.row(1) = y_V;
  C_VH.row(2) = z_V;
  const FlatWakeParts parts = flat_wake_parts_per_ct(C_VH * in.element.p_hx_H / in.radius, in.options);
  const Vec3d n_V = C_VH * in.element.n_H;
  for (size_t iv = 0; iv < in.speed.size(); ++iv) {
    const double mu = in.speed[iv] / in.omega_r;
    out[iv] = (parts.rotational + parts.convected / mu).dot(n_V);
  }
}

NodeInputs node_inputs(const Model& model, const Element& e, const DownwashTable& grid) {
  const auto& P = model.parameters();
  return NodeInputs{e,          wake_options(model), P.rotor.radius, P.rotor.omega * P.rotor.radius,
                    grid.alpha, grid.beta,           grid.speed};
}

DownwashTable build_table(const Model& model, const Element& e) {
  DownwashTable t = table_grid(model, e);
  const NodeInputs in = node_inputs(model, e, t);
  const size_t ns = t.speed.size();
  t.values.assign(t.alpha.size() * t.beta.size() * ns, 0.0);
  for (size_t ia = 0; ia < t.alpha.size(); ++ia)
    for (size_t ib = 0; ib < t.beta.size(); ++ib) compute_node(in, ia, ib, &t.values[(ia * t.beta.size() + ib) * ns]);
  return t;
}

DownwashTable lazy_table(const Model& model, const Element& e) {
  DownwashTable t = table_grid(model, e);
  auto in = std::make_shared<const NodeInputs>(node_inputs(model, e, t));
  t.lazy = std::make_shared<const LazyDownwashNodes>(
      t.alpha.size(), t.beta.size(), t.speed.size(),
      [in](size_t ia, size_t ib, double* out) { compute_node(*in, ia, ib, out); });
  return t;
}

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

nlohmann::json table_json(const DownwashTable& t) {
  std::vector<double> values = t.values;
  if (t.lazy) {  // every node, computed now if it was not yet
    values.resize(t.alpha.size() * t.beta.size() * t.speed.size());
    for (size_t ia = 0; ia < t.alpha.size(); ++ia)
      for (size_t ib = 0; ib < t.beta.size(); ++ib)
        for (size_t iv = 0; iv < t.speed.size(); ++iv)
          values[(ia * t.beta.size() + ib) * t.speed.size() + iv] = t.at(ia, ib, iv);
  }
  return {{"alpha", t.alpha}, {"beta", t.beta}, {"speed", t.speed}, {"values", values}};
}

DownwashTable table_from_json(const nlohmann::json& j) {
  DownwashTable t;
  t.alpha = j.at("alpha").get<std::vector<double>>();
  t.beta = j.at("beta").get<std::vector<double>>();
  t.speed = j.at("speed").get<std::vector<double>>();
  t.values = j.at("values").get<std::vector<double>>();
  if (t.values.size() != t.alpha.size() * t.beta.size() * t.speed.size()) throw std::runtime_error("table size");
  return t;
}

}  // namespace

std::vector<double> downwash_angle_grid(const std::array<double, 4>& b, int n_end, int n_mid, double gap) {
  std::vector<double> g;
  append_divisions(g, b[0], b[1], n_end, true);
  if (gap > 0.0) {
    append_divisions(g, b[1], -gap, n_mid, false);
    append_divisions(g, gap, b[2], n_mid, true);
  } else {
    append_divisions(g, b[1], 0.0, n_mid, false);
    append_divisions(g, 0.0, b[2], n_mid, false);
  }
  append_divisions(g, b[2], b[3], n_end, false);
  return g;
}

std::string downwash_inputs_hash(const Model& model, bool without_rotor_speed) {
  const auto& P = model.parameters();
  const auto& w = P.tail_wake;
  std::string s = kFormat;
  auto add = [&s](double v) { s += fmt::format("|{:.17g}", v); };
  add(P.rotor.radius);
  if (!without_rotor_speed) add(P.rotor.omega);
  add(w.gap), add(w.r1), add(w.end_divisions), add(w.middle_divisions);
  add(w.quadrature_points);
  for (double v : w.alpha_bounds) add(v);
  for (double v : w.beta_bounds) add(v);
  for (double v : w.speeds) add(v);
  for (const auto& e : elements(model)) {
    s += "|" + e.name;
    for (int i = 0; i < 3; ++i) add(e.p_hx_H(i)), add(e.n_H(i));
  }
  return fmt::format("{:016x}", fnv1a(s));
}

namespace {

DownwashTable at_rotor_speed(const DownwashTable& base, double ratio) {
  DownwashTable t;
  t.alpha = base.alpha, t.beta = base.beta, t.speed = base.speed;
  const size_t ns = t.speed.size();
  // (copies share base's lazy nodes, if any)
  t.lazy = std::make_shared<const LazyDownwashNodes>(
      t.alpha.size(), t.beta.size(), ns, [base, ratio, ns](size_t ia, size_t ib, double* out) {
        const double v0 = base.speed.front(), v1 = base.speed.back();
        const double f0 = base.at(ia, ib, 0), f1 = base.at(ia, ib, ns - 1);
        const double b = (f0 - f1) / (1.0 / v0 - 1.0 / v1);  // b Omega R of base
        for (size_t iv = 0; iv < ns; ++iv) out[iv] = base.at(ia, ib, iv) + (ratio - 1.0) * b / base.speed[iv];
      });
  return t;
}

}  // namespace

std::optional<DownwashTableSet> downwash_tables_at_rotor_speed(const Model& base, const Model& model) {
  if (!base.has_downwash() || downwash_inputs_hash(base, true) != downwash_inputs_hash(model, true))
    return std::nullopt;
  const std::vector<double>& speeds = model.parameters().tail_wake.speeds;
  if (speeds.size() < 2 || !(speeds.front() > 0.0) || !(speeds.back() > speeds.front())) return std::nullopt;
  const double ratio = model.parameters().rotor.omega / base.parameters().rotor.omega;
  if (!std::isfinite(ratio)) return std::nullopt;
  DownwashTableSet set;
  for (const DownwashTable& t : base.surface_downwash()) set.surfaces.push_back(at_rotor_speed(t, ratio));
  if (!base.tail_rotor_downwash().empty()) set.tail_rotor = at_rotor_speed(base.tail_rotor_downwash(), ratio);
  return set;
}

DownwashTableSet build_downwash_tables(const Model& model, DownwashBuild how) {
  DownwashTableSet set;
  const auto els = elements(model);
  const size_t ns = model.tail_surfaces().size();
  for (size_t j = 0; j < els.size(); ++j) {
    DownwashTable t = how == DownwashBuild::kLazy ? lazy_table(model, els[j]) : build_table(model, els[j]);
    if (j < ns)
      set.surfaces.push_back(std::move(t));
    else
      set.tail_rotor = std::move(t);
  }
  return set;
}

void write_downwash_file(const std::string& path, const Model& model, const DownwashTableSet& tables,
                         ParentDirectories parents) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["hash"] = downwash_inputs_hash(model);
  j["case"] = model.parameters().name;
  j["description"] =
      "main-rotor flat-wake downwash per unit C_T along each element's normal, "
      "nondimensional by Omega R, over (alpha_V, beta_V) [rad] and |V_V|";
  for (size_t i = 0; i < tables.surfaces.size(); ++i) j["surfaces"].push_back(table_json(tables.surfaces[i]));
  if (!tables.tail_rotor.empty()) j["tail_rotor"] = table_json(tables.tail_rotor);
  if (is_binary_downwash_path(path)) {
    const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(j);
    write_file_atomically(path, std::string(bytes.begin(), bytes.end()), parents);
  } else {
    write_file_atomically(path, j.dump() + "\n", parents);
  }
}

std::optional<DownwashTableSet> read_downwash_file(const std::string& path, const Model& model) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    nlohmann::json j;
    if (is_binary_downwash_path(path))
      j = nlohmann::json::from_cbor(std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {}));
    else
      in >> j;
    if (j.at("format") != kFormat || j.at("hash") != downwash_inputs_hash(model)) return std::nullopt;
    DownwashTableSet set;
    if (j.contains("surfaces"))
      for (const auto& t : j["surfaces"]) set.surfaces.push_back(table_from_json(t));
    if (j.contains("tail_rotor")) set.tail_rotor = table_from_json(j["tail_rotor"]);
    if (set.surfaces.size() != model.tail_surfaces().size()) return std::nullopt;
    if (model.has_tail_rotor() == set.tail_rotor.empty()) return std::nullopt;
    return set;
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable or stale: rebuilt by the caller
  }
}

bool is_binary_downwash_path(const std::string& path) { return std::filesystem::path(path).extension() == ".cbor"; }

std::string default_downwash_path(const Case& c) {
  namespace fs = std::filesystem;
  const std::string& given = c.helicopter.tail_wake.table_file;
  const bool builtin = c.source.rfind("builtin:", 0) == 0;
  if (!given.empty()) {
    const fs::path g(given);
    if (g.is_absolute() || builtin) return g.string();
    return (fs::path(c.source).parent_path() / g).string();
  }
  if (!builtin) {
    fs::path p(c.source);
    return (p.parent_path() / (p.stem().string() + ".downwash.cbor")).string();
  }
  fs::path dir;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    dir = fs::path(x) / "rotorad";
  else if (const char* h = std::getenv("HOME"); h && *h)
    dir = fs::path(h) / ".cache" / "rotorad";
  else {
    std::error_code ec;
    const fs::path tmp = fs::temp_directory_path(ec);
    dir = (ec ? fs::path("/tmp") : tmp) / "rotorad";
  }
  return (dir / (c.helicopter.name + ".downwash.cbor")).string();
}

DownwashAttach attach_downwash(const Case& c, Model& model, DownwashCache cache) {
  DownwashAttach out;
  if (!c.helicopter.tail_wake.enabled) return out;
  const std::string path = default_downwash_path(c);
  // a cache in the temporary directory is the fallback for read-only places
  // (none when the temporary directory does not exist: TMPDIR set to a missing path)
  std::error_code ec;
  const std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
  const std::string fallback =
      ec ? std::string()
         : (tmp / "rotorad" / (c.helicopter.name + "-" + downwash_inputs_hash(model) + ".downwash.cbor")).string();
  std::optional<DownwashTableSet> set;
  if (cache != DownwashCache::kOff) {
    for (const std::string& source : {path, fallback}) {
      if (source.empty()) continue;
      set = read_downwash_file(source, model);
      if (set) {
        out.read_from = source;
        break;
      }
    }
  }
  if (!set) {
    // a cache needs every node; a model that writes none computes the nodes it uses, on first use
    set =
        build_downwash_tables(model, cache == DownwashCache::kReadWrite ? DownwashBuild::kEager : DownwashBuild::kLazy);
    out.built = true;
    if (cache == DownwashCache::kReadWrite) {
      std::string reasons;
      for (const std::string& target : {path, fallback}) {
        if (target.empty()) continue;
        try {
          write_downwash_file(target, model, *set);
          out.written_to = target;
          break;
        } catch (const std::exception& e) {
          reasons += (reasons.empty() ? "" : "; ") + target + ": " + e.what();
        }
      }
      if (out.written_to.empty())
        out.warnings.push_back("downwash tables could not be cached (" + reasons + "); they are rebuilt each run");
    }
  }
  model.set_downwash_tables(std::move(set->surfaces), std::move(set->tail_rotor));
  return out;
}

}  // namespace rotorad
