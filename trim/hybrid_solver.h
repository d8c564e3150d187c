// The seed's trim solver: Powell's hybrid method on the harmonic balance's square system.
#pragma once

#include "trim/harmonic_balance.h"
#include "trim/trim_limits.h"

#include <Eigen/Core>

namespace rotorad::trim {

// Powell's hybrid method (MINPACK hybrj, Eigen's HybridNonLinearSolver), the seed's solver,
// with the exact AD Jacobian (use_ad) or central differences, from V0 (default: the initial guess).
// At most limits.max_iterations accepted steps (TrimResult::iterations counts them); reaching the
// limit unconverged says so in the message.
TrimResult solve_hybrid(const HarmonicBalance& hb, bool use_ad, const TrimLimits& limits = {},
                        const Eigen::VectorXd* V0 = nullptr);

}  // namespace rotorad::trim
