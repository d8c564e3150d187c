#include "analysis/sensitivity.h"

#include "core/case_error.h"
#include "linear/modes.h"

#include <Eigen/LU>

#include <array>
#include <chrono>
#include <cmath>

namespace rotorad::analysis {

SensitivityOf sensitivity_of_from_name(const std::string& name) {
  if (name == "trim") return SensitivityOf::kTrim;
  if (name == "linear") return SensitivityOf::kLinear;
  if (name == "eigenvalues") return SensitivityOf::kEigenvalues;
  throw OptionError("of", "unknown quantity \"" + name + "\"; expected trim, linear or eigenvalues");
}

const char* to_string(SensitivityOf of) {
  switch (of) {
    case SensitivityOf::kTrim: return "trim";
    case SensitivityOf::kLinear: return "linear";
    case SensitivityOf::kEigenvalues: return "eigenvalues";
  }
  return "trim";
}

std::vector<std::pair<std::string, double>> trim_outputs(const trim::TrimSummary& s) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& st : s.pilot_controls) out.emplace_back(st.name + "_percent", st.percent);
  out.emplace_back("roll_deg", s.attitude.roll_deg);
  out.emplace_back("pitch_deg", s.attitude.pitch_deg);
  out.emplace_back("yaw_deg", s.attitude.yaw_deg);
  out.emplace_back("angle_of_attack_deg", s.air_data.angle_of_attack_deg);
  out.emplace_back("sideslip_deg", s.air_data.sideslip_deg);
  out.emplace_back("main_rotor_thrust", s.power.main_rotor_thrust);
  out.emplace_back("main_rotor_power", s.power.main_rotor);
  out.emplace_back("tail_rotor_thrust", s.power.tail_rotor_thrust);
  out.emplace_back("tail_rotor_power", s.power.tail_rotor);
  out.emplace_back("total_power", s.power.total);
  out.emplace_back("thrust_coefficient", s.power.thrust_coefficient);
  if (s.inflow) {
    out.emplace_back("lambda_0", s.inflow->lambda_0);
    out.emplace_back("lambda_1s", s.inflow->lambda_1s);
    out.emplace_back("lambda_1c", s.inflow->lambda_1c);
  }
  return out;
}

namespace {

// The four points of the fourth-order Richardson scheme, as multiples of the step h.
constexpr std::array<double, 4> kOffsets{1.0, -1.0, 0.5, -0.5};

// (4 D(h/2) - D(h)) / 3 with D the central differences; f in kOffsets order.
template <class M>
M richardson(const std::array<M, 4>& f, double h) {
  const M d1 = (f[0] - f[1]) / (2.0 * h);
  const M d2 = (f[2] - f[3]) / h;
  return (4.0 * d2 - d1) / 3.0;
}

Eigen::VectorXd values_of(const std::vector<std::pair<std::string, double>>& named) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(named.size()));
  for (size_t i = 0; i < named.size(); ++i) v(static_cast<Eigen::Index>(i)) = named[i].second;
  return v;
}

bool same_signals(const std::vector<linear::Signal>& a, const std::vector<linear::Signal>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name) return false;
  return true;
}

// The step in p (relative, absolute where p = 0); OptionError for a bad step or parameter.
double parameter_step(const CaseParameter& p, double relative_step) {
  if (!(std::isfinite(relative_step) && relative_step > 0.0 && relative_step <= 0.1))
    throw OptionError("relative-step", "must be a finite number in (0, 0.1]");
  if (!std::isfinite(p.value) || !p.rebuild)
    throw OptionError("param", p.name + ": no finite value to differentiate about");
  return p.value != 0.0 ? relative_step * std::abs(p.value) : relative_step;
}

}  // namespace

ModelSensitivity model_sensitivity(const std::vector<CaseParameter>& parameters, const Eigen::VectorXd& X,
                                   const Representation& representation, double relative_step) {
  ModelSensitivity m;
  for (size_t k = 0; k < parameters.size(); ++k) {
    const CaseParameter& p = parameters[k];
    const double h = parameter_step(p, relative_step);
    m.parameters.push_back({p.name, p.value, h});
    std::array<Eigen::VectorXd, 4> E, Y;
    for (size_t s = 0; s < kOffsets.size(); ++s) {
      const RebuiltCase rc = p.rebuild(p.value + kOffsets[s] * h);
      const Layout& L = rc.model->layout();
      if (X.size() != L.size_x())
        throw OptionError("param", p.name + " changes the model's inputs X; it is not a continuous parameter");
      E[s].resize(L.size_e());
      Y[s].resize(L.size_y());
      evaluate<double>(*rc.model, representation, X, E[s], Y[s]);
    }
    if (k == 0) {
      m.dE_dp.resize(E[0].size(), static_cast<Eigen::Index>(parameters.size()));
      m.dY_dp.resize(Y[0].size(), static_cast<Eigen::Index>(parameters.size()));
    }
    m.dE_dp.col(static_cast<Eigen::Index>(k)) = richardson(E, h);
    m.dY_dp.col(static_cast<Eigen::Index>(k)) = richardson(Y, h);
  }
  return m;
}

