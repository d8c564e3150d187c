// rotorad sensitivity: derivatives of the trim, of the linear model about it and of its
// eigenvalues with respect to case parameters (analysis/sensitivity.h), with a table that ranks,
// for each mode, the parameters that move its damping most (normalised as d lambda / d ln p).
#include "analysis/sensitivity.h"
#include "cli/commands.h"
#include "cli/linear_model_options.h"
#include "cli/trim_options.h"
#include "io/case_parameter.h"
#include "io/model_from_case.h"
#include "io/sensitivity_output.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <numeric>
#include <optional>

namespace rotorad::cli {

namespace {

struct SensitivityCliOptions {
  CaseOptions c;
  FlightOptions flight;
  SolverOptions solver;
  std::vector<std::string> parameters;
  std::string of = "eigenvalues";
  LinearModelOptions linear;
  double relative_step = 1e-3;
  int top = 5;
  bool json = false;
  std::string out;
};

void print_trim(const analysis::SensitivityResult& r) {
  const auto& ts = r.trim_sensitivity;
  fmt::print("trim sensitivities, p dq/dp (the change of q per unit relative change of p):\n");
  fmt::print("  {:<22} {:>14}", "quantity", "value");
  for (const auto& p : r.parameters)
    fmt::print(" {:>14.14}", p.name.size() > 14 ? p.name.substr(p.name.size() - 14) : p.name);
  fmt::print("\n");
  const auto rows = [&](const std::vector<std::string>& names, const Eigen::VectorXd& v, const Eigen::MatrixXd& d) {
    for (size_t i = 0; i < names.size(); ++i) {
      fmt::print("  {:<22} {:>14.6g}", names[i], v(static_cast<Eigen::Index>(i)));
      for (size_t k = 0; k < r.parameters.size(); ++k)
        fmt::print(" {:>14.5g}", r.parameters[k].value * d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)));
      fmt::print("\n");
    }
  };
  rows(ts.outputs, ts.output_values, ts.outputs_d_dp);
  fmt::print("  trim unknowns (angles in rad, as the harmonic balance solves them):\n");
  rows(ts.unknowns, ts.values, ts.d_dp);
}

void print_eigenvalues(const analysis::SensitivityResult& r, int top) {
  const auto& es = *r.eigenvalue_sensitivity;
  const auto& d = es.decomposition;
  fmt::print(
      "eigenvalue sensitivities, ranked by |p d Re(lambda)/dp| (p d lambda/dp: the change per unit relative change of "
      "p):\n");
  for (Eigen::Index i = 0; i < d.eigenvalues.size(); ++i) {
    const std::complex<double> l = d.eigenvalues(i);
    if (l.imag() < 0.0) continue;  // one line per complex pair
    fmt::print("  {:<16} {:>11.5g} {:+.5g}j  frequency {:.5g}, damping ratio {:.4f}\n",
               es.labels[static_cast<size_t>(i)], l.real(), l.imag(), es.frequency(i), es.damping(i));
    if (!d.simple[static_cast<size_t>(i)] && !d.semisimple[static_cast<size_t>(i)]) {
      fmt::print("      no derivative: {}\n", d.reason[static_cast<size_t>(i)]);
      continue;
    }
    if (d.semisimple[static_cast<size_t>(i)]) fmt::print("      {}\n", d.reason[static_cast<size_t>(i)]);
    std::vector<size_t> order(r.parameters.size());
    std::iota(order.begin(), order.end(), 0);
    const auto weight = [&](size_t k) {
      return std::abs(r.parameters[k].value * es.d_dp(i, static_cast<Eigen::Index>(k)).real());
    };
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return weight(a) > weight(b); });
    for (size_t n = 0; n < order.size() && n < static_cast<size_t>(top); ++n) {
      const size_t k = order[n];
      const double p = r.parameters[k].value;
      const std::complex<double> dl = es.d_dp(i, static_cast<Eigen::Index>(k));
      const double dz = es.damping_d_dp(i, static_cast<Eigen::Index>(k));
      if (p != 0.0)
        fmt::print("      {:<36} p dlambda/dp {:>11.4g} {:+.4g}j   p dzeta/dp {:>10.4g}\n", r.parameters[k].name,
                   p * dl.real(), p * dl.imag(), p * dz);
      else  // nothing to normalise by: the derivative itself, per unit of the parameter
        fmt::print("      {:<36}   dlambda/dp {:>11.4g} {:+.4g}j     dzeta/dp {:>10.4g}  (p = 0)\n",
                   r.parameters[k].name, dl.real(), dl.imag(), dz);
    }
  }
}

