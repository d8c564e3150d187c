// rotorad sweep: trims of a case over a range of speeds (START:STEP:END knots), each point
// started from its converged neighbour (continuation), in N forked worker processes (--jobs N;
// Ipopt's MUMPS in Debian is not thread-safe, so no threads) or across the ranks of
// `mpirun -np N`. The output (CSV or JSON by extension) is rewritten atomically after every
// point, so an interrupted run leaves a valid file; a re-run resumes from it and skips the
// points it already holds. A point that does not converge (or throws) is a row marked not
// converged and never stops the sweep. Exit status: 0 when every point converged, 1 when any
// did not (the file is still complete), 2 for bad input. docs/sweep.md describes it.
#include "cli/commands.h"
#include "cli/trim_options.h"
#include "io/atomic_file.h"
#include "io/model_from_case.h"
#include "io/trim_json.h"
#include "trim/trim_run.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <poll.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#ifdef ROTORAD_HAVE_MPI
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace rotorad::cli {

namespace {

using nlohmann::json;

const char* kCommandLine = "command line";
constexpr int kMaxPoints = 10000;
constexpr int kMaxJobs = 256;

struct SweepOptions {
  CaseOptions c;
  FlightOptions flight;
  SolverOptions solver;
  std::string speed;  // START:STEP:END
  int jobs = 1;
  std::string out;
  bool restart = false;
};

enum class Format { kCsv, kJson };

// ---------------------------------------------------------------------------------------------
// input

std::optional<double> parse_double(const std::string& s) {
  if (s.empty()) return std::nullopt;
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size()) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// START:STEP:END in knots: START, START + STEP, ... up to END (inclusive, within rounding).
std::vector<double> parse_speeds(const std::string& text) {
  auto fail = [&](const std::string& why) {
    return CaseError(kCommandLine, "--speed", why + " (expected START:STEP:END in knots, e.g. 0:10:150; got \"" + text + "\")");
  };
  std::vector<std::string> parts;
  size_t from = 0;
  for (;;) {
    const size_t p = text.find(':', from);
    parts.push_back(text.substr(from, p == std::string::npos ? std::string::npos : p - from));
    if (p == std::string::npos) break;
    from = p + 1;
  }
  if (parts.size() != 3) throw fail("three numbers separated by ':' are needed");
  double v[3];
  for (int i = 0; i < 3; ++i) {
    const auto d = parse_double(parts[i]);
    if (!d || !std::isfinite(*d)) throw fail("\"" + parts[i] + "\" is not a number");
    v[i] = *d;
  }
  const double start = v[0], step = v[1], end = v[2];
  if (start < 0.0) throw fail("START must be >= 0 (fly backwards with --track)");
  if (!(step > 0.0)) throw fail("STEP must be > 0");
  if (end < start) throw fail("END must be >= START");
  if (step < 1e-8 * std::max(1.0, end)) throw fail("STEP is too small for these speeds");
  const double count = std::floor((end - start) / step + 1e-9) + 1.0;
  if (count > kMaxPoints) throw fail("more than " + std::to_string(kMaxPoints) + " points");
  std::vector<double> speeds;
  for (int i = 0; i < static_cast<int>(count); ++i) {
    // 12 significant digits when that is close: 0:0.1:0.3 gives 0.3, not 0.30000000000000004
    const double raw = start + i * step;
    const double rounded = std::stod(fmt::format("{:.12g}", raw));
    speeds.push_back(std::min(std::abs(rounded - raw) <= 1e-6 * step ? rounded : raw, end));
  }
  return speeds;
}

Format format_of(const std::string& out) {
  const std::string ext = std::filesystem::path(out).extension().string();
  std::string lower = ext;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (out.empty() || lower == ".csv") return Format::kCsv;
  if (lower == ".json") return Format::kJson;
  throw CaseError(kCommandLine, "--out", "the output file must end in .csv or .json, got \"" + out + "\"");
}

bool same_speed(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

json flight_settings(const FlightOptions& f) {
  json j;
  j["speed"] = f.ground_speed_kt ? "ground_speed" : "airspeed";
  j["climb_ft_per_min"] = f.climb_ft_min;
  j["track_deg"] = f.track_deg;
  if (!f.wind.empty()) j["wind"] = {{"speed_kt", f.wind[0]}, {"from_deg", f.wind[1]}};
  if (f.sideslip_deg) j["sideslip_deg"] = *f.sideslip_deg;
  else j["heading_offset_deg"] = f.heading_deg;
  j["turn_rate_deg_per_s"] = f.turn_rate_deg_s;
  if (!f.holds.empty()) j["hold"] = f.holds;
  return j;
}

// ---------------------------------------------------------------------------------------------
// CSV columns: taken from the report of the initial guess, so they depend on the case only

struct Column {
  std::string name;
  std::function<const json*(const json&)> get;  // the row's value, or nullptr
};

const json* member(const json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? nullptr : &*it;
}

const json* named(const json& row, const char* list, const std::string& name, const char* key) {
  const json* a = member(row, list);
  if (!a || !a->is_array()) return nullptr;
  for (const auto& e : *a)
    if (e.is_object() && e.value("name", "") == name) return member(e, key);
  return nullptr;
}

const json* nested(const json& row, const char* group, const std::string& key) {
  const json* g = member(row, group);
  return g ? member(*g, key.c_str()) : nullptr;
}

std::vector<Column> csv_columns(const json& templ, const std::vector<std::string>& unknowns) {
  std::vector<Column> cols;
  for (const char* key : {"speed_kt", "converged", "residual_norm", "iterations", "model_evaluations", "wall_seconds"})
    cols.push_back({key, [key](const json& r) { return member(r, key); }});
  for (const auto& c : templ.value("controls", json::array())) {
    const std::string name = c.at("name").get<std::string>();
    if (c.contains("deg")) cols.push_back({name + "_deg", [name](const json& r) { return named(r, "controls", name, "deg"); }});
    else cols.push_back({name, [name](const json& r) { return named(r, "controls", name, "value"); }});
  }
  for (const auto& p : templ.value("pilot_controls", json::array())) {
    const std::string name = p.at("name").get<std::string>();
    cols.push_back({name + "_percent", [name](const json& r) { return named(r, "pilot_controls", name, "percent"); }});
  }
  for (const char* key : {"roll_deg", "pitch_deg", "yaw_deg"})
    cols.push_back({key, [key](const json& r) { return nested(r, "attitude", key); }});
  const json inflow = templ.value("inflow", json::object());
  for (const auto& [key, value] : inflow.items()) {
    const std::string k = key;
    cols.push_back({k, [k](const json& r) { return nested(r, "inflow", k); }});
  }
  const std::pair<const char*, const char*> power[] = {{"main_rotor_power", "main_rotor"},
                                                       {"tail_rotor_power", "tail_rotor"},
                                                       {"total_power", "total"},
                                                       {"main_rotor_thrust", "main_rotor_thrust"}};
  for (const auto& [col, key] : power) {
    const std::string k = key;
    cols.push_back({col, [k](const json& r) { return nested(r, "power", k); }});
  }
  cols.push_back({"settings_hash", [](const json& r) { return member(r, "settings_hash"); }});
  cols.push_back({"message", [](const json& r) { return member(r, "message"); }});
  for (const auto& u : unknowns) cols.push_back({"u:" + u, [u](const json& r) { return nested(r, "unknowns", u); }});
  return cols;
}

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"') q += "\"\"";
    else if (ch == '\n' || ch == '\r') q += ' ';  // one line per row
    else q += ch;
  }
  return q + "\"";
}

std::string cell(const json* v) {
  if (!v) return "";
  if (v->is_boolean()) return v->get<bool>() ? "true" : "false";
  if (v->is_number_integer()) return std::to_string(v->get<long long>());
  if (v->is_number_unsigned()) return std::to_string(v->get<unsigned long long>());
  if (v->is_number()) return full_precision(v->get<double>());
  if (v->is_string()) return quote(v->get<std::string>());
  return quote(v->dump());
}

std::string csv_line(const std::vector<Column>& cols, const json& row) {
  std::string line;
  for (size_t k = 0; k < cols.size(); ++k) {
    if (k) line += ',';
    const json* v = cols[k].get(row);
    line += cols[k].name == "message" && !v ? "\"\"" : cell(v);
  }
  return line;
}

struct CsvRecord {
  int line = 0;             // 1-based line where the record starts
  std::string raw;          // its text without the line end
  std::vector<std::string> fields;
};

std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& path) {
  std::vector<CsvRecord> records;
  size_t i = 0;
  int line = 1;
  while (i < text.size()) {
    CsvRecord r;
    r.line = line;
    const size_t begin = i;
    std::string field;
    bool quoted = false, was_quoted = false;
    for (;;) {
      if (i == text.size()) {
        if (quoted) throw CaseError(path, "line " + std::to_string(r.line), "unterminated quoted field");
        break;
      }
      const char ch = text[i];
      if (quoted) {
        if (ch == '"') {
          if (i + 1 < text.size() && text[i + 1] == '"') {
            field += '"';
            ++i;
          } else {
            quoted = false;
          }
        } else {
          if (ch == '\n') ++line;
          field += ch;
        }
        ++i;
        continue;
      }
      if (ch == '"' && field.empty() && !was_quoted) {
        quoted = was_quoted = true;
        ++i;
        continue;
      }
      if (ch == ',') {
        r.fields.push_back(field);
        field.clear();
        was_quoted = false;
        ++i;
        continue;
      }
      if (ch == '\n' || ch == '\r') break;
      field += ch;
      ++i;
    }
    r.raw = text.substr(begin, i - begin);
    r.fields.push_back(field);
    if (i < text.size() && text[i] == '\r') ++i;
    if (i < text.size() && text[i] == '\n') {
      ++i;
      ++line;
    }
    if (!r.raw.empty()) records.push_back(std::move(r));
  }
  return records;
}

