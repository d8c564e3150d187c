// rotorad periodic: the periodic linear model about a trim. Trims first (exit 1 with the trim's
// message when it does not converge: never a model about a non-trim), then decomposes A(psi), B,
// C, D over the fundamental period into harmonics by Gauss-Legendre quadrature (seed eq.
// 227-230) and, with --floquet, integrates the monodromy matrix from the exact A(psi) and reports
// the multipliers and characteristic exponents beside the constant-coefficient eigenvalues
// (periodic/harmonics.h, periodic/floquet.h, docs/periodic.md).
#include "cli/commands.h"
#include "cli/linear_output.h"
#include "cli/trim_options.h"
#include "io/atomic_file.h"
#include "io/matrix_export.h"
#include "io/model_from_case.h"
#include "linear/trim_linearization.h"
#include "periodic/floquet.h"
#include "periodic/harmonics.h"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

namespace rotorad::cli {

namespace {

using nlohmann::json;
const char* kCommandLine = "command line";

struct PeriodicOptions {
  CaseOptions c;
  FlightOptions flight;
  SolverOptions solver;
  std::string frame = "nonrotating";
  int harmonics = 2;
  int points = 0;  // 0: the case's linearization azimuth_points (MPTLIN)
  std::string harmonic_method = "galerkin";
  bool floquet = false;
  int floquet_steps = 0;
  double floquet_tolerance = 1e-10;
  std::string derivatives = "ad";
  bool json = false;
  std::string out;
};

std::string time_unit(UnitSystem u) { return u == UnitSystem::kNondimensional ? "1/Omega" : "s"; }

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// .mat or .csv through io/matrix_export.h (names as `rotorad linearize` writes them): the harmonic
// matrices, the name and unit lists and, with --floquet, the monodromy matrix Phi, the multipliers
// (n x 2: re, im), the exponents and their matched A_0 eigenvalues (n x 4: re, im, frequency,
// damping) and the exponents' labels.
void write_export(const std::string& path, const json& j, const periodic::HarmonicModel& h,
                  const periodic::FloquetAnalysis* f) {
  ExportSet set;
  for (const auto& [name, m] : h.named()) set.matrices.emplace_back(name, *m);
  set.name_lists = {{"states", signal_names(h.states)},       {"inputs", signal_names(h.inputs)},
                    {"outputs", signal_names(h.outputs)},     {"state_units", signal_units(h.states)},
                    {"input_units", signal_units(h.inputs)},  {"output_units", signal_units(h.outputs)}};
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
  if (j["flight"].contains("airspeed_kt")) set.scalars.emplace_back("airspeed_kt", j["flight"]["airspeed_kt"].get<double>());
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

int run(const PeriodicOptions& o) {
  const Case c = load_case(o.c.name_or_path, o.c.overrides);
  const Model model = build_model(c);
  const auto& P = c.helicopter;
  if (o.harmonics < 0) throw CaseError(kCommandLine, "--harmonics", "must be >= 0");
  const int points = o.points > 0 ? o.points : c.linearization.azimuth_points;
  if (points < 2 * o.harmonics + 1)
    throw CaseError(kCommandLine, "--points",
                    fmt::format("{} azimuths cannot resolve {} harmonics (at least 2 N + 1 = {} are needed)", points,
                                o.harmonics, 2 * o.harmonics + 1));
  if (!o.out.empty() && !ends_with(o.out, ".json") && !ends_with(o.out, ".mat") && !ends_with(o.out, ".csv"))
    throw CaseError(o.out, "--out", "the output file must end in .json, .mat or .csv");
  if (o.floquet_steps != 0 && (o.floquet_steps < 2 || o.floquet_steps % 2 != 0))
    throw CaseError(kCommandLine, "--floquet-steps", "must be even and at least 2 (or 0: adaptive)");
  const linear::Frame frame = o.frame == "rotating" ? linear::Frame::kRotating : linear::Frame::kNonrotating;
  const linear::Derivatives d = o.derivatives == "fd" ? linear::Derivatives::kCentralDifference : linear::Derivatives::kAD;
  const double step = c.linearization.perturbation;
  std::unique_ptr<linear::Linearizer> lin;
  try {
    lin = std::make_unique<linear::Linearizer>(model, c.linearization.selection, frame);
  } catch (const std::invalid_argument& e) {
    throw CaseError(c.source, "linearization", e.what());
  }

  const trim::FlightCondition flight = flight_condition(o.flight, P, option_speed_kt(o.flight));
  trim::HarmonicBalance hb(model, c.trim, flight);
  apply_holds(o.flight, hb);
  const trim::TrimRunOptions run_options = trim_run_options(o.solver, hb, c.source);
  const trim::TrimRun run = trim::run_trim(hb, run_options);
  if (run.result.V.size() == 0) throw CaseError(c.source, "trim", run.result.message);

  json j;
  j["case"] = P.name;
  j["flight"] = flight_json(o.flight);
  if (!run.converged) {
    const std::string message = run.report.value("message", run.result.message);
    std::vector<std::string> unsatisfied;
    if (run.report.contains("unsatisfied_equations"))
      unsatisfied = run.report["unsatisfied_equations"].get<std::vector<std::string>>();
    fmt::print(stderr, "rotorad: error: the trim did not converge, no periodic model: {}{}{}\n", message,
               unsatisfied.empty() ? "" : "; unsatisfied equations: ", fmt::join(unsatisfied, " "));
    if (o.json) {
      j["converged"] = false;
      j["message"] = message;
      j["trim"] = run.report;
      std::cout << j.dump(2) << "\n";
    }
    return 1;
  }

  const double omega = P.rotor.omega;
  const double period = linear::fundamental_period(frame, model.layout().nb);
  const periodic::HarmonicMethod method =
      o.harmonic_method == "quadrature" ? periodic::HarmonicMethod::kQuadrature : periodic::HarmonicMethod::kGalerkin;
  const periodic::HarmonicModel h = [&] {
    try {
      return periodic::harmonic_model(*lin, hb, run.result.V, o.harmonics, points, d, step, method);
    } catch (const linear::SingularMassMatrix& e) {
      throw CaseError(c.source, "linearization", e.what());
    }
  }();
  // the reconstruction checked at an azimuth between the quadrature nodes
  const double psi_check = 0.3 * period;
  const double reconstruction_error =
      periodic::reconstruction_error(h, linear::linearize_trim(*lin, hb, run.result.V, psi_check, d, step));

  j["converged"] = true;
  j["frame"] = linear::to_string(frame);
  j["derivatives"] = o.derivatives;
  j["rotor_speed"] = omega;
  const std::string tu = time_unit(P.units);
  j["period"] = {{"azimuth_rad", period},
                 {"time", period / omega},
                 {"time_unit", tu},
                 {"fundamental_frequency", omega * 2.0 * M_PI / period}};
  if (tu == "s") j["period"]["seconds"] = period / omega;
  j["harmonics"] = o.harmonics;
  j["points"] = points;
  j["harmonic_method"] = o.harmonic_method;
  j["trim"] = {{"converged", true},
               {"residual_norm", run.result.residual_norm},
               {"iterations", run.result.iterations},
               {"solver", run.report.value("solver", o.solver.solver)}};
  if (run.report.contains("unknowns")) j["trim"]["unknowns"] = run.report["unknowns"];
  j["states"] = signals_json(h.states);
  j["inputs"] = signals_json(h.inputs);
  j["outputs"] = signals_json(h.outputs);
  j["reconstruction_check"] = {{"azimuth_rad", psi_check}, {"relative_error_A", reconstruction_error}};
  std::vector<std::string> matrix_names;
  for (const auto& [name, m] : h.named()) j[name] = matrix_json(*m), matrix_names.push_back(name);
  j["matrix_names"] = matrix_names;

  std::unique_ptr<periodic::FloquetAnalysis> f;
  if (o.floquet) {
    periodic::MonodromyOptions mo;
    mo.steps = o.floquet_steps;
    mo.tolerance = o.floquet_tolerance;
    f = std::make_unique<periodic::FloquetAnalysis>(periodic::floquet(*lin, hb, run.result.V, h.constant(), mo, d, step));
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
      cc.push_back({{"re", e.constant_coefficient.real()},
                    {"im", e.constant_coefficient.imag()},
                    {"label", e.constant_label}});
    }
    j["floquet"] = {{"multipliers", mult},
                    {"exponents", expo},
                    {"constant_coefficient", cc},
                    {"integration_error_estimate", f->monodromy.error_estimate},
                    {"converged", f->monodromy.converged},
                    {"steps", f->monodromy.steps},
                    {"lobatto_points", mo.points},
                    {"evaluations", f->monodromy.evaluations},
                    {"smallest_step_azimuth_rad", f->monodromy.smallest_step},
                    {"method", o.floquet_steps ? "Lobatto IIIA collocation (order 6), uniform steps, error estimate "
                                                 "against half the steps"
                                               : "Lobatto IIIA collocation (order 6), adaptive bisection, error "
                                                 "estimate from every step against its two halves"},
                    {"monodromy", matrix_json(f->monodromy.Phi)}};
  }

  if (!o.out.empty()) {
    try {
      if (ends_with(o.out, ".mat") || ends_with(o.out, ".csv")) write_export(o.out, j, h, f.get());
      else write_file_atomically(o.out, j.dump(2) + "\n");
    } catch (const std::exception& e) {
      throw CaseError(o.out, "--out", std::string("cannot write file: ") + e.what());
    }
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print("periodic model of {} at {} kt, climb {} ft/min, {} coordinates ({} derivatives)\n", P.name,
             option_speed_kt(o.flight), o.flight.climb_ft_min, linear::to_string(frame), o.derivatives);
  fmt::print("  trim converged: max |residual| {:.3e}, {} iterations\n", run.result.residual_norm,
             run.result.iterations);
  fmt::print("  fundamental period {:.6g} rad of azimuth = {:.6g} {} (w_f = {:.6g} rad/{})\n", period, period / omega,
             tu, omega * 2.0 * M_PI / period, tu);
  fmt::print("  {} states, {} inputs, {} outputs; {} harmonics from {} Gauss-Legendre azimuths\n", h.states.size(),
             h.inputs.size(), h.outputs.size(), o.harmonics, points);
  fmt::print("  {:>4} {:>12} {:>12} {:>12} {:>12}   (max |entry|; n > 0: cos / sin)\n", "n", "A", "B", "C", "D");
  auto mx = [](const Eigen::MatrixXd& m) {
    double v = 0.0;
    for (Eigen::Index k = 0; k < m.size(); ++k) v = std::max(v, std::abs(m.data()[k]));
    return v;
  };
  fmt::print("  {:>4} {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e}\n", 0, mx(h.mean.A), mx(h.mean.B), mx(h.mean.C),
             mx(h.mean.D));
  for (int n = 1; n <= h.harmonics(); ++n) {
    const auto& a = h.cosine[n - 1];
    const auto& b = h.sine[n - 1];
    fmt::print("  {:>3}c {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e}\n", n, mx(a.A), mx(a.B), mx(a.C), mx(a.D));
    fmt::print("  {:>3}s {:>12.4e} {:>12.4e} {:>12.4e} {:>12.4e}\n", n, mx(b.A), mx(b.B), mx(b.C), mx(b.D));
  }
  fmt::print("  reconstruction of A at psi = {:.4f} rad: relative error {:.3e}\n", psi_check, reconstruction_error);
  if (f) {
    fmt::print("  Floquet: {} {} steps of order-6 Lobatto IIIA collocation, {} evaluations of A, error estimate {:.2e}{}\n",
               f->monodromy.steps, o.floquet_steps ? "uniform" : "adaptive", f->monodromy.evaluations,
               f->monodromy.error_estimate,
               f->monodromy.converged ? "" : " (NOT below the tolerance)");
    fmt::print("  {:>13} {:>13} {:>11} {:>9} {:>11}  {:<14} {:>13} {:>13}  (1/{})\n", "Re eta", "Im eta", "frequency",
               "damping", "|mu|", "label", "Re A0", "Im A0", tu);
    for (const auto& e : f->exponents)
      fmt::print("  {:>13.6g} {:>13.6g} {:>11.5g} {:>9.4f} {:>11.4e}  {:<14} {:>13.6g} {:>13.6g}\n", e.exponent.real(),
                 e.exponent.imag(), e.frequency, e.damping, std::abs(e.multiplier), e.label,
                 e.constant_coefficient.real(), e.constant_coefficient.imag());
  }
  return 0;
}

}  // namespace

Runner register_periodic(CLI::App& app) {
  auto o = std::make_shared<PeriodicOptions>();
  CLI::App* cmd = app.add_subcommand(
      "periodic", "periodic linear model about a trim: harmonics of A, B, C, D (seed eq. 227-230), Floquet analysis");
  add_case_options(cmd, o->c);
  add_flight_options(cmd, o->flight, true);
  add_solver_options(cmd, o->solver);
  cmd->add_option("--frame", o->frame, "rotor coordinates: nonrotating (multiblade, default) or rotating")
      ->check(CLI::IsMember({"nonrotating", "rotating"}));
  cmd->add_option("--harmonics", o->harmonics, "harmonic order N of the decomposition (default 2)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--points", o->points,
                  "Gauss-Legendre azimuths M over the period (default: the case's linearization azimuth_points)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--harmonic-method", o->harmonic_method,
                  "galerkin (default: Gauss-weighted least-squares fit, exact for a trigonometric polynomial of "
                  "order N) or quadrature (the seed's eq. 227-229 with the Gauss rule literally)")
      ->check(CLI::IsMember({"galerkin", "quadrature"}));
  cmd->add_flag("--floquet", o->floquet, "Floquet analysis: monodromy matrix, multipliers and exponents");
  cmd->add_option("--floquet-steps", o->floquet_steps,
                  "uniform integration steps over one period (even; default 0: adaptive bisection to "
                  "--floquet-tolerance)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--floquet-tolerance", o->floquet_tolerance,
                  "error estimate of the monodromy matrix to reach with adaptive steps (default 1e-10)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--derivatives", o->derivatives, "ad (exact, default) or fd (central differences, the seed's)")
      ->check(CLI::IsMember({"ad", "fd"}));
  cmd->add_flag("--json", o->json, "write JSON");
  cmd->add_option("--out", o->out, "also write the result to FILE.json, FILE.mat or FILE.csv (atomically)");
  return [o] { return run(*o); };
}

}  // namespace rotorad::cli
