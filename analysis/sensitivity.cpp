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

void SensitivityOptions::validate() const {
  if (!(std::isfinite(relative_step) && relative_step > 0.0 && relative_step <= 0.1))
    throw OptionError("relative_step", "must be a finite number in (0, 0.1]");
  if (linearize.trim.objective != trim::TrimObjective::kNone)
    throw OptionError("objective",
                      "sensitivities differentiate the trim equations F(V, p) = 0; an optimised trim (an objective) "
                      "would need its optimality conditions: trim without an objective");
  if (linearize.closed_loop) throw OptionError("closed_loop", "sensitivities are of the open-loop model");
  linearize.validate();
}

namespace {

// One sensitivity computation in stages; each stage fills part of the result and the state the
// later ones read. The order: the held trim and its factorised Jacobian; the seeded parameters'
// exact trim tangents; the model's partials (kModel); the linear model and its eigen-analysis;
// the seeded parameters' exact linear tangents (kLinear); then each parameter, exact or by its
// stencil; last, the eigenvalue forms along every trim tangent (kEigenvalues).
class SensitivityRun {
 public:
  SensitivityRun(const Case& c, const Model& model, const std::vector<CaseParameter>& parameters,
                 const SensitivityOptions& o)
      : c_(c), model_(model), parameters_(parameters), o_(o) {}

  SensitivityResult run() {
    check_parameters();
    r_.of = o_.of;
    hold_trim();
    seeded_trim_tangents();
    if (o_.of == SensitivityOf::kModel) model_partials_at_trim();
    linear_model_at_trim();
    exact_linear_tangents();
    for (size_t k = 0; k < parameters_.size(); ++k) parameter(k);
    if (eigenvalue_forms_) eigenvalue_form_tangents();
    return std::move(r_);
  }

 private:
  bool want_linear() const { return o_.of == SensitivityOf::kLinear || o_.of == SensitivityOf::kEigenvalues; }
  Eigen::Index np() const { return static_cast<Eigen::Index>(parameters_.size()); }
  const trim::HarmonicBalance& hb() const { return *r_.trim.balance; }
  const Eigen::VectorXd& V() const { return r_.trim.result.V; }

  void check_parameters() const {
    if (parameters_.empty()) throw OptionError("param", "give at least one parameter");
    o_.validate();
    for (size_t k = 0; k < parameters_.size(); ++k) {
      parameter_step(parameters_[k], o_.relative_step);
      for (size_t j = 0; j < k; ++j)
        if (parameters_[j].name == parameters_[k].name)
          throw OptionError("param", parameters_[k].name + " given twice");
    }
  }

  // The converged trim, its Jacobian dF/dV factorised (the implicit function theorem's), and the
  // trim sensitivity's names and values.
  void hold_trim() {
    r_.trim = trim(c_, model_, o_.linearize.trim);
    require_converged(r_.trim, c_.source, "no sensitivities");
    if (hb().unknowns() != hb().equations())
      throw OptionError("trim", "the trim has " + std::to_string(hb().unknowns()) + " unknowns and " +
                                    std::to_string(hb().equations()) +
                                    " equations; the implicit function theorem needs a square system");
    lu_.compute(hb().jacobian(V()));
    if (!(lu_.rcond() > 1e-14))
      throw OperationFailed("the trim Jacobian dF/dV is singular (reciprocal condition " + std::to_string(lu_.rcond()) +
                            "): the trim is not locally unique, so it has no derivative; no sensitivities");
    TrimSensitivity& ts = r_.trim_sensitivity;
    ts.unknowns = hb().unknown_names();
    ts.values = V();
    ts.d_dp.resize(hb().unknowns(), np());
    base_outputs_ = trim::reported_outputs(hb(), V());
    for (const auto& [name, value] : base_outputs_) ts.outputs.push_back(name);
    ts.output_values = values_of(base_outputs_);
    ts.outputs_d_dp.resize(ts.output_values.size(), np());
  }