// ---------------------------------------------------------------------------------------------
// the sweep

using Starts = std::vector<std::pair<double, Eigen::VectorXd>>;  // converged points: speed, unknowns

struct Sweep {
  const SweepOptions* o = nullptr;
  const Case* c = nullptr;
  const Model* model = nullptr;
  Format format = Format::kCsv;
  std::vector<double> speeds;
  analysis::TrimOptions trim_options;  // at the reference speed; each point sets its own
  std::vector<std::string> unknown_names;
  std::vector<Column> columns;
  json settings;
  std::string settings_hash;  // of the flight condition and the --set overrides (CSV resume check)
};

// FNV-1a, 64 bit, as 16 hex digits: a CSV row records which flight condition and case overrides
// it was computed for, so that a resume with other settings is refused instead of mixed in.
std::string settings_hash_of(const std::string& case_name, const json& settings) {
  const std::string text = case_name + "\n" + settings.at("flight").dump() + "\n" + settings.at("set").dump();
  uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

std::optional<Eigen::VectorXd> unknowns_of(const json& row, const std::vector<std::string>& names) {
  const json* u = member(row, "unknowns");
  if (!u || !u->is_object() || u->size() != names.size()) return std::nullopt;
  Eigen::VectorXd V(names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    const json* v = member(*u, names[i].c_str());
    if (!v || !v->is_number() || !std::isfinite(v->get<double>())) return std::nullopt;
    V(i) = v->get<double>();
  }
  return V;
}

// One point; never throws. *V_out receives the unknowns when it converged.
json compute_point(const Sweep& s, double speed, const Eigen::VectorXd* V0, std::optional<double> start_kt,
                   Eigen::VectorXd* V_out) {
  const auto t0 = std::chrono::steady_clock::now();
  json row;
  try {
    analysis::TrimOptions to = s.trim_options;
    to.flight.speed_kt = speed;
    if (V0 && static_cast<int>(V0->size()) == static_cast<int>(s.unknown_names.size())) to.initial_unknowns = *V0;
    const analysis::TrimSolution run = analysis::trim(*s.c, *s.model, to);
    if (run.balance->unknown_names() != s.unknown_names)
      throw std::runtime_error("the trim unknowns at this speed differ from those of the sweep");
    row = trim_summary_json(*run.balance, run.result, run.summary);
    row["solver"] = trim::to_string(run.solver);
    row["status"] = analysis::to_string(run.status);
    row["wall_seconds"] = run.wall_seconds;
    if (run.result.V.size() == 0 && row.value("message", "").empty()) row["message"] = "the solver could not start";
    if (run.converged() && V_out) *V_out = run.result.V;
  } catch (const std::exception& e) {
    row = json::object();
    row["converged"] = false;
    row["message"] = e.what();
    row["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } catch (...) {
    row = json::object();
    row["converged"] = false;
    row["message"] = "unknown exception";
  }
  row["speed_kt"] = speed;
  row["settings_hash"] = s.settings_hash;
  row["start_speed_kt"] = start_kt ? json(*start_kt) : json(nullptr);
  return row;
}

// Points `indices` (increasing speed) in order; each starts from the converged point nearest in
// speed among `resumed` and the block's own converged points (else from the initial guess).
using Emit = std::function<void(int index, const std::string& row_json)>;

void compute_block(const Sweep& s, const std::vector<int>& indices, Starts starts, const Emit& emit,
                   std::optional<double> abort_at = std::nullopt) {
  for (const int i : indices) {
    const double speed = s.speeds[i];
    if (abort_at && same_speed(*abort_at, speed)) std::abort();  // tests: a worker that dies
    const std::pair<double, Eigen::VectorXd>* best = nullptr;
    for (const auto& st : starts)
      if (!best || std::abs(st.first - speed) < std::abs(best->first - speed) ||
          (std::abs(st.first - speed) == std::abs(best->first - speed) && st.first < best->first))
        best = &st;
    Eigen::VectorXd V;
    const json row = compute_point(s, speed, best ? &best->second : nullptr,
                                   best ? std::optional<double>(best->first) : std::nullopt, &V);
    if (V.size() > 0) starts.emplace_back(speed, V);
    emit(i, row.dump());
  }
}

struct Row {
  double speed_kt = 0.0;
  bool converged = false;
  std::string text;  // CSV line or one-line JSON
};

// Existing output file: its rows and the unknowns of its converged rows.
struct Existing {
  std::vector<Row> rows;
  Starts starts;
};

Existing read_csv_file(const Sweep& s, const std::string& path, const std::string& text) {
  const auto records = parse_csv(text, path);
  if (records.empty()) throw CaseError(path, "header", "the file is empty (use --restart to overwrite it)");
  const auto& header = records[0].fields;
  for (size_t k = 0; k < std::max(header.size(), s.columns.size()); ++k) {
    const std::string got = k < header.size() ? header[k] : "(none)";
    const std::string want = k < s.columns.size() ? s.columns[k].name : "(none)";
    if (got != want)
      throw CaseError(path, "header",
                      fmt::format("column {} is \"{}\", this sweep writes \"{}\": not a sweep of this case and trim "
                                  "selection (use --restart to overwrite it, or another --out)",
                                  k + 1, got, want));
  }
  Existing e;
  for (size_t r = 1; r < records.size(); ++r) {
    const auto& rec = records[r];
    const std::string where = "line " + std::to_string(rec.line);
    if (rec.fields.size() != header.size())
      throw CaseError(path, where, fmt::format("{} fields, the header has {}", rec.fields.size(), header.size()));
    Row row;
    const auto speed = parse_double(rec.fields[0]);
    if (!speed || !std::isfinite(*speed)) throw CaseError(path, where, "speed_kt \"" + rec.fields[0] + "\" is not a number");
    row.speed_kt = *speed;
    if (rec.fields[1] != "true" && rec.fields[1] != "false")
      throw CaseError(path, where, "converged must be true or false, got \"" + rec.fields[1] + "\"");
    row.converged = rec.fields[1] == "true";
    row.text = rec.raw;
    const size_t hash_column = s.columns.size() - s.unknown_names.size() - 2;  // before message
    if (rec.fields[hash_column] != s.settings_hash)
      throw CaseError(path, where,
                      "written for other flight-condition options or --set overrides (settings_hash " +
                          rec.fields[hash_column] + ", this sweep " + s.settings_hash +
                          "); use --restart to overwrite it, or another --out");
    if (row.converged) {
      Eigen::VectorXd V(s.unknown_names.size());
      bool ok = true;
      for (size_t i = 0; i < s.unknown_names.size() && ok; ++i) {
        const auto v = parse_double(rec.fields[s.columns.size() - s.unknown_names.size() + i]);
        ok = v && std::isfinite(*v);
        if (ok) V(i) = *v;
      }
      if (ok) e.starts.emplace_back(row.speed_kt, V);
    }
    e.rows.push_back(std::move(row));
  }
  return e;
}

Existing read_json_file(const Sweep& s, const std::string& path, const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const std::exception& ex) {
    throw CaseError(path, "--out", std::string("not valid JSON (use --restart to overwrite it): ") + ex.what());
  }
  if (!j.is_object() || !j.contains("points") || !j["points"].is_array())
    throw CaseError(path, "points", "not a sweep file (no \"points\" array; use --restart to overwrite it)");
  const std::string name = s.c->helicopter.name;
  const json file_case = j.contains("case") ? j["case"] : json();
  if (file_case != json(name))
    throw CaseError(path, "case", "the file is a sweep of " + file_case.dump() + ", this is a sweep of \"" + name +
                                      "\" (use --restart to overwrite it, or another --out)");
  if (j.contains("unknown_names") && j["unknown_names"] != json(s.unknown_names))
    throw CaseError(path, "unknown_names",
                    "the file's trim unknowns " + j["unknown_names"].dump() + " differ from this sweep's " +
                        json(s.unknown_names).dump() + " (use --restart to overwrite it)");
  if (j.contains("settings")) {
    for (const char* key : {"flight", "set"}) {
      const json& mine = s.settings.at(key);
      const json theirs = j["settings"].value(key, json());
      if (theirs != mine)
        throw CaseError(path, std::string("settings.") + key,
                        "the file was written for " + theirs.dump() + ", this sweep has " + mine.dump() +
                            " (use --restart to overwrite it, or another --out)");
    }
  }
  Existing e;
  int k = 0;
  for (const auto& p : j["points"]) {
    const std::string where = "points[" + std::to_string(k++) + "]";
    const json* speed = member(p, "speed_kt");
    const json* conv = member(p, "converged");
    if (!speed || !speed->is_number()) throw CaseError(path, where, "no numeric speed_kt");
    if (!conv || !conv->is_boolean()) throw CaseError(path, where, "no boolean converged");
    Row row{speed->get<double>(), conv->get<bool>(), p.dump()};
    if (row.converged) {
      if (p.contains("unknowns")) {
        const auto V = unknowns_of(p, s.unknown_names);
        if (!V) throw CaseError(path, where + ".unknowns", "not the unknowns of this trim (use --restart to overwrite it)");
        e.starts.emplace_back(row.speed_kt, *V);
      }
    }
    e.rows.push_back(std::move(row));
  }
  return e;
}

// The rows (kept sorted by speed), the progress lines and the output file.
class Collector {
 public:
  Collector(const Sweep& s, bool writer) : s_(s), writer_(writer), in_grid_(s.speeds.size(), false) {}

  // Adds a resumed row; returns the grid index it fills, -1 outside the grid, -2 for a
  // duplicate speed (the first row is kept).
  int add_existing(Row row) {
    const double v = row.speed_kt;
    const auto it = rows_.lower_bound(v);
    if ((it != rows_.end() && same_speed(it->first, v)) || (it != rows_.begin() && same_speed(std::prev(it)->first, v)))
      return -2;
    int index = -1;
    const auto g = std::lower_bound(s_.speeds.begin(), s_.speeds.end(), v);  // speeds increase
    for (auto c : {g, g == s_.speeds.begin() ? g : std::prev(g)})
      if (c != s_.speeds.end() && same_speed(*c, v) && !in_grid_[c - s_.speeds.begin()]) {
        index = static_cast<int>(c - s_.speeds.begin());
        in_grid_[index] = true;
        converged_[index] = row.converged;
        break;
      }
    rows_.emplace(v, std::move(row));
    return index;
  }

  void set_total(int resumed) { done_ = resumed; }

  // A finished point from a worker (the row's JSON text).
  void add(int index, const std::string& row_text) {
    json j;
    try {
      j = json::parse(row_text);
    } catch (const std::exception& e) {
      j = {{"converged", false}, {"message", std::string("garbled result from a worker: ") + e.what()}};
    }
    const double speed = s_.speeds.at(index);
    j["speed_kt"] = speed;
    Row row;
    row.speed_kt = speed;
    row.converged = j.value("converged", false);
    row.text = s_.format == Format::kCsv ? csv_line(s_.columns, j) : j.dump();
    rows_[speed] = std::move(row);
    in_grid_[index] = true;
    converged_[index] = j.value("converged", false);
    ++done_;
    if (writer_) {
      const json* w = member(j, "wall_seconds");
      const json* m = member(j, "message");
      const double wall = w && w->is_number() ? w->get<double>() : 0.0;
      if (converged_[index])
        fmt::print(stderr, "sweep: {}/{} points, {:g} kt converged ({:.2f} s)\n", done_, s_.speeds.size(), speed, wall);
      else
        fmt::print(stderr, "sweep: {}/{} points, {:g} kt NOT CONVERGED ({:.2f} s): {}\n", done_, s_.speeds.size(), speed,
                   wall, m && m->is_string() ? m->get<std::string>() : std::string());
      std::fflush(stderr);
      write(false);
    }
  }

  void fail(int index, const std::string& message) {
    json j = {{"converged", false}, {"message", message}, {"speed_kt", s_.speeds.at(index)}};
    add(index, j.dump());
  }

  std::string text() const {
    std::string t;
    if (s_.format == Format::kCsv) {
      for (size_t k = 0; k < s_.columns.size(); ++k) t += (k ? "," : "") + s_.columns[k].name;
      t += "\n";
      for (const auto& [speed, r] : rows_) t += r.text + "\n";
      return t;
    }
    t = "{\n  \"case\": " + json(s_.c->helicopter.name).dump() + ",\n  \"settings\": " + s_.settings.dump() +
        ",\n  \"unknown_names\": " + json(s_.unknown_names).dump() + ",\n  \"points\": [";
    bool first = true;
    for (const auto& [speed, r] : rows_) {
      t += (first ? "\n    " : ",\n    ") + r.text;
      first = false;
    }
    return t + (first ? "]\n}\n" : "\n  ]\n}\n");
  }

  // Rewrites the file (atomically). Unless `force`, a write is skipped while less than nine times
  // the last write's duration has passed since it ended, so that rewriting a large file after
  // every point takes at most about a tenth of the run (small files: every point).
  void write(bool force) {
    if (!writer_ || s_.o->out.empty()) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_write_end_ < 9 * last_write_duration_) {
      dirty_ = true;
      return;
    }
    try {
      write_file_atomically(s_.o->out, text());
    } catch (const std::exception& e) {
      throw CaseError(s_.o->out, "--out", std::string("cannot write file: ") + e.what());
    }
    last_write_end_ = std::chrono::steady_clock::now();
    last_write_duration_ = last_write_end_ - now;
    dirty_ = false;
  }
  // Writes what a skipped write left out.
  void flush() {
    if (dirty_) write(true);
  }

  // 0 when every point of the speed range converged, else 1.
  int status() const {
    for (size_t i = 0; i < s_.speeds.size(); ++i) {
      const auto it = converged_.find(static_cast<int>(i));
      if (!in_grid_[i] || it == converged_.end() || !it->second) return 1;
    }
    return 0;
  }

  int done() const { return done_; }

  std::vector<int> missing() const {
    std::vector<int> m;
    for (size_t i = 0; i < s_.speeds.size(); ++i)
      if (!in_grid_[i]) m.push_back(static_cast<int>(i));
    return m;
  }

  int converged_count() const {
    int n = 0;
    for (const auto& [i, c] : converged_) n += c ? 1 : 0;
    return n;
  }

 private:
  const Sweep& s_;
  bool writer_;
  std::map<double, Row> rows_;
  std::vector<bool> in_grid_;
  std::map<int, bool> converged_;
  int done_ = 0;
  std::chrono::steady_clock::time_point last_write_end_{};
  std::chrono::steady_clock::duration last_write_duration_{};
  bool dirty_ = false;
};

