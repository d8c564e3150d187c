// The C interface of librotorad_ipopt.so, the plugin that holds every call into Ipopt (and so
// MUMPS, SCOTCH, BLAS, LAPACK and gfortran), opened by trim/ipopt_trim.cpp on the first Ipopt
// trim (core/plugin_loader.h), so that a process that never trims with Ipopt (`rotorad --help`,
// `info`, `eval`, a hybrid-fd trim) does not map those libraries at start.
//
// The plugin only runs Ipopt on a problem given as callbacks:
//   minimise f(x)  subject to  g_lower <= g(x) <= g_upper,  x_lower <= x <= x_upper,
// with a constraint Jacobian of fixed sparsity (triplets) and no Hessian entries (the caller
// chooses between Ipopt's exact Hessian with no entries, for the square feasibility problem, and
// its limited-memory approximation). Plain C types only, and no exception crosses it.
#pragma once

#include <cstddef>

extern "C" {

// A callback of the problem: 0 when it evaluated `out`, nonzero when it could not (a non-finite
// value, a failed model evaluation), which Ipopt treats as an evaluation error at that point.
typedef int (*rotorad_nlp_fn)(void* ctx, const double* x, double* out);

struct rotorad_nlp {
  int n;                  // unknowns
  int m;                  // constraints
  const double* x_lower;  // n bounds each (-1e19 / 1e19: none)
  const double* x_upper;
  const double* g_lower;  // m bounds each (equal: an equation)
  const double* g_upper;
  const double* x_start;     // n
  int jacobian_nonzeros;     // entries of dg/dx, in the order of the triplets below
  const int* jacobian_rows;  // 0-based
  const int* jacobian_cols;
  void* ctx;                   // handed to every callback
  rotorad_nlp_fn objective;    // out: 1 value
  rotorad_nlp_fn gradient;     // out: n values
  rotorad_nlp_fn constraints;  // out: m values
  rotorad_nlp_fn jacobian;     // out: jacobian_nonzeros values
};

struct rotorad_ipopt_options {
  int limited_memory_hessian;  // 0: exact Hessian with no entries (the feasibility problem)
  int monotone_barrier;        // 1: mu_strategy monotone, 0: adaptive
  double tolerance;            // tol, constr_viol_tol and acceptable_constr_viol_tol
  int max_iterations;
  int print_level;     // Ipopt's own output (0: none)
  int openmp_threads;  // MUMPS's OpenMP threads for this call (0: leave as they are)
};

enum rotorad_ipopt_outcome {
  ROTORAD_IPOPT_SOLVED = 0,           // Solve_Succeeded
  ROTORAD_IPOPT_ACCEPTABLE = 1,       // Solved_To_Acceptable_Level
  ROTORAD_IPOPT_ITERATION_LIMIT = 2,  // Maximum_Iterations_Exceeded
  ROTORAD_IPOPT_FAILED = 3,           // any other return, or Ipopt not initialised
};

struct rotorad_ipopt_result {
  int outcome;       // rotorad_ipopt_outcome
  int iterations;    // Ipopt's iteration count
  int has_solution;  // x_solution holds Ipopt's final iterate
  char status[128];  // what Ipopt returned, in words
};

// Runs Ipopt on `nlp`; writes the final iterate to x_solution (n values) when has_solution.
// Returns 0, or nonzero with the reason in `error` (at most error_size bytes, NUL-terminated)
// when Ipopt threw (no result then).
int rotorad_ipopt_solve(const rotorad_nlp* nlp, const rotorad_ipopt_options* options, double* x_solution,
                        rotorad_ipopt_result* result, char* error, size_t error_size);

// Ipopt's version, e.g. "3.11.9".
const char* rotorad_ipopt_version(void);

}  // extern "C"