  // The exact partials of the residual in the parameters the model carries as AD inputs, from one
  // evaluation of a seeded copy at the held trim; dV*/dp from them; and the reported outputs'
  // total derivatives along the trim's tangent (V* + s dV*/dp, p + s), exactly, from one
  // revolution of the same copy. In passes of kSeedDirections.
  void seeded_trim_tangents() {
    seeded_ = seeded_parameters(model_, parameters_);
    n_seeded_ = static_cast<Eigen::Index>(seeded_.index.size());
    const TrimSensitivity& ts = r_.trim_sensitivity;
    Eigen::MatrixXd dF_ad(hb().equations(), n_seeded_);
    dV_ad_.resize(hb().unknowns(), n_seeded_);
    outputs_ad_.resize(ts.output_values.size(), n_seeded_);
    for (Eigen::Index first = 0; first < n_seeded_; first += ad::kSeedDirections) {
      const Eigen::Index count = std::min<Eigen::Index>(ad::kSeedDirections, n_seeded_ - first);
      const Model seeded_model = ad::seeded_copy(model_, seeded_coefficients(first, count));
      const auto seeded_balance = harmonic_balance(c_, seeded_model, o_.linearize.trim);
      VectorX<ad::SeedScalar> F_ad;
      seeded_balance->residual<ad::SeedScalar>(ad::to_seed_scalar(V()), F_ad);
      dF_ad.middleCols(first, count) = ad::seed_derivatives(F_ad, static_cast<int>(count));
      if (!dF_ad.middleCols(first, count).allFinite())
        throw OperationFailed("the trim residual's parameter partials are not finite; no sensitivities");
      dV_ad_.middleCols(first, count) = -lu_.solve(dF_ad.middleCols(first, count));  // dV*/dp, exactly
      std::vector<std::string> names;
      outputs_ad_.middleCols(first, count) =
          trim::reported_output_tangents(*seeded_balance, V(), dV_ad_.middleCols(first, count), &names);
      if (names != ts.outputs) throw std::logic_error("sensitivity: the output tangents are not the reported outputs");
    }
  }

  std::vector<ad::ModelCoefficient> seeded_coefficients(Eigen::Index first, Eigen::Index count) const {
    return {seeded_.coefficients.begin() + first, seeded_.coefficients.begin() + first + count};
  }

  // kModel: the model at the held state (the trim's at the azimuth), and the seeded parameters'
  // exact partials there, all in one set of passes.
  void model_partials_at_trim() {
    ModelPartials mp;
    mp.azimuth_deg = o_.linearize.azimuth_deg.value_or(0.0);
    if (!std::isfinite(mp.azimuth_deg)) throw OptionError("azimuth", "must be finite");
    mp.X = hb().state_at(V(), o_.linearize.azimuth_rad());
    const Layout& L = model_.layout();
    mp.E.resize(L.size_e());
    mp.Y.resize(L.size_y());
    evaluate<double>(model_, trim::HarmonicBalance::representation(), mp.X, mp.E, mp.Y);
    const auto names = layout_names(L, false, true, false);
    mp.inputs = names.x;
    mp.equations = names.e;
    mp.outputs = names.y;
    mp.dE_dp.resize(L.size_e(), np());
    mp.dY_dp.resize(L.size_y(), np());
    r_.model_partials = std::move(mp);
    if (!seeded_.index.empty())
      ad::coefficient_partials(model_, trim::HarmonicBalance::representation(), r_.model_partials->X,
                               seeded_.coefficients, dE_ad_, dY_ad_);
  }

