#include "trim/ipopt_trim.h"

#include "core/case_error.h"
#include "core/layout.h"
#include "core/plugin_loader.h"
#include "trim/ipopt_plugin.h"
#include "trim/trim_jacobian.h"

#include <Eigen/LU>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <optional>
#include <stdexcept>

namespace rotorad::trim {

namespace {

// librotorad_ipopt.so (trim/ipopt_plugin.h), opened on the first Ipopt trim of the process and
// kept; PluginUnavailable naming the plugin and every place tried when it cannot be opened.
struct IpoptPlugin {
  decltype(&rotorad_ipopt_solve) solve = nullptr;
};
const IpoptPlugin& ipopt_plugin() {
  static const IpoptPlugin plugin = [] {
    const Plugin p = open_plugin("librotorad_ipopt.so", "the Ipopt trim solver", RTLD_NOW | RTLD_LOCAL);
    IpoptPlugin f;
    f.solve = reinterpret_cast<decltype(&rotorad_ipopt_solve)>(plugin_symbol(p, "rotorad_ipopt_solve"));
    return f;
  }();
  return plugin;
}

int find_unknown(const HarmonicBalance& hb, const std::string& name) {
  const auto& names = hb.unknown_names();
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// Stick positions in percent as an affine function of V: s = A V + b (dense, rows = inputs).
struct StickRows {
  Eigen::MatrixXd A;  // inputs x unknowns (nonzero only in control columns)
  Eigen::VectorXd b;
  std::vector<std::vector<int>> columns;  // structural columns per row
};

std::optional<StickRows> stick_rows(const HarmonicBalance& hb) {
  const MixerParameters& mx = hb.model().parameters().mixer;
  if (mx.empty()) return std::nullopt;
  const Layout& L = hb.model().layout();
  const int n = static_cast<int>(mx.inputs.size());
  // percent = P (c - bias), P = 100 diag(1 / travel) G^-1
  const Eigen::MatrixXd P = 100.0 * mx.travel.cwiseInverse().asDiagonal() * mx.gain.fullPivLu().inverse();
  StickRows s;
  s.A = Eigen::MatrixXd::Zero(n, hb.unknowns());
  s.b = -P * mx.bias;
  bool any = false;
  for (int k = 0; k < n; ++k) {
    const int j = find_unknown(hb, mx.controls[k]);
    if (j >= 0) {
      s.A.col(j) = P.col(k);
      any = true;
    } else {  // a control the trim does not adjust keeps its set value
      const int xi = input_index(L, mx.controls[k]);
      if (xi < L.theta()) throw InvalidInput("mixer control " + mx.controls[k] + " is not a model input");
      s.b += P.col(k) * hb.base_state()(xi);
    }
  }
  if (!any) return std::nullopt;
  s.columns.resize(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < hb.unknowns(); ++j)
      if (s.A(i, j) != 0.0) s.columns[i].push_back(j);
  return s;
}

// The constraint Jacobian, its structure from the options' cache when there is one; a probe
// into the cache may give J(V0) as well (trim/trim_jacobian.h), which the first eval_jac_g uses.
TrimSparseJacobian sparse_jacobian(const HarmonicBalance& hb, const IpoptTrimOptions& o, const Eigen::VectorXd& V0,
                                   Eigen::MatrixXd& J0) {
  J0.resize(0, 0);
  if (!o.structure_cache) return TrimSparseJacobian(hb, V0);
  bool probed = false;
  auto structure = o.structure_cache->get(hb, V0, &probed, &J0);
  return TrimSparseJacobian(hb, std::move(structure), probed);
}

// The harmonic-balance trim as the plugin's problem (trim/ipopt_plugin.h): unknowns V, the
// equations F(V) = 0 and, with a mixer, the stick rows 0 <= s(V) <= 100.
class TrimProblem {
 public:
  TrimProblem(const HarmonicBalance& hb, const IpoptTrimOptions& o, const Eigen::VectorXd& V0)
      : hb_(hb),
        o_(o),
        V0_(V0),
        jac_(sparse_jacobian(hb, o, V0, J0_)),
        sticks_(o.stick_travel_bounds ? stick_rows(hb) : std::nullopt) {
    const int n = hb.unknowns();
    lower_ = Eigen::VectorXd::Constant(n, -1e19);
    upper_ = Eigen::VectorXd::Constant(n, 1e19);
    for (const UnknownBound& b : o.bounds) {
      const int j = find_unknown(hb, b.name);
      if (j < 0) throw InvalidInput("bound on " + b.name + ", which is not a trim unknown");
      if (!(b.lower <= b.upper)) throw InvalidInput("bound on " + b.name + ": lower above upper");
      lower_(j) = b.lower, upper_(j) = b.upper;
    }
    // control-deviation objective: the control unknowns and their reference values
    const Layout& L = hb.model().layout();
    reference_ = V0;
    for (int j = 0; j < n; ++j)
      if (hb.unknown_x_index(j) >= L.theta()) control_.push_back(j);
    for (const auto& [name, value] : o.reference) {
      const int j = find_unknown(hb, name);
      if (j < 0 || hb.unknown_x_index(j) < L.theta())
        throw InvalidInput("reference for " + name + ", which is not a control the trim adjusts");
      reference_(j) = value;
    }
    const auto& P = hb.model().parameters();
    const double mass = P.fuselage.mass + P.rotor.blade_count * P.rotor.blade_mass + P.rotor.hub_mass;
    const double g =
        P.environment.gravity > 0.0 ? P.environment.gravity : P.rotor.omega * P.rotor.omega * P.rotor.radius;
    power_scale_ = 1.0 / (mass * g * P.rotor.omega * P.rotor.radius);
    // the problem's fixed data: bounds, start and the Jacobian's triplets (equations, then sticks)
    const int m = hb.equations() + stick_count();
    g_lower_ = Eigen::VectorXd::Zero(m);
    g_upper_ = Eigen::VectorXd::Zero(m);
    g_upper_.tail(stick_count()).setConstant(100.0);
    start_ = V0.cwiseMax(lower_).cwiseMin(upper_);
    rows_ = jac_.row_index();
    cols_ = jac_.col_index();
    if (sticks_)
      for (size_t i = 0; i < sticks_->columns.size(); ++i)
        for (int j : sticks_->columns[i]) rows_.push_back(hb_.equations() + static_cast<int>(i)), cols_.push_back(j);
  }

  int residual_evaluations = 0, jacobian_evaluations = 0, gradient_chunks = 0, reused_jacobians = 0;

  // The plugin's view of this problem; the callbacks call back into this object.
  rotorad_nlp nlp() {
    rotorad_nlp p{};
    p.n = hb_.unknowns();
    p.m = static_cast<int>(g_lower_.size());
    p.x_lower = lower_.data();
    p.x_upper = upper_.data();
    p.g_lower = g_lower_.data();
    p.g_upper = g_upper_.data();
    p.x_start = start_.data();
    p.jacobian_nonzeros = static_cast<int>(rows_.size());
    p.jacobian_rows = rows_.data();
    p.jacobian_cols = cols_.data();
    p.ctx = this;
    p.objective = [](void* c, const double* x, double* out) {
      return guarded(c, [&](TrimProblem& t) { return t.objective(x, *out); });
    };
    p.gradient = [](void* c, const double* x, double* out) {
      return guarded(c, [&](TrimProblem& t) { return t.gradient(x, out); });
    };
    p.constraints = [](void* c, const double* x, double* out) {
      return guarded(c, [&](TrimProblem& t) { return t.constraints(x, out); });
    };
    p.jacobian = [](void* c, const double* x, double* out) {
      return guarded(c, [&](TrimProblem& t) { return t.jacobian(x, out); });
    };
    return p;
  }

  // An exception of a callback (no exception crosses the plugin's C interface): kept, the
  // evaluation reported as failed, and rethrown by solve_ipopt once Ipopt has returned.
  void rethrow_callback_exception() const {
    if (exception_) std::rethrow_exception(exception_);
  }

  int jacobian_chunks() const { return jac_.chunks(); }
  int setup_chunks() const { return jac_.setup_chunks(); }

  // The residual at V if the last constraint evaluation was there (the solution, as a rule).
  const Eigen::VectorXd* residual_at(const Eigen::VectorXd& V) const {
    return last_V_.size() == V.size() && last_V_ == V ? &last_F_ : nullptr;
  }

 private:
  int stick_count() const { return sticks_ ? static_cast<int>(sticks_->b.size()) : 0; }

  template <class F>
  static int guarded(void* ctx, F&& f) noexcept {
    TrimProblem& t = *static_cast<TrimProblem*>(ctx);
    try {
      return f(t) ? 0 : 1;
    } catch (...) {
      if (!t.exception_) t.exception_ = std::current_exception();
      return 1;
    }
  }

  bool objective(const double* x, double& f) {
    const Eigen::Map<const Eigen::VectorXd> V(x, hb_.unknowns());
    switch (o_.objective) {
      case TrimObjective::kNone: f = 0.0; return true;
      case TrimObjective::kMinimumPower: {
        Eigen::VectorXd F;
        double torque = 0.0;
        hb_.residual<double>(V, F, &torque);
        ++residual_evaluations;
        f = power_scale_ * hb_.model().parameters().rotor.omega * torque;
        return std::isfinite(f);
      }
      case TrimObjective::kMinimumControlDeviation: {
        f = 0.0;
        for (int j : control_) f += 0.5 * (V(j) - reference_(j)) * (V(j) - reference_(j));
        return true;
      }
    }
    return false;
  }

  bool gradient(const double* x, double* grad) {
    const int n = hb_.unknowns();
    const Eigen::Map<const Eigen::VectorXd> V(x, n);
    std::fill(grad, grad + n, 0.0);
    if (o_.objective == TrimObjective::kMinimumControlDeviation) {
      for (int j : control_) grad[j] = V(j) - reference_(j);
    } else if (o_.objective == TrimObjective::kMinimumPower) {
      using Scalar = AutoDiffN<ad::kChunk>;
      VectorX<Scalar> Va(n), Fa;
      for (int start = 0; start < n; start += ad::kChunk) {
        for (int j = 0; j < n; ++j) {
          Va(j).value() = V(j);
          Va(j).derivatives().setZero();
          if (j >= start && j < start + ad::kChunk) Va(j).derivatives()(j - start) = 1.0;
        }
        Scalar torque;
        hb_.residual<Scalar>(Va, Fa, &torque);
        ++gradient_chunks;
        for (int j = start; j < std::min<int>(n, start + ad::kChunk); ++j)
          grad[j] = power_scale_ * hb_.model().parameters().rotor.omega * torque.derivatives()(j - start);
      }
    }
    return std::all_of(grad, grad + n, [](double v) { return std::isfinite(v); });
  }

  bool constraints(const double* x, double* g) {
    const Eigen::Map<const Eigen::VectorXd> V(x, hb_.unknowns());
    Eigen::VectorXd& F = last_F_;
    hb_.residual<double>(V, F);
    last_V_ = V;
    ++residual_evaluations;
    const int ne = hb_.equations();
    for (int i = 0; i < ne; ++i) g[i] = F(i);
    if (sticks_) {
      const Eigen::VectorXd s = sticks_->A * V + sticks_->b;
      for (int i = 0; i < stick_count(); ++i) g[ne + i] = s(i);
    }
    return std::all_of(g, g + ne + stick_count(), [](double v) { return std::isfinite(v); });
  }

  bool jacobian(const double* x, double* values) {
    const Eigen::Map<const Eigen::VectorXd> V(x, hb_.unknowns());
    const bool reuse = at_trim(V) && !reused_last_ && !buffer_.empty();
    if (J0_.size() > 0 && V == V0_) {  // the probe's J(V0): Ipopt's first Jacobian, at the start
      buffer_.resize(jac_.nonzeros());
      for (int e = 0; e < jac_.nonzeros(); ++e) buffer_[e] = J0_(jac_.row_index()[e], jac_.col_index()[e]);
    } else if (reuse) {
      ++reused_jacobians;  // buffer_ keeps the previous iterate's values (see reuse_jacobian_at_trim)
    } else {
      jac_.evaluate(V, buffer_);
      ++jacobian_evaluations;
    }
    reused_last_ = reuse;
    J0_.resize(0, 0);
    size_t k = 0;
    for (double v : buffer_) values[k++] = v;
    if (sticks_)
      for (size_t i = 0; i < sticks_->columns.size(); ++i)
        for (int j : sticks_->columns[i]) values[k++] = sticks_->A(static_cast<int>(i), j);
    return std::all_of(values, values + rows_.size(), [](double v) { return std::isfinite(v); });
  }

  // V is a trim by the convergence test solve_ipopt applies afterwards (max |F| <= tolerance), known
  // from the residual evaluated there last, and the problem is the feasibility one.
  bool at_trim(const Eigen::Map<const Eigen::VectorXd>& V) const {
    if (!o_.reuse_jacobian_at_trim || o_.objective != TrimObjective::kNone) return false;
    if (last_V_.size() != V.size() || last_V_ != V || last_F_.size() == 0 || !last_F_.allFinite()) return false;
    return last_F_.cwiseAbs().maxCoeff() <= o_.limits.tolerance;
  }

  const HarmonicBalance& hb_;
  IpoptTrimOptions o_;
  Eigen::VectorXd V0_;
  Eigen::MatrixXd J0_;  // J(V0) from the structure probe, until the first Jacobian (declared before jac_)
  TrimSparseJacobian jac_;
  std::optional<StickRows> sticks_;
  Eigen::VectorXd lower_, upper_, reference_, g_lower_, g_upper_, start_;
  std::vector<int> control_, rows_, cols_;
  double power_scale_ = 1.0;
  std::vector<double> buffer_;
  Eigen::VectorXd last_V_, last_F_;  // the last constraint evaluation: where, and the residual there
  bool reused_last_ = false;
  std::exception_ptr exception_;
};

}  // namespace

void load_ipopt() {
  ipopt_plugin();
  ad::load_colouring();  // (the problem's sparse Jacobian is coloured through its plugin)
}

int free_unknowns(const HarmonicBalance& hb, const IpoptTrimOptions& options) {
  int fixed = 0;
  for (const auto& name : hb.unknown_names())
    for (const UnknownBound& b : options.bounds)
      if (b.name == name && b.lower == b.upper) {
        ++fixed;
        break;
      }
  return hb.unknowns() - fixed;
}

TrimResult solve_ipopt(const HarmonicBalance& hb, const IpoptTrimOptions& options, const Eigen::VectorXd* V0) {
  TrimResult r;
  const Eigen::VectorXd start = V0 ? *V0 : hb.initial_guess();
  if (start.size() != hb.unknowns()) {
    r.message = "the starting point has " + std::to_string(start.size()) + " unknowns, the trim " +
                std::to_string(hb.unknowns());
    return r;
  }
  const int free = free_unknowns(hb, options);
  if (free < hb.equations()) {
    r.message = "the trim has more equations (" + std::to_string(hb.equations()) + ") than free unknowns (" +
                std::to_string(free) + ")";
    return r;
  }
  if (free > hb.equations() && options.objective == TrimObjective::kNone) {
    r.message = "the trim has more free unknowns (" + std::to_string(free) + ") than equations (" +
                std::to_string(hb.equations()) + "): choose an objective (power or control-deviation)";
    return r;
  }
  ipopt_plugin();  // the solver first: a missing plugin is reported before the problem is set up
  TrimProblem problem(hb, options, start);
  const rotorad_nlp nlp = problem.nlp();
  rotorad_ipopt_options io{};
  // The square feasibility problem (no objective) has the Lagrangian Hessian sum_i y_i F_i'' with
  // multipliers y that vanish at the solution: Ipopt's Newton step on F(V) = 0 needs none, and
  // without it the L-BFGS update's extra solves of the low-rank augmented system go away (issue
  // 15: same iterations, ~5 % less time). The objectives keep the quasi-Newton Hessian.
  const bool feasibility = options.objective == TrimObjective::kNone && !options.limited_memory_hessian;
  io.limited_memory_hessian = feasibility ? 0 : 1;
  // The barrier parameter: Ipopt's default monotone (Fiacco-McCormick) decrease for the feasibility
  // problem, whose only inequalities are the stick-travel rows and bounds far from active at a
  // trim; the adaptive strategy's quality-function oracle (a golden-section search, every trial
  // timed by Ipopt with getrusage) took the same 4 iterations at 100 kt and 17 % more time
  // (benchmarks/TRIM_RESULTS.md). The objectives keep the adaptive strategy.
  io.monotone_barrier = feasibility ? 1 : 0;
  io.tolerance = options.limits.tolerance;
  io.max_iterations = options.limits.max_iterations;
  io.print_level = options.print_level;
  // Debian's MUMPS factorises with OpenMP threads. For trim systems of tens of unknowns they only
  // add overhead, and parallel sweeps run one process per core, where extra threads contend:
  // one thread unless the user set OMP_NUM_THREADS, for this call only (the plugin restores the
  // caller's setting: a library does not change process-wide state).
  io.openmp_threads = std::getenv("OMP_NUM_THREADS") ? 0 : 1;
  Eigen::VectorXd solution(hb.unknowns());
  rotorad_ipopt_result out{};
  char error[512] = "";
  const int failed = ipopt_plugin().solve(&nlp, &io, solution.data(), &out, error, sizeof error);
  problem.rethrow_callback_exception();
  if (failed) throw OperationFailed(std::string("Ipopt failed: ") + error);
  r.V = out.has_solution ? solution : start;
  Eigen::VectorXd F;
  if (const Eigen::VectorXd* at_solution = problem.residual_at(r.V))
    F = *at_solution;
  else
    hb.residual<double>(r.V, F);
  r.residual_norm = F.allFinite() ? F.cwiseAbs().maxCoeff() : INFINITY;
  r.iterations = out.iterations;
  const bool solved = out.outcome == ROTORAD_IPOPT_SOLVED || out.outcome == ROTORAD_IPOPT_ACCEPTABLE;
  r.converged = solved && std::isfinite(r.residual_norm) && r.residual_norm <= options.limits.tolerance;
  r.message = r.converged ? "converged (" + std::string(out.status) + ")"
                          : std::string(out.status) + " (max |F| = " + std::to_string(r.residual_norm) + ")";
  r.solver_status = out.status;
  r.iteration_limit = out.outcome == ROTORAD_IPOPT_ITERATION_LIMIT;
  r.residual_evaluations = problem.residual_evaluations;
  r.jacobian_evaluations = problem.jacobian_evaluations;
  // the structure detection counts too
  r.model_evaluations = (problem.residual_evaluations + problem.jacobian_evaluations * problem.jacobian_chunks() +
                         problem.gradient_chunks + problem.setup_chunks()) *
                        hb.azimuth_points();
  return r;
}

}  // namespace rotorad::trim
