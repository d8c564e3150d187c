// librotorad_ipopt.so: Ipopt behind the C interface of trim/ipopt_plugin.h. The problem (the
// harmonic-balance trim, trim/ipopt_trim.cpp) stays in the caller; this object adapts its
// callbacks to Ipopt's TNLP and sets Ipopt's options.
#include "trim/ipopt_plugin.h"
#include "core/plugin_loader.h"

#include <IpIpoptApplication.hpp>
#include <IpoptConfig.h>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <sstream>
#ifdef ROTORAD_HAVE_OPENMP
#include <omp.h>
#endif

namespace {

using Ipopt::Index;
using Ipopt::Number;

// Limits the OpenMP threads of the parallel regions started from this thread (MUMPS's) while
// alive, and restores the previous limit afterwards; 0: no change.
class OpenMpThreadLimit {
 public:
  explicit OpenMpThreadLimit(int threads) {
#ifdef ROTORAD_HAVE_OPENMP
    if (threads > 0) {
      saved_ = omp_get_max_threads();
      omp_set_num_threads(threads);
    }
#else
    (void)threads;
#endif
  }
  ~OpenMpThreadLimit() {
#ifdef ROTORAD_HAVE_OPENMP
    if (saved_ > 0) omp_set_num_threads(saved_);
#endif
  }
  OpenMpThreadLimit(const OpenMpThreadLimit&) = delete;
  OpenMpThreadLimit& operator=(const OpenMpThreadLimit&) = delete;

 private:
  int saved_ = 0;
};

// The problem of the callbacks as Ipopt's TNLP.
class CallbackNlp : public Ipopt::TNLP {
 public:
  explicit CallbackNlp(const rotorad_nlp& p) : p_(p) {}

  bool has_solution = false;
  double* solution = nullptr;  // the caller's n values

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = p_.n;
    m = p_.m;
    nnz_jac = p_.jacobian_nonzeros;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    std::copy(p_.x_lower, p_.x_lower + n, x_l);
    std::copy(p_.x_upper, p_.x_upper + n, x_u);
    std::copy(p_.g_lower, p_.g_lower + m, g_l);
    std::copy(p_.g_upper, p_.g_upper + m, g_u);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x) std::copy(p_.x_start, p_.x_start + n, x);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override { return p_.objective(p_.ctx, x, &f) == 0; }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override { return p_.gradient(p_.ctx, x, grad) == 0; }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override { return p_.constraints(p_.ctx, x, g) == 0; }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* row, Index* col, Number* values) override {
    if (!values) {  // the structure, once
      std::copy(p_.jacobian_rows, p_.jacobian_rows + nele, row);
      std::copy(p_.jacobian_cols, p_.jacobian_cols + nele, col);
      return nele == p_.jacobian_nonzeros;
    }
    return p_.jacobian(p_.ctx, x, values) == 0;
  }

  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*, Index*, Number*) override {
    return true;  // nnz_h = 0 (asked only with the exact-Hessian option): no entries
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    if (!x || !solution) return;
    std::copy(x, x + n, solution);
    has_solution = true;
  }

 private:
  rotorad_nlp p_;
};

const char* status_text(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "solved";
    case Ipopt::Solved_To_Acceptable_Level: return "solved to the acceptable level";
    case Ipopt::Infeasible_Problem_Detected: return "Ipopt: the equations appear infeasible";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Ipopt: search direction too small";
    case Ipopt::Diverging_Iterates: return "Ipopt: diverging iterates";
    case Ipopt::Maximum_Iterations_Exceeded: return "Ipopt: maximum iterations exceeded";
    case Ipopt::Restoration_Failed: return "Ipopt: restoration phase failed";
    case Ipopt::Error_In_Step_Computation: return "Ipopt: error in step computation";
    case Ipopt::Invalid_Number_Detected: return "Ipopt: the model returned a non-finite value";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Ipopt: more equations than unknowns";
    default: return "Ipopt: failed";
  }
}

void set_text(char* buffer, size_t size, const char* text) {
  if (buffer && size > 0) std::snprintf(buffer, size, "%s", text);
}

int solve(const rotorad_nlp& nlp, const rotorad_ipopt_options& o, double* x_solution, rotorad_ipopt_result& r) {
  const OpenMpThreadLimit threads(o.openmp_threads);
  Ipopt::SmartPtr<CallbackNlp> problem = new CallbackNlp(nlp);
  problem->solution = x_solution;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", o.print_level);
  app->Options()->SetStringValue("hessian_approximation", o.limited_memory_hessian ? "limited-memory" : "exact");
  app->Options()->SetStringValue("nlp_scaling_method", "none");  // the caller scales its problem
  app->Options()->SetStringValue("mu_strategy", o.monotone_barrier ? "monotone" : "adaptive");
  app->Options()->SetNumericValue("tol", o.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", o.tolerance);
  app->Options()->SetNumericValue("acceptable_constr_viol_tol", o.tolerance);
  app->Options()->SetIntegerValue("max_iter", o.max_iterations);
  // Initialize() would read an ipopt.opt from the working directory, a hidden input that could
  // change a trim (max_iter 0 reports NOT CONVERGED) or print Ipopt's log into rotorad's --json
  // output: the options are the ones set above, read from no file.
  std::istringstream no_option_file;
  if (app->Initialize(no_option_file) != Ipopt::Solve_Succeeded) {
    r.outcome = ROTORAD_IPOPT_FAILED;
    set_text(r.status, sizeof r.status, "Ipopt could not be initialised");
    return 0;
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(problem)));
  r.has_solution = problem->has_solution ? 1 : 0;
  r.iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
  r.outcome = status == Ipopt::Solve_Succeeded               ? ROTORAD_IPOPT_SOLVED
              : status == Ipopt::Solved_To_Acceptable_Level  ? ROTORAD_IPOPT_ACCEPTABLE
              : status == Ipopt::Maximum_Iterations_Exceeded ? ROTORAD_IPOPT_ITERATION_LIMIT
                                                             : ROTORAD_IPOPT_FAILED;
  set_text(r.status, sizeof r.status, status_text(status));
  return 0;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int rotorad_ipopt_solve(const rotorad_nlp* nlp,
                                                               const rotorad_ipopt_options* options, double* x_solution,
                                                               rotorad_ipopt_result* result, char* error,
                                                               size_t error_size) {
  if (!nlp || !options || !result) {
    set_text(error, error_size, "null argument");
    return 1;
  }
  *result = rotorad_ipopt_result{};
  try {
    return solve(*nlp, *options, x_solution, *result);
  } catch (const std::exception& e) {
    set_text(error, error_size, e.what());
  } catch (...) {
    set_text(error, error_size, "Ipopt threw an exception");
  }
  return 1;
}

__attribute__((visibility("default"))) const char* rotorad_ipopt_version(void) { return IPOPT_VERSION; }

__attribute__((visibility("default"))) const char* rotorad_plugin_abi(void) { return rotorad::kPluginAbi; }

}  // extern "C"
