// rotorad periodic: the periodic linear model about a trim. Trims first (exit 1 with the trim's
// message when it does not converge: never a model about a non-trim), then decomposes A(psi), B,
// C, D over the fundamental period into harmonics by Gauss-Legendre quadrature (seed eq.
// 227-230) and, with --floquet, integrates the monodromy matrix from the exact A(psi) and reports
// the multipliers and characteristic exponents beside the constant-coefficient eigenvalues
// (periodic/harmonics.h, periodic/floquet.h, docs/periodic.md).
#include "analysis/periodic.h"
#include "core/units.h"
#include "cli/commands.h"
#include "cli/trim_options.h"
#include "io/atomic_file.h"
#include "io/model_from_case.h"
#include "io/periodic_json.h"
#include "io/trim_json.h"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

namespace rotorad::cli {

namespace {

using nlohmann::json;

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

int run(const PeriodicOptions& o) {
  const Case c = load_case(o.c.name_or_path, o.c.overrides);
  const Model model = build_model(c);
  const auto& P = c.helicopter;
  const std::string& out = o.out;
  if (!out.empty()) (void)result_extension(out, {".json", ".mat", ".csv"});  // before the work
  analysis::PeriodicOptions po;
  po.trim = trim_options(o.flight, o.solver);
  po.frame = from_name<linear::Frame>(o.frame);
  po.harmonics = o.harmonics;
  po.points = o.points;
  po.method = from_name<periodic::HarmonicMethod>(o.harmonic_method);
  po.derivatives = from_name<linear::Derivatives>(o.derivatives);
  po.floquet = o.floquet;
  po.floquet_steps = o.floquet_steps;
  po.floquet_tolerance = o.floquet_tolerance;
  std::optional<analysis::PeriodicModel> pm;
  try {
    pm = analysis::periodic_model(c, model, po);
  } catch (const analysis::TrimNotConverged& e) {
    // the trim's own report, so that the user sees which equations failed
    const json report = trim_json(*e.trim);
    const std::vector<std::string>& unsatisfied = e.trim->summary.unsatisfied_equations;
    fmt::print(stderr, "rotorad: error: the trim did not converge, no periodic model: {}{}{}\n",
               e.trim->summary.message,
               unsatisfied.empty() ? "" : "; unsatisfied equations: ", fmt::join(unsatisfied, " "));
    if (o.json) {
      json j;
      j["case"] = P.name;
      j["flight"] = flight_json(e.trim->flight);
      j["converged"] = false;
      j["message"] = e.trim->summary.message;
      j["trim"] = report;
      std::cout << j.dump(2) << "\n";
    }
    return 1;
  }
  const analysis::PeriodicModel& m = *pm;
  const periodic::HarmonicModel& h = m.harmonics;
  const analysis::TrimSolution& run = m.trim;
  const double omega = m.rotor_speed, period = m.period_azimuth, psi_check = m.check_azimuth;
  const double reconstruction_error = m.reconstruction_error;
  const std::string& tu = m.time_unit;
  const periodic::FloquetAnalysis* f = m.floquet ? &*m.floquet : nullptr;
  const int points = m.points;
  const linear::Frame frame = po.frame;
  if (!out.empty()) write_periodic_output(out, m);
  if (o.json) {
    std::cout << periodic_json(m).dump(2) << "\n";
    return 0;
  }
  fmt::print("periodic model of {} at {} kt, climb {} ft/min, {} coordinates ({} derivatives)\n", P.name,
             option_speed_kt(o.flight), o.flight.climb_ft_min, rotorad::to_string(frame), o.derivatives);
  fmt::print("  trim converged: max |residual| {:.3e}, {} iterations\n", run.result.residual_norm,
             run.result.iterations);
  fmt::print("  fundamental period {:.6g} rad of azimuth = {:.6g} {} (w_f = {:.6g} rad/{})\n", period, period / omega,
             tu, omega * 2.0 * units::kPi / period, tu);
  fmt::print("  {} states, {} inputs, {} outputs; {} harmonics from {} Gauss-Legendre azimuths\n", h.states.size(),
             h.inputs.size(), h.outputs.size(), o.harmonics, points);
  fmt::print("  {:>4} {:>12} {:>12} {:>12} {:>12}   (max |entry|; n > 0: cos / sin)\n", "n", "A", "B", "C", "D");
  auto mx = [](const Eigen::MatrixXd& matrix) {
    double v = 0.0;
    for (Eigen::Index k = 0; k < matrix.size(); ++k) v = std::max(v, std::abs(matrix.data()[k]));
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
    fmt::print(
        "  Floquet: {} {} steps of order-6 Lobatto IIIA collocation, {} evaluations of A, error estimate {:.2e}{}\n",
        f->monodromy.steps, o.floquet_steps ? "uniform" : "adaptive", f->monodromy.evaluations,
        f->monodromy.error_estimate, f->monodromy.converged ? "" : " (NOT below the tolerance)");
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
      ->check(CLI::IsMember(accepted_names<linear::Frame>()));
  cmd->add_option("--harmonics", o->harmonics, "harmonic order N of the decomposition (default 2)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--points", o->points,
                  "Gauss-Legendre azimuths M over the period (default: the case's linearization azimuth_points)")
      ->check(positive_number());
  cmd->add_option("--harmonic-method", o->harmonic_method,
                  "galerkin (default: Gauss-weighted least-squares fit, exact for a trigonometric polynomial of "
                  "order N) or quadrature (the seed's eq. 227-229 with the Gauss rule literally)")
      ->check(CLI::IsMember(accepted_names<periodic::HarmonicMethod>()));
  cmd->add_flag("--floquet", o->floquet, "Floquet analysis: monodromy matrix, multipliers and exponents");
  cmd->add_option("--floquet-steps", o->floquet_steps,
                  "uniform integration steps over one period (even; default 0: adaptive bisection to "
                  "--floquet-tolerance)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--floquet-tolerance", o->floquet_tolerance,
                  "error estimate of the monodromy matrix to reach with adaptive steps (default 1e-10)")
      ->check(positive_number());
  cmd->add_option("--derivatives", o->derivatives, "ad (exact, default) or fd (central differences, the seed's)")
      ->check(CLI::IsMember(accepted_names<linear::Derivatives>()));
  cmd->add_flag("--json", o->json, "write JSON");
  cmd->add_option("--out", o->out, "also write the result to FILE.json, FILE.mat or FILE.csv (atomically)");
  return [o] { return run(*o); };
}

}  // namespace rotorad::cli
