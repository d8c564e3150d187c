// Implicit integration of F(t, y, y') = 0 with SUNDIALS IDA (variable-order BDF, Newton with a
// dense direct solver): the alternative of integrating the model's implicit form
// E(q'', q', q, x', x, u) = 0 directly, without forming the mass matrix at every right-hand side
// (sim/implicit_form.h writes the helicopter in this form).
//
// The iteration matrix is dF/dy + cj dF/dy' (cj is IDA's scalar from the BDF formula); with
// `jacobian` it is exact (the helicopter: AD), otherwise IDA's difference quotients. y'(t0) must
// be consistent with y(t0) (F = 0); no IDACalcIC is run. Options as cvode_bdf: rtol and atol
// (IDASStolerances), initial_step, max_step, max_steps; outputs by IDASolve(..., IDA_NORMAL) to
// each output time, IDA's own interpolation between steps. Stats: steps, error-test failures as
// rejected, residual evaluations. A non-finite residual is recoverable (IDA retries with a smaller
// step); IDA failures throw std::runtime_error naming the flag, the time and IDA's message;
// exceptions from F or jacobian are rethrown. All SUNDIALS objects are freed on every path.
#pragma once

#include "sim/integrator.h"

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace rotorad::sim {

using DaeResidual =
    std::function<void(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& F)>;
// J = dF/dy + cj dF/dy' at (t, y, y'), n x n (resized and zeroed by the caller).
using DaeJacobian =
    std::function<void(double t, double cj, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::MatrixXd& J)>;

OdeSolution ida_bdf(const DaeResidual& F, double t0, const Eigen::VectorXd& y0, const Eigen::VectorXd& yp0,
                    const std::vector<double>& output_times, const RkOptions& options = {},
                    const DaeJacobian* jacobian = nullptr);

}  // namespace rotorad::sim