// ---------------------------------------------------------------------------------------------
// interruption (SIGINT, SIGTERM, SIGHUP): the parent stops its workers, writes the finished
// points and exits with 128 + the signal; a second signal acts at once (SA_RESETHAND)

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) { g_signal = sig; }

struct Interrupted {};

class StopSignals {
 public:
  StopSignals() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;  // no SA_RESTART: poll() returns EINTR
    for (int k = 0; k < 3; ++k) ::sigaction(kSignals[k], &sa, &old_[k]);
  }
  ~StopSignals() {
    for (int k = 0; k < 3; ++k) ::sigaction(kSignals[k], &old_[k], nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  static void check() {
    if (g_signal) throw Interrupted{};
  }
  static void reset_in_child() {
    for (int sig : kSignals) ::signal(sig, SIG_DFL);
  }

 private:
  static constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction old_[3];
};

// ---------------------------------------------------------------------------------------------
// worker processes (--jobs N)

void write_all(int fd, const std::string& text) {
  size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(4);  // the parent is gone
    off += static_cast<size_t>(n);
  }
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("signal ") + strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

std::vector<std::vector<int>> split_blocks(const std::vector<int>& todo, int n) {
  std::vector<std::vector<int>> blocks(n);
  const size_t m = todo.size();
  for (int k = 0; k < n; ++k)
    blocks[k].assign(todo.begin() + m * k / n, todo.begin() + m * (k + 1) / n);
  return blocks;
}

void run_forked(const Sweep& s, const std::vector<int>& todo, const Starts& starts, Collector& collector, int jobs) {
  struct Worker {
    pid_t pid = -1;
    int fd = -1;
    std::vector<int> indices;
    std::vector<bool> reported;
    std::string buffer;
  };
  const auto blocks = split_blocks(todo, jobs);
  std::vector<Worker> workers;
  std::fflush(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = getpid();
  auto stop_all = [&] {
    for (auto& w : workers) {
      if (w.fd >= 0) ::close(w.fd);
      if (w.pid > 0) {
        ::kill(w.pid, SIGTERM);
        int st = 0;
        while (::waitpid(w.pid, &st, 0) < 0 && errno == EINTR) {}
      }
    }
  };
  for (const auto& block : blocks) {
    if (block.empty()) continue;
    int fds[2];
    if (::pipe(fds) != 0) {
      stop_all();
      throw std::runtime_error(std::string("sweep: cannot create a pipe: ") + std::strerror(errno));
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
      const int err = errno;
      ::close(fds[0]);
      ::close(fds[1]);
      stop_all();
      throw std::runtime_error(std::string("sweep: cannot start a worker process: ") + std::strerror(err));
    }
    if (pid == 0) {  // worker: compute the block, one line per point to the parent, never return
      ::close(fds[0]);
      for (const auto& w : workers) ::close(w.fd);
#ifdef __linux__
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
#endif
      if (getppid() != parent) _exit(5);
      ::signal(SIGPIPE, SIG_DFL);
      StopSignals::reset_in_child();
      // ROTORAD_SWEEP_TEST_ABORT_AT_KT: the tests' way to kill a worker at a speed
      std::optional<double> abort_at;
      if (const char* a = std::getenv("ROTORAD_SWEEP_TEST_ABORT_AT_KT")) abort_at = parse_double(a);
      int code = 0;
      try {
        compute_block(
            s, block, starts,
            [&](int index, const std::string& row) { write_all(fds[1], std::to_string(index) + " " + row + "\n"); },
            abort_at);
      } catch (...) {
        code = 3;
      }
      ::close(fds[1]);
      _exit(code);
    }
    ::close(fds[1]);
    Worker w;
    w.pid = pid;
    w.fd = fds[0];
    w.indices = block;
    w.reported.assign(block.size(), false);
    workers.push_back(std::move(w));
  }

  try {
    auto handle_line = [&](Worker& w, const std::string& line) {
      const size_t sp = line.find(' ');
      int index = -1;
      try {
        index = std::stoi(line.substr(0, sp));
      } catch (const std::exception&) {
        return;
      }
      const auto it = std::find(w.indices.begin(), w.indices.end(), index);
      if (it == w.indices.end() || w.reported[it - w.indices.begin()]) return;
      w.reported[it - w.indices.begin()] = true;
      collector.add(index, sp == std::string::npos ? std::string() : line.substr(sp + 1));
    };
    for (;;) {
      StopSignals::check();
      std::vector<pollfd> pfds;
      std::vector<Worker*> owners;
      for (auto& w : workers)
        if (w.fd >= 0) {
          pfds.push_back({w.fd, POLLIN, 0});
          owners.push_back(&w);
        }
      if (pfds.empty()) break;
      const int n = ::poll(pfds.data(), pfds.size(), -1);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("sweep: poll failed: ") + std::strerror(errno));
      }
      for (size_t k = 0; k < pfds.size(); ++k) {
        if (!(pfds[k].revents & (POLLIN | POLLHUP | POLLERR | POLLNVAL))) continue;
        Worker& w = *owners[k];
        char buf[65536];
        const ssize_t got = ::read(w.fd, buf, sizeof buf);
        if (got < 0 && errno == EINTR) continue;
        if (got > 0) {
          w.buffer.append(buf, static_cast<size_t>(got));
          size_t nl;
          while ((nl = w.buffer.find('\n')) != std::string::npos) {
            const std::string line = w.buffer.substr(0, nl);
            w.buffer.erase(0, nl + 1);
            handle_line(w, line);
          }
          continue;
        }
        // end of the pipe: the worker finished or died
        ::close(w.fd);
        w.fd = -1;
        int status = 0;
        while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {}
        const pid_t pid = w.pid;
        w.pid = -1;
        StopSignals::check();  // workers killed with the parent by a signal: no failed rows for them
        for (size_t i = 0; i < w.indices.size(); ++i)
          if (!w.reported[i]) {
            w.reported[i] = true;
            collector.fail(w.indices[i], fmt::format("worker process {} ended ({}) before this point", pid,
                                                     describe_status(status)));
          }
      }
    }
  } catch (...) {
    stop_all();
    throw;
  }
}