// For each parameter the equations and outputs its partial derivative moves most (|p dq/dp|).
void print_model(const analysis::SensitivityResult& r, int top) {
  const auto& mp = *r.model_partials;
  fmt::print(
      "model partial derivatives at the trim state (blade-1 azimuth {} deg; rotating rotor DOF, X held), "
      "p dq/dp; all of them with --out or --json:\n",
      mp.azimuth_deg);
  const auto largest = [&](const std::vector<std::string>& names, const Eigen::MatrixXd& d, size_t k,
                           const char* what) {
    std::vector<size_t> order(names.size());
    std::iota(order.begin(), order.end(), 0);
    const double p = r.parameters[k].value != 0.0 ? r.parameters[k].value : 1.0;
    const auto w = [&](size_t i) {
      return std::abs(p * d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)));
    };
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return w(a) > w(b); });
    for (size_t n = 0; n < order.size() && n < static_cast<size_t>(top); ++n)
      fmt::print("      {:<8} {:<32} {:>14.6g}\n", what, names[order[n]],
                 p * d(static_cast<Eigen::Index>(order[n]), static_cast<Eigen::Index>(k)));
  };
  for (size_t k = 0; k < r.parameters.size(); ++k) {
    fmt::print("  {}{}\n", r.parameters[k].name, r.parameters[k].value == 0.0 ? " (p = 0: dq/dp itself)" : "");
    largest(mp.equations, mp.dE_dp, k, "equation");
    largest(mp.outputs, mp.dY_dp, k, "output");
  }
}

int run(const SensitivityCliOptions& o) {
  const Case c = load_case(o.c.name_or_path, o.c.overrides);
  const auto model = std::make_shared<const Model>(build_model(c));
  std::vector<analysis::CaseParameter> parameters;
  for (const auto& name : o.parameters)
    parameters.push_back(case_parameter(o.c.name_or_path, o.c.overrides, name, model));
  analysis::SensitivityOptions so;
  so.of = from_name<analysis::SensitivityOf>(o.of);
  so.relative_step = o.relative_step;
  so.linearize.trim = trim_options(o.flight, o.solver);
  apply_linear_model_options(o.linear, so.linearize);
  const analysis::SensitivityResult r = analysis::sensitivity(c, *model, parameters, so);
  if (!o.out.empty()) write_sensitivity_output(o.out, r);
  if (o.json) {
    std::cout << sensitivity_json(r).dump(2) << "\n";
    return 0;
  }
  fmt::print("sensitivities of {} at {} kt ({}): {} parameters, {} model rebuilds, {:.3f} s\n", c.helicopter.name,
             option_speed_kt(o.flight), o.of, r.parameters.size(), r.model_rebuilds, r.wall_seconds);
  for (const auto& p : r.parameters)
    fmt::print("  {} = {:.10g} (step {:.3g}{}{}{})\n", p.name, p.value, p.step,
               p.scheme == "central" ? "" : ", " + p.scheme + " differences: the case refuses values on the other side",
               p.partials == "ad" ? "; exact partials by AD" : "",
               p.linear != "ad"                                ? ""
               : r.of == analysis::SensitivityOf::kEigenvalues ? "; exact eigenvalue derivatives by second-order AD"
                                                               : "; exact linear-model tangent by second-order AD");
  if (r.eigenvalue_sensitivity)
    print_eigenvalues(r, o.top);
  else if (r.model_partials)
    print_model(r, o.top);
  else if (r.linear_sensitivity)
    fmt::print("linear-model derivatives dA/dp, dB/dp, dC/dp, dD/dp of {} states: write them with --out or --json\n",
               r.linear->model.states.size());
  print_trim(r);
  return 0;
}

}  // namespace

Runner register_sensitivity(CLI::App& app) {
  auto o = std::make_shared<SensitivityCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sensitivity", "derivatives of the trim, the linear model and its eigenvalues with respect to case parameters");
  add_case_options(cmd, o->c);
  add_flight_options(cmd, o->flight, true);
  add_solver_options(cmd, o->solver);
  cmd->add_option("--param", o->parameters,
                  "a numeric case key as --set names it (rotor.blade.mass, tail.surfaces[0].area, ...), repeatable")
      ->required();
  cmd->add_option("--of", o->of,
                  "trim, linear, eigenvalues (default) or model (dE/dp, dY/dp at the trim state, at --azimuth or 0 "
                  "deg); each includes the trim's")
      ->check(CLI::IsMember(accepted_names<analysis::SensitivityOf>()));
  add_linear_model_options(cmd, o->linear);
  cmd->add_option("--relative-step", o->relative_step,
                  "step in each parameter relative to its value (absolute where it is 0), default 1e-3")
      ->check(positive_number());
  cmd->add_option("--top", o->top, "parameters listed per mode (model: equations and outputs per parameter), default 5")
      ->check(CLI::Range(1, 1000));
  cmd->add_flag("--json", o->json, "write JSON");
  cmd->add_option("--out", o->out, "also write the results to FILE.json, FILE.mat (MATLAB/Octave) or FILE.csv");
  return [o] { return run(*o); };
}

}  // namespace rotorad::cli