  // kLinear, kEigenvalues: the linear model at the trim; kEigenvalues: its eigen-analysis, with a
  // label per eigenvalue (its dominant state).
  void linear_model_at_trim() {
    lo_ = o_.linearize;
    lo_.bode.clear();
    if (want_linear()) r_.linear = linearize_at(c_, model_, r_.trim, lo_);
    if (o_.of == SensitivityOf::kLinear) r_.linear_sensitivity.emplace();
    if (o_.of != SensitivityOf::kEigenvalues) return;
    EigenvalueSensitivity es;
    const linear::StateSpace& ss = r_.linear->model;
    es.decomposition = linear::eigen_decomposition(ss.A);
    const Eigen::Index n = es.decomposition.eigenvalues.size();
    es.frequency.resize(n);
    es.damping.resize(n);
    const double reference_speed = c_.helicopter.rotor.omega * c_.helicopter.rotor.radius;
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
    es.d_dp.resize(n, np());
    es.frequency_d_dp.resize(n, np());
    es.damping_d_dp.resize(n, np());
    r_.eigenvalue_sensitivity = std::move(es);
  }

  // The passes of second-order AD (ad/second_order.h) along the trim tangents dV_all: tangent j
  // of a pass moves V by its column and, for the first n_coefficients columns, coefficient j of a
  // seeded copy by 1; kTangentDirections per pass, no rebuilt model. `evaluated` holds the copies.
  std::vector<linear::TrimTangentPass> seeded_passes(std::vector<Model>& evaluated, const Eigen::MatrixXd& dV_all,
                                                     Eigen::Index n_coefficients) const {
    std::vector<linear::TrimTangentPass> passes;
    evaluated.reserve(static_cast<size_t>((dV_all.cols() + kTangentDirections - 1) / kTangentDirections));
    for (Eigen::Index first = 0; first < dV_all.cols(); first += kTangentDirections) {
      const Eigen::Index count = std::min<Eigen::Index>(kTangentDirections, dV_all.cols() - first);
      // the pass's seeded coefficients (tangents past them move the state only)
      const Eigen::Index seeded_here = std::clamp<Eigen::Index>(n_coefficients - first, 0, count);
      const Model* m = &model_;
      if (seeded_here > 0) {
        evaluated.push_back(ad::seeded_copy(model_, seeded_coefficients(first, seeded_here)));
        m = &evaluated.back();
      }
      passes.push_back({m, dV_all.middleCols(first, count)});
    }
    return passes;
  }

  // The exact tangents of the seeded parameters. kLinear: the linear models' dA/dp, ..., dD/dp,
  // here. kEigenvalues: the eigenvalues' derivatives only, as bilinear forms w dA v
  // (EigenvalueForms: a few second-order evaluations per azimuth and pass), in
  // eigenvalue_form_tangents, to which the differenced parameters add their trim tangents (and
  // difference the forms' first-order functional at their rebuilt cases: one pass of the forms'
  // directions, not a linear model).
  void exact_linear_tangents() {
    exact_linear_.assign(parameters_.size(), std::nullopt);
    if (o_.of == SensitivityOf::kLinear && ad::has_second_order() && !seeded_.index.empty()) {
      std::vector<Model> evaluated;  // (the passes refer to them)
      const auto passes = seeded_passes(evaluated, dV_ad_, n_seeded_);
      for (size_t p = 0; p < passes.size(); ++p) {
        std::vector<linear::StateSpaceTangent> tangents;
        linearize_at_with_tangents(c_, model_, r_.trim, lo_, *passes[p].evaluated, passes[p].dV, tangents);
        for (size_t j = 0; j < tangents.size(); ++j)
          exact_linear_[seeded_.index[p * kTangentDirections + j]] = std::move(tangents[j]);
      }
    }
    if (o_.of == SensitivityOf::kEigenvalues && ad::has_second_order())
      eigenvalue_forms_.emplace(c_, model_, r_.trim, lo_, r_.eigenvalue_sensitivity->decomposition);
  }

