// RAII owners of SUNDIALS objects and message helpers shared by sim/cvode_integrator.cpp and
// sim/ida_integrator.cpp (objects are destroyed in reverse order of declaration: the solver
// memory first, then linear solver, matrix, vectors and the context last).
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <type_traits>

namespace rotorad::sim::sundials {

static_assert(sizeof(sunrealtype) == sizeof(double), "SUNDIALS must be built with double precision");

struct ContextDeleter {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(std::remove_pointer_t<N_Vector>* v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(std::remove_pointer_t<SUNMatrix>* A) const { SUNMatDestroy(A); }
};
struct LinSolDeleter {
  void operator()(std::remove_pointer_t<SUNLinearSolver>* LS) const { SUNLinSolFree(LS); }
};
using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter>;

// SUNDIALS' *ReturnFlagName functions return malloc'd strings.
inline std::string owned_name(char* name) {
  std::string s = name ? name : "?";
  std::free(name);
  return s;
}

inline std::string format_time(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", t);
  return buf;
}

}  // namespace rotorad::sim::sundials
