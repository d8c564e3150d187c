#include "analysis/sensitivity.h"

#include "core/units.h"
#include "core/case_error.h"
#include "core/layout.h"
#include "ad/second_order.h"
#include "linear/modes.h"

#include <Eigen/LU>

#include <array>
#include <algorithm>
#include <chrono>
#include <cmath>

namespace rotorad::analysis {

namespace {

// A difference stencil in units of the step h: f'(0) ~ sum_i weight_i f(offset_i h) / h.
struct Stencil {
  const char* name;
  std::vector<double> offsets, weights;
};
// Central differences at h and h/2 combined by Richardson extrapolation, (4 D(h/2) - D(h)) / 3:
// error O(h^4). The lower side comes first, so that a parameter at a lower bound (a stiffness or
// a damping of 0, the common case) fails before anything is rebuilt in vain.
const Stencil kCentral{"central", {-1.0, 1.0, -0.5, 0.5}, {1.0 / 6.0, -1.0 / 6.0, -4.0 / 3.0, 4.0 / 3.0}};
// One-sided, for a parameter at a bound of its range (a damping of 0, ...): the cubic through
// f(0), f(h/2), f(h), f(3h/2), error O(h^3); the offset 0 is the nominal point itself.
const Stencil kForward{"forward", {0.0, 0.5, 1.0, 1.5}, {-11.0 / 3.0, 6.0, -3.0, 2.0 / 3.0}};
const Stencil kBackward{"backward", {0.0, -0.5, -1.0, -1.5}, {11.0 / 3.0, -6.0, 3.0, -2.0 / 3.0}};

template <class M>
M apply(const Stencil& st, const std::vector<M>& f, double h) {
  M d = st.weights[0] * f[0];
  for (size_t i = 1; i < f.size(); ++i) d += st.weights[i] * f[i];
  return d / h;
}

// The case at p + offset h for every offset of the central stencil, or, where the case refuses a
// value on one side (CaseError: the parameter is at a bound), of the one-sided stencil of the
// other side. The nominal point (offset 0) is not rebuilt: its entry stays empty.
struct Rebuilt {
  const Stencil* stencil = &kCentral;
  std::vector<RebuiltCase> cases;
};
Rebuilt rebuild_around(const CaseParameter& p, double h, int& rebuilds) {
  Rebuilt r;
  const auto build = [&](const Stencil& st) {
    r.stencil = &st;
    r.cases.assign(st.offsets.size(), RebuiltCase{});
    for (size_t i = 0; i < st.offsets.size(); ++i) {
      if (st.offsets[i] == 0.0) continue;
      r.cases[i] = p.rebuild(p.value + st.offsets[i] * h);
      ++rebuilds;
    }
  };
  try {
    build(kCentral);
    return r;
  } catch (const CaseError&) {
    // which side is refused: try each one-sided stencil; if both are refused, the first error stands
    for (const Stencil* st : {&kForward, &kBackward}) {
      try {
        build(*st);
        return r;
      } catch (const CaseError&) {
      }
    }
    throw;
  }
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
    throw OptionError("relative_step", "must be a finite number in (0, 0.1]");
  if (!std::isfinite(p.value) || !p.rebuild)
    throw OptionError("param", p.name + ": no finite value to differentiate about");
  return p.value != 0.0 ? relative_step * std::abs(p.value) : relative_step;
}

// The parameters whose partials the model gives exactly (ad/parameter_seeding.h): their indices
// in `parameters` and their coefficients, in the same order (one seed direction each).
struct SeededParameters {
  std::vector<size_t> index;
  std::vector<ad::ModelCoefficient> coefficients;
  int direction_of(size_t k) const {
    const auto it = std::find(index.begin(), index.end(), k);
    return it == index.end() ? -1 : static_cast<int>(it - index.begin());
  }
};
SeededParameters seeded_parameters(const Model& model, const std::vector<CaseParameter>& parameters) {
  SeededParameters s;
  for (size_t k = 0; k < parameters.size(); ++k) {
    const auto& c = parameters[k].coefficient;
    if (!c || !ad::can_seed(model, *c)) continue;
    if (std::find(s.coefficients.begin(), s.coefficients.end(), *c) != s.coefficients.end()) continue;
    s.index.push_back(k);
    s.coefficients.push_back(*c);
  }
  return s;
}

}  // namespace

ModelSensitivity model_sensitivity(const Model& base, const std::vector<CaseParameter>& parameters,
                                   const Eigen::VectorXd& X, const Representation& representation,
                                   double relative_step) {
  ModelSensitivity m;
  const SeededParameters seeded = seeded_parameters(base, parameters);
  Eigen::MatrixXd dE_ad, dY_ad;
  if (!seeded.index.empty()) {
    if (X.size() != base.layout().size_x()) throw OptionError("param", "X does not fit the model's inputs");
    ad::coefficient_partials(base, representation, X, seeded.coefficients, dE_ad, dY_ad);
    m.dE_dp.resize(dE_ad.rows(), static_cast<Eigen::Index>(parameters.size()));
    m.dY_dp.resize(dY_ad.rows(), static_cast<Eigen::Index>(parameters.size()));
  }
  for (size_t k = 0; k < parameters.size(); ++k) {
    const CaseParameter& p = parameters[k];
    const double h = parameter_step(p, relative_step);
    if (const int d = seeded.direction_of(k); d >= 0) {  // exact, no rebuilt model needed
      m.parameters.push_back({p.name, p.value, h, "central", "ad"});
      m.dE_dp.col(static_cast<Eigen::Index>(k)) = dE_ad.col(d);
      m.dY_dp.col(static_cast<Eigen::Index>(k)) = dY_ad.col(d);
      continue;
    }
    int rebuilds = 0;
    const Rebuilt rb = rebuild_around(p, h, rebuilds);
    m.parameters.push_back({p.name, p.value, h, rb.stencil->name});
    const size_t n = rb.cases.size();
    std::vector<Eigen::VectorXd> E(n), Y(n);
    for (size_t s = 0; s < n; ++s) {
      const Model& model = rb.stencil->offsets[s] == 0.0 ? base : *rb.cases[s].model;
      const Layout& L = model.layout();
      if (X.size() != L.size_x())
        throw OptionError("param", p.name + " changes the model's inputs X; it is not a continuous parameter");
      E[s].resize(L.size_e());
      Y[s].resize(L.size_y());
      evaluate<double>(model, representation, X, E[s], Y[s]);
    }
    if (m.dE_dp.size() == 0) {
      m.dE_dp.resize(E[0].size(), static_cast<Eigen::Index>(parameters.size()));
      m.dY_dp.resize(Y[0].size(), static_cast<Eigen::Index>(parameters.size()));
    }
    m.dE_dp.col(static_cast<Eigen::Index>(k)) = apply(*rb.stencil, E, h);
    m.dY_dp.col(static_cast<Eigen::Index>(k)) = apply(*rb.stencil, Y, h);
  }
  return m;
}

namespace {

// Parameter col's eigenvalue derivatives, and of their frequencies and damping ratios.
void add_eigenvalue_derivatives(SensitivityResult& r, Eigen::Index col, const Eigen::VectorXcd& dlambda) {
  EigenvalueSensitivity& es = *r.eigenvalue_sensitivity;
  es.d_dp.col(col) = dlambda;
  for (Eigen::Index i = 0; i < es.d_dp.rows(); ++i) {
    const std::complex<double> l = es.decomposition.eigenvalues(i), dl = es.d_dp(i, col);
    es.frequency_d_dp(i, col) = linear::frequency_derivative(l, dl);
    es.damping_d_dp(i, col) = linear::damping_derivative(l, dl);
  }
}

// Parameter col's linear-model derivatives (kLinear), or its eigenvalues' from dA/dp (kEigenvalues).
void add_linear_derivatives(SensitivityResult& r, Eigen::Index col, const linear::StateSpaceTangent& d) {
  if (r.linear_sensitivity) {
    LinearSensitivity& ls = *r.linear_sensitivity;
    ls.A.push_back(d.A);
    ls.B.push_back(d.B);
    ls.C.push_back(d.C);
    ls.D.push_back(d.D);
  }
  if (r.eigenvalue_sensitivity)
    add_eigenvalue_derivatives(r, col, linear::eigenvalue_derivatives(r.eigenvalue_sensitivity->decomposition, d.A));
}

}  // namespace

SensitivityResult sensitivity(const Case& c, const Model& model, const std::vector<CaseParameter>& parameters,
                              const SensitivityOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (parameters.empty()) throw OptionError("param", "give at least one parameter");
  if (!(std::isfinite(o.relative_step) && o.relative_step > 0.0 && o.relative_step <= 0.1))
    throw OptionError("relative_step", "must be a finite number in (0, 0.1]");
  if (o.linearize.trim.objective != trim::TrimObjective::kNone)
    throw OptionError("objective",
                      "sensitivities differentiate the trim equations F(V, p) = 0; an optimised trim (an objective) "
                      "would need its optimality conditions: trim without an objective");
  if (o.linearize.closed_loop) throw OptionError("closed_loop", "sensitivities are of the open-loop model");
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
  const auto base_outputs = trim::reported_outputs(hb, V);
  for (const auto& [name, value] : base_outputs) ts.outputs.push_back(name);
  ts.output_values = values_of(base_outputs);
  ts.outputs_d_dp.resize(ts.output_values.size(), static_cast<Eigen::Index>(np));

  // the exact partials of the residual (and of E, Y for kModel) in the parameters the model
  // carries as AD inputs, from one evaluation of a seeded copy at the held trim, and the reported
  // outputs' total derivatives along the trim's tangent (V* + s dV*/dp, p + s), exactly, from one
  // revolution of the same copy
  const SeededParameters seeded = seeded_parameters(model, parameters);
  const Eigen::Index n_seeded = static_cast<Eigen::Index>(seeded.index.size());
  Eigen::MatrixXd dF_ad(hb.equations(), n_seeded), dV_ad(nv, n_seeded), outputs_ad(ts.output_values.size(), n_seeded);
  for (Eigen::Index first = 0; first < n_seeded; first += ad::kSeedDirections) {  // passes of kSeedDirections
    const Eigen::Index count = std::min<Eigen::Index>(ad::kSeedDirections, n_seeded - first);
    const Model seeded_model =
        ad::seeded_copy(model, std::vector<ad::ModelCoefficient>(seeded.coefficients.begin() + first,
                                                                 seeded.coefficients.begin() + first + count));
    const auto seeded_balance = harmonic_balance(c, seeded_model, o.linearize.trim);
    VectorX<ad::SeedScalar> F_ad;
    seeded_balance->residual<ad::SeedScalar>(ad::to_seed_scalar(V), F_ad);
    dF_ad.middleCols(first, count) = ad::seed_derivatives(F_ad, static_cast<int>(count));
    if (!dF_ad.middleCols(first, count).allFinite())
      throw OperationFailed("the trim residual's parameter partials are not finite; no sensitivities");
    dV_ad.middleCols(first, count) = -lu.solve(dF_ad.middleCols(first, count));  // dV*/dp, exactly
    std::vector<std::string> names;
    outputs_ad.middleCols(first, count) =
        trim::reported_output_tangents(*seeded_balance, V, dV_ad.middleCols(first, count), &names);
    if (names != ts.outputs) throw std::logic_error("sensitivity: the output tangents are not the reported outputs");
  }

  const bool want_linear = o.of == SensitivityOf::kLinear || o.of == SensitivityOf::kEigenvalues;
  if (o.of == SensitivityOf::kModel) {
    ModelPartials mp;
    mp.azimuth_deg = o.linearize.azimuth_deg.value_or(0.0);
    if (!std::isfinite(mp.azimuth_deg)) throw OptionError("azimuth", "must be finite");
    mp.X = hb.state_at(V, units::deg_to_rad(mp.azimuth_deg));
    const Layout& L = model.layout();
    mp.E.resize(L.size_e());
    mp.Y.resize(L.size_y());
    evaluate<double>(model, trim::HarmonicBalance::representation(), mp.X, mp.E, mp.Y);
    const auto names = layout_names(L, false, true, false);
    mp.inputs = names.x;
    mp.equations = names.e;
    mp.outputs = names.y;
    mp.dE_dp.resize(L.size_e(), static_cast<Eigen::Index>(np));
    mp.dY_dp.resize(L.size_y(), static_cast<Eigen::Index>(np));
    r.model_partials = std::move(mp);
  }
  // the model's exact partials at the held state, all seeded parameters in one set of passes
  Eigen::MatrixXd dE_ad, dY_ad;
  if (r.model_partials && !seeded.index.empty())
    ad::coefficient_partials(model, trim::HarmonicBalance::representation(), r.model_partials->X, seeded.coefficients,
                             dE_ad, dY_ad);
  LinearizeOptions lo = o.linearize;
  lo.bode.clear();
  if (want_linear) r.linear = linearize_at(c, model, r.trim, lo);
  if (o.of == SensitivityOf::kLinear) r.linear_sensitivity.emplace();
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
      const int d =
          linear::dominant_state(es.decomposition.right.col(i), ss.states, es.frequency(i), reference_speed, &strip);
      std::string label = ss.states[static_cast<size_t>(d)].name;
      if (strip) label.resize(label.size() - 4);
      es.labels.push_back(label);
    }
    es.d_dp.resize(n, static_cast<Eigen::Index>(np));
    es.frequency_d_dp.resize(n, static_cast<Eigen::Index>(np));
    es.damping_d_dp.resize(n, static_cast<Eigen::Index>(np));
    r.eigenvalue_sensitivity = std::move(es);
  }

  // The exact tangents for the seeded parameters by second-order AD (ad/second_order.h): tangent
  // j of a pass moves V by dV*/dp_j and coefficient j of a seeded copy by 1, kTangentDirections
  // parameters per pass, no rebuilt model. kLinear: the linear models' dA/dp, ..., dD/dp, here.
  // kEigenvalues: the eigenvalues' derivatives only, as bilinear forms w dA v (EigenvalueForms:
  // a few second-order evaluations per azimuth and pass), after the loop below, whose differenced
  // parameters add their trim tangents to the same passes and difference the forms' first-order
  // functional at their rebuilt cases (one pass of the forms' directions, not a linear model).
  const auto seeded_passes = [&](std::vector<Model>& evaluated, const Eigen::MatrixXd& dV_all,
                                 Eigen::Index n_coefficients) {
    std::vector<linear::TrimTangentPass> passes;
    evaluated.reserve(static_cast<size_t>((dV_all.cols() + kTangentDirections - 1) / kTangentDirections));
    for (Eigen::Index first = 0; first < dV_all.cols(); first += kTangentDirections) {
      const Eigen::Index count = std::min<Eigen::Index>(kTangentDirections, dV_all.cols() - first);
      // the pass's seeded coefficients (tangents past them move the state only)
      const Eigen::Index seeded_here = std::clamp<Eigen::Index>(n_coefficients - first, 0, count);
      const Model* m = &model;
      if (seeded_here > 0) {
        evaluated.push_back(ad::seeded_copy(
            model, std::vector<ad::ModelCoefficient>(seeded.coefficients.begin() + first,
                                                     seeded.coefficients.begin() + first + seeded_here)));
        m = &evaluated.back();
      }
      passes.push_back({m, dV_all.middleCols(first, count)});
    }
    return passes;
  };
  std::vector<std::optional<linear::StateSpaceTangent>> exact_linear(np);
  if (o.of == SensitivityOf::kLinear && ad::has_second_order() && !seeded.index.empty()) {
    std::vector<Model> evaluated;  // (the passes refer to them)
    const auto passes = seeded_passes(evaluated, dV_ad, n_seeded);
    for (size_t p = 0; p < passes.size(); ++p) {
      std::vector<linear::StateSpaceTangent> tangents;
      linearize_at_with_tangents(c, model, r.trim, lo, *passes[p].evaluated, passes[p].dV, tangents);
      for (size_t j = 0; j < tangents.size(); ++j)
        exact_linear[seeded.index[p * kTangentDirections + j]] = std::move(tangents[j]);
    }
  }
  std::optional<EigenvalueForms> eigenvalue_forms;
  if (o.of == SensitivityOf::kEigenvalues && ad::has_second_order())
    eigenvalue_forms.emplace(c, model, r.trim, lo, r.eigenvalue_sensitivity->decomposition);
  std::optional<Eigen::VectorXcd> base_functional;  // (the one-sided stencils' nominal point)
  // differenced parameters on the forms: their trim tangents and the partials at the held trim
  std::vector<size_t> differenced;
  std::vector<Eigen::VectorXd> differenced_dV;
  std::vector<Eigen::VectorXcd> differenced_partials;

  for (size_t k = 0; k < np; ++k) {
    const CaseParameter& p = parameters[k];
    const Eigen::Index col = static_cast<Eigen::Index>(k);
    const double h = parameter_step(p, o.relative_step);
    const int direction = seeded.direction_of(k);
    const bool linear_exact = exact_linear[k].has_value() || (eigenvalue_forms && direction >= 0);
    if (direction >= 0 && (linear_exact || !want_linear)) {  // all exact: nothing to difference
      r.parameters.push_back({p.name, p.value, h, kCentral.name, "ad", linear_exact ? "ad" : ""});
      ts.d_dp.col(col) = dV_ad.col(direction);
      ts.outputs_d_dp.col(col) = outputs_ad.col(direction);
      if (r.model_partials) {
        r.model_partials->dE_dp.col(col) = dE_ad.col(direction);
        r.model_partials->dY_dp.col(col) = dY_ad.col(direction);
      }
      if (exact_linear[k]) add_linear_derivatives(r, col, *exact_linear[k]);  // (the forms' after the loop)
      continue;
    }
    // the model at the stencil's points: a seeded coefficient's copies of the model itself (no
    // case rebuilt, no bound: the central stencil), otherwise the rebuilt cases
    Rebuilt rb;
    if (direction >= 0) {
      rb.cases.assign(kCentral.offsets.size(), RebuiltCase{});
      for (size_t i = 0; i < kCentral.offsets.size(); ++i)
        rb.cases[i] = {
            c, std::make_shared<const Model>(ad::coefficient_copy(
                   model, seeded.coefficients[static_cast<size_t>(direction)], p.value + kCentral.offsets[i] * h))};
    } else {
      rb = rebuild_around(p, h, r.model_rebuilds);
    }
    const Stencil& st = *rb.stencil;
    r.parameters.push_back({p.name, p.value, h, st.name, direction >= 0 ? "ad" : "difference",
                            linear_exact  ? "ad"
                            : want_linear ? "difference"
                                          : ""});
    const size_t n = st.offsets.size();

    // the harmonic balance and the residual at the held trim, at each offset (0: the nominal one)
    std::vector<std::shared_ptr<const trim::HarmonicBalance>> balances(n);
    std::vector<Eigen::VectorXd> F(n);
    for (size_t s = 0; s < n; ++s) {
      if (st.offsets[s] == 0.0) {
        balances[s] = r.trim.balance;
      } else {
        auto b = harmonic_balance(rb.cases[s].c, *rb.cases[s].model, o.linearize.trim);
        if (b->unknown_names() != hb.unknown_names() || b->equation_names() != hb.equation_names())
          throw OptionError("param",
                            p.name + " changes the trim's unknowns or equations; it is not a continuous parameter");
        balances[s] = std::move(b);
      }
      if (direction >= 0) continue;  // dF/dp is exact: no residual to difference
      balances[s]->residual<double>(V, F[s]);
      if (!F[s].allFinite())
        throw OperationFailed(p.name + " = " + std::to_string(p.value + st.offsets[s] * h) +
                              ": the trim residual is not finite there; no sensitivities");
    }
    const Eigen::VectorXd dV =
        direction >= 0 ? Eigen::VectorXd(dV_ad.col(direction)) : Eigen::VectorXd(-lu.solve(apply(st, F, h)));
    ts.d_dp.col(col) = dV;
    if (r.model_partials && direction >= 0) {  // exact
      r.model_partials->dE_dp.col(col) = dE_ad.col(direction);
      r.model_partials->dY_dp.col(col) = dY_ad.col(direction);
    } else if (r.model_partials) {  // the model's own partials at the held state, by the same stencil
      ModelPartials& mp = *r.model_partials;
      std::vector<Eigen::VectorXd> E(n), Y(n);
      for (size_t s = 0; s < n; ++s) {
        if (st.offsets[s] == 0.0) {
          E[s] = mp.E, Y[s] = mp.Y;
          continue;
        }
        const Model& m = *rb.cases[s].model;
        if (m.layout().size_x() != mp.X.size())
          throw OptionError("param", p.name + " changes the model's inputs X; it is not a continuous parameter");
        E[s].resize(m.layout().size_e());
        Y[s].resize(m.layout().size_y());
        evaluate<double>(m, trim::HarmonicBalance::representation(), mp.X, E[s], Y[s]);
      }
      mp.dE_dp.col(col) = apply(st, E, h);
      mp.dY_dp.col(col) = apply(st, Y, h);
    }

    if (eigenvalue_forms) {  // the forms' partials in p at the held trim, by the same stencil
      std::vector<Eigen::VectorXcd> functionals(n);
      for (size_t s = 0; s < n; ++s) {
        if (st.offsets[s] != 0.0) {
          try {
            functionals[s] = eigenvalue_forms->functional(rb.cases[s].c, *rb.cases[s].model, *balances[s]);
          } catch (const OptionError&) {
            throw OptionError("param", p.name + " changes the linear model's states, inputs or outputs");
          }
        } else {
          if (!base_functional) base_functional = eigenvalue_forms->functional(c, model, hb);
          functionals[s] = *base_functional;
        }
      }
      differenced.push_back(k);
      differenced_dV.push_back(dV);
      differenced_partials.push_back(apply(st, functionals, h));
    }

    // everything computed from the trim, along its tangent (V* + s dV, p + s)
    std::vector<Eigen::VectorXd> outputs(n);
    std::vector<linear::StateSpace> models(n);
    for (size_t s = 0; s < n; ++s) {
      if (st.offsets[s] == 0.0) {
        outputs[s] = ts.output_values;
        if (want_linear) models[s] = r.linear->model;
        continue;
      }
      trim::TrimResult moved = r.trim.result;
      moved.V = V + st.offsets[s] * h * dV;
      if (direction < 0) {  // (a seeded parameter's are exact)
        const auto named = trim::reported_outputs(*balances[s], moved.V);
        if (named.size() != base_outputs.size())
          throw OptionError("param", p.name + " changes the trim's reported outputs; it is not a continuous parameter");
        outputs[s] = values_of(named);
      }
      if (want_linear && !linear_exact && !eigenvalue_forms) {
        TrimSolution at = r.trim;
        at.balance = balances[s];
        at.result = moved;
        at.status = TrimStatus::kConverged;  // the trim's first-order continuation, not a solve
        models[s] = linearize_at(rb.cases[s].c, *rb.cases[s].model, at, lo).model;
        const linear::StateSpace& m0 = r.linear->model;
        if (!same_signals(models[s].states, m0.states) || !same_signals(models[s].inputs, m0.inputs) ||
            !same_signals(models[s].outputs, m0.outputs))
          throw OptionError("param", p.name + " changes the linear model's states, inputs or outputs");
      }
    }
    ts.outputs_d_dp.col(col) = direction >= 0 ? Eigen::VectorXd(outputs_ad.col(direction)) : apply(st, outputs, h);
    if (!want_linear || eigenvalue_forms) continue;
    const auto matrices = [&](Eigen::MatrixXd linear::StateSpace::*member) {
      std::vector<Eigen::MatrixXd> m(n);
      for (size_t s = 0; s < n; ++s) m[s] = models[s].*member;
      return apply(st, m, h);
    };
    // (an exact tangent never reaches here: its parameter is all exact, above)
    add_linear_derivatives(
        r, col,
        linear::StateSpaceTangent{matrices(&linear::StateSpace::A), matrices(&linear::StateSpace::B),
                                  matrices(&linear::StateSpace::C), matrices(&linear::StateSpace::D)});
  }
  // the forms along every tangent: the seeded parameters' (and their coefficients), then the
  // differenced ones' (the state only), in shared passes
  if (eigenvalue_forms) {
    const Eigen::Index nd = static_cast<Eigen::Index>(differenced.size());
    Eigen::MatrixXd dV_all(nv, n_seeded + nd);
    dV_all.leftCols(n_seeded) = dV_ad;
    for (Eigen::Index j = 0; j < nd; ++j) dV_all.col(n_seeded + j) = differenced_dV[static_cast<size_t>(j)];
    std::vector<Model> evaluated;
    const Eigen::MatrixXcd d =
        dV_all.cols() > 0 ? eigenvalue_forms->tangents(seeded_passes(evaluated, dV_all, n_seeded)) : Eigen::MatrixXcd();
    for (Eigen::Index j = 0; j < n_seeded; ++j)
      add_eigenvalue_derivatives(r, static_cast<Eigen::Index>(seeded.index[static_cast<size_t>(j)]), d.col(j));
    for (Eigen::Index j = 0; j < nd; ++j)
      add_eigenvalue_derivatives(r, static_cast<Eigen::Index>(differenced[static_cast<size_t>(j)]),
                                 d.col(n_seeded + j) + differenced_partials[static_cast<size_t>(j)]);
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace rotorad::analysis