// ---------------------------------------------------------------------------------------------
// MPI (mpirun -np N): the same blocks by rank, rank 0 gathers and writes

int mpi_world_size() {
  const char* v = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!v) return 1;
  const auto n = parse_double(v);
  return n && *n >= 1 ? static_cast<int>(*n) : 1;
}

#ifdef ROTORAD_HAVE_MPI
// The session goes through the profiling names PMPI_*: Debian's sequential MUMPS (linked in by
// Ipopt) exports dummy MPI_Init, MPI_Comm_rank, MPI_Finalize and MPI_Wtime, which can shadow
// OpenMPI's depending on the link order; the PMPI_ names are OpenMPI's alone. (MUMPS itself only
// calls its Fortran dummies mpi_*_, which libmpi does not define, so it is not disturbed.)
class MpiSession {
 public:
  MpiSession() {
    int initialized = 0;
    PMPI_Initialized(&initialized);
    if (!initialized) PMPI_Init(nullptr, nullptr);
    PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    PMPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() {
    int finalized = 0;
    PMPI_Finalized(&finalized);
    if (!finalized) PMPI_Finalize();
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0's text on every rank.
  std::string broadcast(std::string text) const {
    long long n = static_cast<long long>(text.size());
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    text.resize(static_cast<size_t>(n));
    if (n > 0) MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
    return text;
  }

 private:
  int rank_ = 0, size_ = 1;
};

constexpr int kTagRow = 1, kTagDone = 2;

int run_mpi(const MpiSession& mpi, const Sweep& s, const std::vector<int>& todo, const Starts& starts,
            Collector& collector) {
  const auto blocks = split_blocks(todo, mpi.size());
  const auto& mine = blocks[mpi.rank()];
  if (mpi.rank() != 0) {
    compute_block(s, mine, starts, [&](int index, const std::string& row) {
      const std::string line = std::to_string(index) + " " + row;
      MPI_Send(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, kTagRow, MPI_COMM_WORLD);
    });
    MPI_Send(nullptr, 0, MPI_CHAR, 0, kTagDone, MPI_COMM_WORLD);
    int status = 0;
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return status;
  }
  std::exception_ptr error;
  auto add = [&](int index, const std::string& row) {
    if (error) return;
    try {
      collector.add(index, row);
    } catch (...) {
      error = std::current_exception();
    }
  };
  try {
    collector.write(true);  // a valid file from the start (and a check that it can be written)
  } catch (...) {
    error = std::current_exception();
  }
  int done_ranks = 0;
  auto drain = [&](bool block) {
    while (done_ranks < mpi.size() - 1) {
      MPI_Status st;
      int flag = 0;
      if (block) {
        MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
        flag = 1;
      } else {
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      }
      if (!flag) return;
      int count = 0;
      MPI_Get_count(&st, MPI_CHAR, &count);
      std::string buf(static_cast<size_t>(count), '\0');
      MPI_Recv(buf.data(), count, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (st.MPI_TAG == kTagDone) {
        ++done_ranks;
        continue;
      }
      const size_t sp = buf.find(' ');
      if (sp == std::string::npos) continue;
      add(std::stoi(buf.substr(0, sp)), buf.substr(sp + 1));
    }
  };
  compute_block(s, mine, starts, [&](int index, const std::string& row) {
    add(index, row);
    drain(false);
  });
  drain(true);
  if (!error) {
    try {
      collector.flush();
    } catch (...) {
      error = std::current_exception();
    }
  }
  int status = error ? 2 : collector.status();
  MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (error) std::rethrow_exception(error);
  return status;
}
#endif

// ---------------------------------------------------------------------------------------------

int run(const SweepOptions& o) {
  const int world = mpi_world_size();
#ifndef ROTORAD_HAVE_MPI
  if (world > 1)
    throw CaseError(kCommandLine, "mpirun",
                    "this rotorad was built without MPI (install libopenmpi-dev and re-run cmake); use --jobs N instead");
#endif
  if (world > 1 && o.jobs > 1)
    throw CaseError(kCommandLine, "--jobs", "under mpirun the ranks are the workers: leave out --jobs");

  Sweep s;
  s.o = &o;
  s.speeds = parse_speeds(o.speed);
  s.format = format_of(o.out);
  const Case c = load_case(o.c.name_or_path, o.c.overrides);
  const Model model = build_model(c);
  s.c = &c;
  s.model = &model;

  // The trim at the first speed whose flight condition is possible fixes the unknowns, the run
  // options and the CSV columns (an impossible flight condition at other speeds is a failed row).
  s.trim_options = trim_options(o.flight, o.solver);
  std::optional<double> reference;
  std::optional<CaseError> first_error;
  for (const double v : s.speeds) {
    try {
      s.trim_options.flight.speed_kt = v;
      analysis::flight_condition(s.trim_options.flight, c.helicopter);
      reference = v;
      break;
    } catch (const CaseError& e) {
      if (!first_error) first_error = e;
    }
  }
  if (!reference) throw *first_error;
  s.trim_options.flight.speed_kt = *reference;
  const auto hb = analysis::harmonic_balance(c, model, s.trim_options);
  analysis::run_options(s.trim_options, *hb, c.source);  // the solver options fit the case
  s.unknown_names = hb->unknown_names();
  trim::TrimResult guess;
  guess.V = hb->initial_guess();
  s.columns = csv_columns(trim_summary_json(*hb, guess, trim::summarize(*hb, guess, o.solver.tolerance)), s.unknown_names);
  s.settings = {{"flight", flight_settings(o.flight)},
                {"set", o.c.overrides},
                {"solver", {{"solver", o.solver.solver},
                            {"objective", o.solver.objective},
                            {"reference", o.solver.references},
                            {"bound", o.solver.bounds},
                            {"stick_bounds", !o.solver.no_stick_bounds},
                            {"tolerance", o.solver.tolerance},
                            {"max_iterations", o.solver.max_iterations}}}};
  s.settings_hash = settings_hash_of(c.helicopter.name, s.settings);

#ifdef ROTORAD_HAVE_MPI
  std::unique_ptr<MpiSession> mpi;
  if (world > 1) mpi = std::make_unique<MpiSession>();
  const bool writer = !mpi || mpi->rank() == 0;
#else
  const bool writer = true;
#endif

  // an existing output file: resume from it
  // (rank 0 reads it and sends its text to the other ranks, so that every rank resumes the same rows)
  std::string existing_text;
  std::string state;  // "": no file, "1": read, otherwise why it could not be read
  if (!o.out.empty() && !o.restart && writer && std::filesystem::exists(o.out)) {
    std::ifstream in(o.out, std::ios::binary);
    std::stringstream ss;
    if (in) ss << in.rdbuf();
    if (in && !in.bad()) {
      existing_text = ss.str();
      state = "1";
    } else {
      state = "cannot read the existing file (use --restart to overwrite it)";
    }
  }
#ifdef ROTORAD_HAVE_MPI
  if (mpi) {
    state = mpi->broadcast(state);
    existing_text = mpi->broadcast(existing_text);
  }
#endif
  if (!state.empty() && state != "1") throw CaseError(o.out, "--out", state);
  const bool exists = state == "1";
  Existing existing;
  if (exists)
    existing = s.format == Format::kCsv ? read_csv_file(s, o.out, existing_text) : read_json_file(s, o.out, existing_text);

  Collector collector(s, writer);
  int resumed = 0, outside = 0;
  for (auto& row : existing.rows) {
    const int index = collector.add_existing(std::move(row));
    if (index >= 0) ++resumed;
    else if (index == -1) ++outside;
  }
  collector.set_total(resumed);
  const std::vector<int> todo = collector.missing();  // grid points without a row, in increasing speed
  if (writer && exists)
    fmt::print(stderr, "sweep: resuming {}: {} of {} points already done, skipping them; {} to compute{}\n", o.out,
               resumed, s.speeds.size(), todo.size(),
               outside ? fmt::format(" ({} rows outside this speed range kept)", outside) : std::string());
#ifdef ROTORAD_HAVE_MPI
  if (mpi) {
    const int status = run_mpi(*mpi, s, todo, existing.starts, collector);
    if (mpi->rank() == 0) {
      if (o.out.empty()) std::cout << collector.text() << std::flush;
      else fmt::print(stderr, "sweep: wrote {}: {} of {} points converged ({} ranks)\n", o.out,
                      collector.converged_count(), s.speeds.size(), mpi->size());
    }
    return status;
  }
#endif
  collector.write(true);  // a valid file from the start (and a check that it can be written)
  const int jobs = std::min<int>(o.jobs, static_cast<int>(todo.size()));
  {
    g_signal = 0;
    const StopSignals stop_signals;
    try {
      if (jobs > 1) {
        run_forked(s, todo, existing.starts, collector, jobs);
      } else {
        compute_block(s, todo, existing.starts, [&](int index, const std::string& row) {
          collector.add(index, row);
          StopSignals::check();
        });
      }
    } catch (const Interrupted&) {
      const int sig = g_signal;
      collector.flush();
      if (o.out.empty()) std::cout << collector.text() << std::flush;
      fmt::print(stderr, "sweep: interrupted ({}); {} finished points are in {}\n", strsignal(sig),
                 collector.done(), o.out.empty() ? "the output" : o.out);
      return 128 + sig;
    }
  }
  collector.flush();
  if (o.out.empty()) std::cout << collector.text() << std::flush;
  else
    fmt::print(stderr, "sweep: wrote {}: {} of {} points converged\n", o.out, collector.converged_count(),
               s.speeds.size());
  return collector.status();
}

}  // namespace

Runner register_sweep(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "trims over a range of speeds with continuation, in parallel processes (--jobs N or mpirun -np N)");
  add_case_options(cmd, o->c);
  cmd->add_option("--speed", o->speed,
                  "airspeeds START:STEP:END in knots, e.g. 0:10:150 (nondimensional cases: V / (Omega R))")
      ->required();
  add_flight_options(cmd, o->flight, false);
  add_solver_options(cmd, o->solver);
  cmd->add_option("--jobs", o->jobs, "worker processes (default 1); under mpirun the ranks are the workers")
      ->check(CLI::Range(1, kMaxJobs));
  cmd->add_option("--out", o->out,
                  "write the rows to FILE.csv or FILE.json (atomically after every point; an existing file is "
                  "resumed); default: CSV on stdout at the end");
  cmd->add_flag("--restart", o->restart, "ignore (and overwrite) an existing --out file instead of resuming it");
  return [o] { return run(*o); };
}

}  // namespace rotorad::cli
