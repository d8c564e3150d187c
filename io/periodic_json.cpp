#include "io/periodic_json.h"

#include "core/units.h"
#include "core/case_error.h"
#include "io/atomic_file.h"
#include "io/linear_json.h"
#include "io/matrix_export.h"
#include "io/trim_json.h"
#include "linear/trim_linearization.h"

#include <cmath>
#include <map>

namespace rotorad {

namespace {

using nlohmann::json;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// .mat or .csv through io/matrix_export.h (names as `rotorad linearize` writes them): the harmonic
// matrices, the name and unit lists and, with Floquet, the monodromy matrix Phi, the multipliers
// (n x 2: re, im), the exponents and their matched A_0 eigenvalues (n x 4: re, im, frequency,
// damping) and the exponents' labels.
void write_export(const std::string& path, const json& j, const periodic::HarmonicModel& h,
                  const periodic::FloquetAnalysis* f) {
  ExportSet set;
  for (const auto& [name, m] : h.named()) set.matrices.emplace_back(name, *m);
  set.name_lists = {{"states", signal_names(h.states)},      {"inputs", signal_names(h.inputs)},
                    {"outputs", signal_names(h.outputs)},    {"state_units", signal_units(h.states)},
                    {"input_units", signal_units(h.inputs)}, {"output_units", signal_units(h.outputs)}};
  if (f) {
    set.matrices.emplace_back("Phi", f->monodromy.Phi);
    const int n = static_cast<int>(f->exponents.size());
    Eigen::MatrixXd mu(n, 2), eta(n, 4), a0(n, 4);
    std::vector<std::string> labels;
    for (int i = 0; i < n; ++i) {
      const auto& e = f->exponents[i];
      const double w0 = std::abs(e.constant_coefficient);
      mu.row(i) << e.multiplier.real(), e.multiplier.imag();
      eta.row(i) << e.exponent.real(), e.exponent.imag(), e.frequency, e.damping;
      a0.row(i) << e.constant_coefficient.real(), e.constant_coefficient.imag(), w0,
          w0 > 0.0 ? -e.constant_coefficient.real() / w0 : 0.0;
      labels.push_back(e.label);
    }
    set.matrices.emplace_back("floquet_multipliers", mu);
    set.matrices.emplace_back("floquet_exponents", eta);
    set.matrices.emplace_back("constant_coefficient_eigenvalues", a0);
    set.name_lists.emplace_back("floquet_labels", labels);
    set.scalars.emplace_back("integration_error_estimate", f->monodromy.error_estimate);
  }
  set.strings = {{"frame", h.frame},
                 {"case_name", j["case"].get<std::string>()},
                 {"time_unit", j["period"]["time_unit"].get<std::string>()}};
  set.scalars.emplace_back("period_azimuth_rad", j["period"]["azimuth_rad"].get<double>());
  set.scalars.emplace_back("period_time", j["period"]["time"].get<double>());
  set.scalars.emplace_back("rotor_speed", j["rotor_speed"].get<double>());
  if (j["flight"].contains("airspeed_kt"))
    set.scalars.emplace_back("airspeed_kt", j["flight"]["airspeed_kt"].get<double>());
  if (ends_with(path, ".mat")) {
    write_mat(path, set);
    return;
  }
  std::map<std::string, std::string> rows, cols;
  for (const auto& [name, m] : h.named()) {
    rows[name] = name[0] == 'A' || name[0] == 'B' ? "states" : "outputs";
    cols[name] = name[0] == 'A' || name[0] == 'C' ? "states" : "inputs";
  }
  if (f) rows["Phi"] = "states", cols["Phi"] = "states";
  write_csv(path, set, rows, cols);
}

}  // namespace

json periodic_json(const analysis::PeriodicModel& m) {
  const analysis::PeriodicOptions& o = m.options;
  const periodic::HarmonicModel& h = m.harmonics;
  const analysis::TrimSolution& run = m.trim;
  const double omega = m.rotor_speed, period = m.period_azimuth;
  const periodic::FloquetAnalysis* f = m.floquet ? &*m.floquet : nullptr;
  json j;
  j["case"] = run.case_name;
  j["flight"] = flight_json(run.flight);
  j["wall_seconds"] = m.wall_seconds;
  j["converged"] = true;
  j["frame"] = rotorad::to_string(o.frame);
  j["derivatives"] = o.derivatives == linear::Derivatives::kCentralDifference ? "fd" : "ad";
  j["rotor_speed"] = omega;
  const std::string tu = m.time_unit;
  j["period"] = {{"azimuth_rad", period},
                 {"time", period / omega},
                 {"time_unit", tu},
                 {"fundamental_frequency", omega * 2.0 * units::kPi / period}};
  if (tu == "s") j["period"]["seconds"] = period / omega;
  j["harmonics"] = o.harmonics;
  j["points"] = m.points;
  j["harmonic_method"] = o.method == periodic::HarmonicMethod::kQuadrature ? "quadrature" : "galerkin";
  j["trim"] = {{"converged", true},
               {"residual_norm", run.result.residual_norm},
               {"iterations", run.result.iterations},
               {"solver", rotorad::to_string(run.solver)}};
  j["trim"]["unknowns"] = json::object();
  for (int i = 0; i < run.balance->unknowns(); ++i)
    j["trim"]["unknowns"][run.balance->unknown_names()[i]] = run.result.V(i);
  j["states"] = signals_json(h.states);
  j["inputs"] = signals_json(h.inputs);
  j["outputs"] = signals_json(h.outputs);
  j["reconstruction_check"] = {{"azimuth_rad", m.check_azimuth}, {"relative_error_A", m.reconstruction_error}};
  std::vector<std::string> matrix_names;
  for (const auto& [name, matrix] : h.named()) j[name] = matrix_json(*matrix), matrix_names.push_back(name);
  j["matrix_names"] = matrix_names;

  if (f) {
    json mult = json::array(), expo = json::array(), cc = json::array();
    for (const auto& e : f->exponents) {
      mult.push_back({{"re", e.multiplier.real()}, {"im", e.multiplier.imag()}, {"abs", std::abs(e.multiplier)}});
      expo.push_back({{"re", e.exponent.real()},
                      {"im", e.exponent.imag()},
                      {"frequency", e.frequency},
                      {"damping", e.damping},
                      {"label", e.label},
                      {"principal_im", e.principal.imag()},
                      {"shift", e.shift}});
      cc.push_back(
          {{"re", e.constant_coefficient.real()}, {"im", e.constant_coefficient.imag()}, {"label", e.constant_label}});
    }
    j["floquet"] = {{"multipliers", mult},
                    {"exponents", expo},
                    {"constant_coefficient", cc},
                    {"integration_error_estimate", f->monodromy.error_estimate},
                    {"converged", f->monodromy.converged},
                    {"steps", f->monodromy.steps},
                    {"lobatto_points", m.floquet_lobatto_points},
                    {"evaluations", f->monodromy.evaluations},
                    {"smallest_step_azimuth_rad", f->monodromy.smallest_step},
                    {"method", o.floquet_steps ? "Lobatto IIIA collocation (order 6), uniform steps, error estimate "
                                                 "against half the steps"
                                               : "Lobatto IIIA collocation (order 6), adaptive bisection, error "
                                                 "estimate from every step against its two halves"},
                    {"monodromy", matrix_json(f->monodromy.Phi)}};
  }

  return j;
}

void write_periodic_output(const std::string& path, const analysis::PeriodicModel& m) {
  const std::string ext = result_extension(path, {".json", ".mat", ".csv"});
  try {
    if (ext == ".json")
      write_file_atomically(path, periodic_json(m).dump(2) + "\n");
    else
      write_export(path, periodic_json(m), m.harmonics, m.floquet ? &*m.floquet : nullptr);
  } catch (const CaseError&) {
    throw;
  } catch (const std::exception& e) {
    throw CaseError(path, "--out", std::string("cannot write file: ") + e.what());
  }
}

}  // namespace rotorad