  // Parameter k: all exact (a seeded parameter whose linear tangents are exact too, or none are
  // wanted), or by its stencil.
  void parameter(size_t k) {
    const CaseParameter& p = parameters_[k];
    const double h = parameter_step(p, o_.relative_step);
    const int direction = seeded_.direction_of(k);
    const bool linear_exact = exact_linear_[k].has_value() || (eigenvalue_forms_ && direction >= 0);
    if (direction >= 0 && (linear_exact || !want_linear()))
      exact_parameter(k, h, direction, linear_exact);
    else
      differenced_parameter(k, h, direction, linear_exact);
  }

  void exact_parameter(size_t k, double h, int direction, bool linear_exact) {
    const CaseParameter& p = parameters_[k];
    const Eigen::Index col = static_cast<Eigen::Index>(k);
    r_.parameters.push_back({p.name, p.value, h, kCentral.name, "ad", linear_exact ? "ad" : ""});
    r_.trim_sensitivity.d_dp.col(col) = dV_ad_.col(direction);
    r_.trim_sensitivity.outputs_d_dp.col(col) = outputs_ad_.col(direction);
    if (r_.model_partials) {
      r_.model_partials->dE_dp.col(col) = dE_ad_.col(direction);
      r_.model_partials->dY_dp.col(col) = dY_ad_.col(direction);
    }
    if (exact_linear_[k]) add_linear_derivatives(r_, col, *exact_linear_[k]);  // (the forms' come last)
  }

  // The model at the stencil's points: a seeded coefficient's copies of the model itself (no case
  // rebuilt, no bound: the central stencil), otherwise the rebuilt cases.
  Rebuilt stencil_models(const CaseParameter& p, double h, int direction) {
    if (direction < 0) return rebuild_around(p, h, r_.model_rebuilds);
    Rebuilt rb;
    rb.cases.assign(kCentral.offsets.size(), RebuiltCase{});
    for (size_t i = 0; i < kCentral.offsets.size(); ++i)
      rb.cases[i] = {
          c_, std::make_shared<const Model>(ad::coefficient_copy(
                  model_, seeded_.coefficients[static_cast<size_t>(direction)], p.value + kCentral.offsets[i] * h))};
    return rb;
  }

  // The harmonic balance at each of the stencil's points (0: the nominal one), and, for a
  // differenced parameter, the residual at the held trim there.
  std::vector<std::shared_ptr<const trim::HarmonicBalance>> stencil_balances(const CaseParameter& p, const Rebuilt& rb,
                                                                             int direction, double h,
                                                                             std::vector<Eigen::VectorXd>& F) const {
    const Stencil& st = *rb.stencil;
    const size_t n = st.offsets.size();
    std::vector<std::shared_ptr<const trim::HarmonicBalance>> balances(n);
    F.assign(n, Eigen::VectorXd());
    for (size_t s = 0; s < n; ++s) {
      if (st.offsets[s] == 0.0) {
        balances[s] = r_.trim.balance;
      } else {
        auto b = harmonic_balance(rb.cases[s].c, *rb.cases[s].model, o_.linearize.trim);
        if (b->unknown_names() != hb().unknown_names() || b->equation_names() != hb().equation_names())
          throw OptionError("param",
                            p.name + " changes the trim's unknowns or equations; it is not a continuous parameter");
        balances[s] = std::move(b);
      }
      if (direction >= 0) continue;  // dF/dp is exact: no residual to difference
      balances[s]->residual<double>(V(), F[s]);
      if (!F[s].allFinite())
        throw OperationFailed(p.name + " = " + std::to_string(p.value + st.offsets[s] * h) +
                              ": the trim residual is not finite there; no sensitivities");
    }
    return balances;
  }

