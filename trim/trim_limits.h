// A trim's convergence test and iteration limit, shared by every solver (trim/hybrid_solver.h,
// trim/ipopt_trim.h) and the library's options.
#pragma once

#include "core/case_error.h"

#include <cmath>

namespace rotorad::trim {

// The convergence test and iteration limit of a trim: the one set of defaults every solver, the
// library's TrimOptions, the command line and the Python module start from.
struct TrimLimits {
  static constexpr double kDefaultTolerance = 1e-9;
  static constexpr int kDefaultMaxIterations = 400;
  double tolerance = kDefaultTolerance;        // converged when max |F| (scaled residuals) <= tolerance
  int max_iterations = kDefaultMaxIterations;  // Ipopt iterations; hybrid: accepted steps
  // OptionError naming "tolerance" (not a finite number > 0) or "max_iterations" (< 1).
  void validate() const {
    if (!(tolerance > 0.0) || !std::isfinite(tolerance)) throw OptionError("tolerance", "must be a finite number > 0");
    if (max_iterations < 1) throw OptionError("max_iterations", "must be >= 1");
  }
};

}  // namespace rotorad::trim