SensitivityResult sensitivity(const Case& c, const Model& model, const std::vector<CaseParameter>& parameters,
                              const SensitivityOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (parameters.empty()) throw OptionError("param", "give at least one parameter");
  if (!(std::isfinite(o.relative_step) && o.relative_step > 0.0 && o.relative_step <= 0.1))
    throw OptionError("relative-step", "must be a finite number in (0, 0.1]");
  if (o.linearize.trim.objective != trim::TrimObjective::kNone)
    throw OptionError("objective",
                      "sensitivities differentiate the trim equations F(V, p) = 0; an optimised trim (an objective) "
                      "would need its optimality conditions: trim without --objective");
  if (o.linearize.closed_loop) throw OptionError("closed-loop", "sensitivities are of the open-loop model");
  for (size_t k = 0; k < parameters.size(); ++k) {
    parameter_step(parameters[k], o.relative_step);
    for (size_t j = 0; j < k; ++j)
      if (parameters[j].name == parameters[k].name) throw OptionError("param", parameters[k].name + " given twice");
  }

  SensitivityResult r;
  r.of = o.of;
  r.trim = trim(c, model, o.linearize.trim);
  require_converged(r.trim, c.source, "no sensitivities");
  const trim::HarmonicBalance& hb = *r.trim.balance;
  if (hb.unknowns() != hb.equations())
    throw OptionError("trim", "the trim has " + std::to_string(hb.unknowns()) + " unknowns and " +
                                  std::to_string(hb.equations()) +
                                  " equations; the implicit function theorem needs a square system");
  const Eigen::VectorXd& V = r.trim.result.V;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(hb.jacobian(V));
  if (!(lu.rcond() > 1e-14))
    throw OperationFailed("the trim Jacobian dF/dV is singular (reciprocal condition " + std::to_string(lu.rcond()) +
                          "): the trim is not locally unique, so it has no derivative; no sensitivities");

  const size_t np = parameters.size();
  const Eigen::Index nv = hb.unknowns();
  TrimSensitivity& ts = r.trim_sensitivity;
  ts.unknowns = hb.unknown_names();
  ts.values = V;
  ts.d_dp.resize(nv, static_cast<Eigen::Index>(np));
  const auto base_outputs = trim_outputs(r.trim.summary);
  for (const auto& [name, value] : base_outputs) ts.outputs.push_back(name);
  ts.output_values = values_of(base_outputs);
  ts.outputs_d_dp.resize(ts.output_values.size(), static_cast<Eigen::Index>(np));

  const bool want_linear = o.of != SensitivityOf::kTrim;
  LinearizeOptions lo = o.linearize;
  lo.bode.clear();
  if (want_linear) {
    r.linear = linearize_at(c, model, r.trim, lo);
    r.linear_sensitivity.emplace();
  }
  if (o.of == SensitivityOf::kEigenvalues) {
    EigenvalueSensitivity es;
    const linear::StateSpace& ss = r.linear->model;
    es.decomposition = linear::eigen_decomposition(ss.A);
    const Eigen::Index n = es.decomposition.eigenvalues.size();
    es.frequency.resize(n);
    es.damping.resize(n);
    const double reference_speed = c.helicopter.rotor.omega * c.helicopter.rotor.radius;
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::complex<double> l = es.decomposition.eigenvalues(i);
      es.frequency(i) = std::abs(l);
      es.damping(i) = es.frequency(i) > 0.0 ? -l.real() / es.frequency(i) : 0.0;
      bool strip = false;
      const int d = linear::dominant_state(es.decomposition.right.col(i), ss.states, es.frequency(i), reference_speed, &strip);
      std::string label = ss.states[static_cast<size_t>(d)].name;
      if (strip) label.resize(label.size() - 4);
      es.labels.push_back(label);
    }
    es.d_dp.resize(n, static_cast<Eigen::Index>(np));
    es.frequency_d_dp.resize(n, static_cast<Eigen::Index>(np));
    es.damping_d_dp.resize(n, static_cast<Eigen::Index>(np));
    r.eigenvalue_sensitivity = std::move(es);
  }

  for (size_t k = 0; k < np; ++k) {
    const CaseParameter& p = parameters[k];
    const Eigen::Index col = static_cast<Eigen::Index>(k);
    const double h = parameter_step(p, o.relative_step);
    r.parameters.push_back({p.name, p.value, h});

    // the model, the harmonic balance and the residual at the held trim, at each offset
    std::array<RebuiltCase, 4> cases;
    std::array<std::shared_ptr<trim::HarmonicBalance>, 4> balances;
    std::array<Eigen::VectorXd, 4> F;
    for (size_t s = 0; s < kOffsets.size(); ++s) {
      cases[s] = p.rebuild(p.value + kOffsets[s] * h);
      ++r.model_rebuilds;
      balances[s] = harmonic_balance(cases[s].c, *cases[s].model, o.linearize.trim);
      if (balances[s]->unknown_names() != hb.unknown_names() || balances[s]->equation_names() != hb.equation_names())
        throw OptionError("param", p.name + " changes the trim's unknowns or equations; it is not a continuous parameter");
      balances[s]->residual<double>(V, F[s]);
      if (!F[s].allFinite())
        throw OperationFailed(p.name + " = " + std::to_string(p.value + kOffsets[s] * h) +
                              ": the trim residual is not finite there; no sensitivities");
    }
    const Eigen::VectorXd dF = richardson(F, h);
    const Eigen::VectorXd dV = -lu.solve(dF);
    ts.d_dp.col(col) = dV;

    // everything computed from the trim, along its tangent (V* + s dV, p + s)
    std::array<Eigen::VectorXd, 4> outputs;
    std::array<linear::StateSpace, 4> models;
    for (size_t s = 0; s < kOffsets.size(); ++s) {
      trim::TrimResult moved = r.trim.result;
      moved.V = V + kOffsets[s] * h * dV;
      const auto named = trim_outputs(trim::summarize(*balances[s], moved, r.trim.tolerance));
      if (named.size() != base_outputs.size())
        throw OptionError("param", p.name + " changes the trim's reported outputs; it is not a continuous parameter");
      outputs[s] = values_of(named);
      if (want_linear) {
        TrimSolution at = r.trim;
        at.balance = balances[s];
        at.result = moved;
        at.status = TrimStatus::kConverged;  // the trim's first-order continuation, not a solve
        models[s] = linearize_at(cases[s].c, *cases[s].model, at, lo).model;
        const linear::StateSpace& m0 = r.linear->model;
        if (!same_signals(models[s].states, m0.states) || !same_signals(models[s].inputs, m0.inputs) ||
            !same_signals(models[s].outputs, m0.outputs))
          throw OptionError("param", p.name + " changes the linear model's states, inputs or outputs");
      }
    }
    ts.outputs_d_dp.col(col) = richardson(outputs, h);
    if (!want_linear) continue;
    const auto matrices = [&](Eigen::MatrixXd linear::StateSpace::*member) {
      std::array<Eigen::MatrixXd, 4> m;
      for (size_t s = 0; s < 4; ++s) m[s] = models[s].*member;
      return richardson(m, h);
    };
    LinearSensitivity& ls = *r.linear_sensitivity;
    ls.A.push_back(matrices(&linear::StateSpace::A));
    ls.B.push_back(matrices(&linear::StateSpace::B));
    ls.C.push_back(matrices(&linear::StateSpace::C));
    ls.D.push_back(matrices(&linear::StateSpace::D));
    if (r.eigenvalue_sensitivity) {
      EigenvalueSensitivity& es = *r.eigenvalue_sensitivity;
      es.d_dp.col(col) = linear::eigenvalue_derivatives(es.decomposition, ls.A.back());
      for (Eigen::Index i = 0; i < es.d_dp.rows(); ++i) {
        const std::complex<double> l = es.decomposition.eigenvalues(i), dl = es.d_dp(i, col);
        es.frequency_d_dp(i, col) = linear::frequency_derivative(l, dl);
        es.damping_d_dp(i, col) = linear::damping_derivative(l, dl);
      }
    }
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace rotorad::analysis