  // The model's own partials at the held state by the stencil (kModel, a differenced parameter).
  void differenced_model_partials(const CaseParameter& p, Eigen::Index col, const Rebuilt& rb, double h) {
    ModelPartials& mp = *r_.model_partials;
    const Stencil& st = *rb.stencil;
    const size_t n = st.offsets.size();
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

  // The eigenvalue forms' partials in p at the held trim, by the stencil; their part along the
  // trim tangent dV comes in eigenvalue_form_tangents.
  void differenced_form_partials(size_t k, const Rebuilt& rb,
                                 const std::vector<std::shared_ptr<const trim::HarmonicBalance>>& balances,
                                 const Eigen::VectorXd& dV, double h) {
    const Stencil& st = *rb.stencil;
    std::vector<Eigen::VectorXcd> functionals(st.offsets.size());
    for (size_t s = 0; s < st.offsets.size(); ++s) {
      if (st.offsets[s] != 0.0) {
        try {
          functionals[s] = eigenvalue_forms_->functional(rb.cases[s].c, *rb.cases[s].model, *balances[s]);
        } catch (const OptionError&) {
          throw OptionError("param", parameters_[k].name + " changes the linear model's states, inputs or outputs");
        }
      } else {
        if (!base_functional_) base_functional_ = eigenvalue_forms_->functional(c_, model_, hb());
        functionals[s] = *base_functional_;
      }
    }
    differenced_.push_back(k);
    differenced_dV_.push_back(dV);
    differenced_partials_.push_back(apply(st, functionals, h));
  }

  // A differenced parameter: dV*/dp from the stencil's residuals (or exactly, for a seeded one
  // whose linear tangents are not), then everything computed from the trim along its tangent
  // (V* + s dV, p + s) at each point: the reported outputs and the linear models.
  void differenced_parameter(size_t k, double h, int direction, bool linear_exact) {
    const CaseParameter& p = parameters_[k];
    const Eigen::Index col = static_cast<Eigen::Index>(k);
    const Rebuilt rb = stencil_models(p, h, direction);
    const Stencil& st = *rb.stencil;
    r_.parameters.push_back({p.name, p.value, h, st.name, direction >= 0 ? "ad" : "difference",
                             linear_exact    ? "ad"
                             : want_linear() ? "difference"
                                             : ""});
    const size_t n = st.offsets.size();
    std::vector<Eigen::VectorXd> F;
    const auto balances = stencil_balances(p, rb, direction, h, F);
    TrimSensitivity& ts = r_.trim_sensitivity;
    const Eigen::VectorXd dV =
        direction >= 0 ? Eigen::VectorXd(dV_ad_.col(direction)) : Eigen::VectorXd(-lu_.solve(apply(st, F, h)));
    ts.d_dp.col(col) = dV;
    if (r_.model_partials && direction >= 0) {  // exact
      r_.model_partials->dE_dp.col(col) = dE_ad_.col(direction);
      r_.model_partials->dY_dp.col(col) = dY_ad_.col(direction);
    } else if (r_.model_partials) {
      differenced_model_partials(p, col, rb, h);
    }
    if (eigenvalue_forms_) differenced_form_partials(k, rb, balances, dV, h);

    std::vector<Eigen::VectorXd> outputs(n);
    std::vector<linear::StateSpace> models(n);
    for (size_t s = 0; s < n; ++s) {
      if (st.offsets[s] == 0.0) {
        outputs[s] = ts.output_values;
        if (want_linear()) models[s] = r_.linear->model;
        continue;
      }
      trim::TrimResult moved = r_.trim.result;
      moved.V = V() + st.offsets[s] * h * dV;
      if (direction < 0) {  // (a seeded parameter's are exact)
        const auto named = trim::reported_outputs(*balances[s], moved.V);
        if (named.size() != base_outputs_.size())
          throw OptionError("param", p.name + " changes the trim's reported outputs; it is not a continuous parameter");
        outputs[s] = values_of(named);
      }
      if (want_linear() && !linear_exact && !eigenvalue_forms_) {
        TrimSolution at = r_.trim;
        at.balance = balances[s];
        at.result = moved;
        at.status = TrimStatus::kConverged;  // the trim's first-order continuation, not a solve
        models[s] = linearize_at(rb.cases[s].c, *rb.cases[s].model, at, lo_).model;
        const linear::StateSpace& m0 = r_.linear->model;
        if (!same_signals(models[s].states, m0.states) || !same_signals(models[s].inputs, m0.inputs) ||
            !same_signals(models[s].outputs, m0.outputs))
          throw OptionError("param", p.name + " changes the linear model's states, inputs or outputs");
      }
    }
    ts.outputs_d_dp.col(col) = direction >= 0 ? Eigen::VectorXd(outputs_ad_.col(direction)) : apply(st, outputs, h);
    if (!want_linear() || eigenvalue_forms_) return;
    const auto matrices = [&](Eigen::MatrixXd linear::StateSpace::*member) {
      std::vector<Eigen::MatrixXd> m(n);
      for (size_t s = 0; s < n; ++s) m[s] = models[s].*member;
      return apply(st, m, h);
    };
    // (an exact tangent never reaches here: its parameter is all exact)
    add_linear_derivatives(
        r_, col,
        linear::StateSpaceTangent{matrices(&linear::StateSpace::A), matrices(&linear::StateSpace::B),
                                  matrices(&linear::StateSpace::C), matrices(&linear::StateSpace::D)});
  }

  // kEigenvalues: the forms along every trim tangent, the seeded parameters' (and their
  // coefficients), then the differenced ones' (the state only), in shared passes.
  void eigenvalue_form_tangents() {
    const Eigen::Index nd = static_cast<Eigen::Index>(differenced_.size());
    Eigen::MatrixXd dV_all(hb().unknowns(), n_seeded_ + nd);
    dV_all.leftCols(n_seeded_) = dV_ad_;
    for (Eigen::Index j = 0; j < nd; ++j) dV_all.col(n_seeded_ + j) = differenced_dV_[static_cast<size_t>(j)];
    std::vector<Model> evaluated;
    const Eigen::MatrixXcd d = dV_all.cols() > 0
                                   ? eigenvalue_forms_->tangents(seeded_passes(evaluated, dV_all, n_seeded_))
                                   : Eigen::MatrixXcd();
    for (Eigen::Index j = 0; j < n_seeded_; ++j)
      add_eigenvalue_derivatives(r_, static_cast<Eigen::Index>(seeded_.index[static_cast<size_t>(j)]), d.col(j));
    for (Eigen::Index j = 0; j < nd; ++j)
      add_eigenvalue_derivatives(r_, static_cast<Eigen::Index>(differenced_[static_cast<size_t>(j)]),
                                 d.col(n_seeded_ + j) + differenced_partials_[static_cast<size_t>(j)]);
  }

  const Case& c_;
  const Model& model_;
  const std::vector<CaseParameter>& parameters_;
  const SensitivityOptions& o_;
  SensitivityResult r_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;                   // dF/dV at the trim
  std::vector<std::pair<std::string, double>> base_outputs_;  // the trim's reported outputs
  SeededParameters seeded_;                                   // the exact ones
  Eigen::Index n_seeded_ = 0;
  Eigen::MatrixXd dV_ad_, outputs_ad_;                                  // their trim tangents, exactly
  Eigen::MatrixXd dE_ad_, dY_ad_;                                       // their model partials (kModel)
  LinearizeOptions lo_;                                                 // the linearization's options
  std::vector<std::optional<linear::StateSpaceTangent>> exact_linear_;  // (kLinear)
  std::optional<EigenvalueForms> eigenvalue_forms_;                     // (kEigenvalues)
  std::optional<Eigen::VectorXcd> base_functional_;                     // (the one-sided stencils' nominal point)
  // differenced parameters on the forms: their trim tangents and the partials at the held trim
  std::vector<size_t> differenced_;
  std::vector<Eigen::VectorXd> differenced_dV_;
  std::vector<Eigen::VectorXcd> differenced_partials_;
};

}  // namespace

SensitivityResult sensitivity(const Case& c, const Model& model, const std::vector<CaseParameter>& parameters,
                              const SensitivityOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  SensitivityResult r = SensitivityRun(c, model, parameters, o).run();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace rotorad::analysis
