// Implicit (stiff) time integration with SUNDIALS CVODE, the implicit/stiff option.
//
// Why BDF. The explicit pairs of sim/integrator.h (Dormand-Prince 5(4), Verner 6(5)) choose their
// steps for accuracy only as long as h |lambda| stays inside their stability region (about 3.3
// for Dormand-Prince). The helicopter model has fast, well-damped modes whose eigenvalues are far
// larger than the dynamics of interest: the dynamic-inflow states (Pitt-Peters/Peters-He time
// constants of a fraction of a revolution, lambda ~ -(a few) Omega), blade lag and torsion modes
// with high frequencies, and the rotor-speed/engine loop. Once their transients have died out an
// explicit method still has to resolve them for stability, and its steps are limited by the
// stiffest eigenvalue, not by the tolerance. CVODE's variable-order (1..5) variable-step BDF with
// a Newton iteration is stable for these modes at steps set by the accuracy of the slow motion;
// each step costs a few z' evaluations plus, occasionally, a Jacobian (difference quotients: n
// extra z' evaluations, or the analytic `jacobian` callback) and a dense LU.
//
// BDF orders 3..5 are not A-stable: lightly damped oscillatory modes (eigenvalues near the
// imaginary axis with |Im| large, as rotor flap/lag modes are) can limit the order. CVODE's BDF
// stability-limit detection (CVodeSetStabLimDet) is switched on for that reason.
//
// Mapping of RkOptions:
//   rtol, atol    -> CVodeSStolerances (scalar relative and absolute tolerance; CVODE's local
//                    error test is the weighted RMS norm with weights 1/(rtol |z_i| + atol), the
//                    same form as the explicit pairs' error norm)
//   initial_step  -> CVodeSetInitStep when > 0 (0: CVODE's estimate)
//   max_step      -> CVodeSetMaxStep when > 0 (0: unlimited)
//   max_steps     -> limit on the total number of steps over all outputs (CVodeSetMaxNumSteps is
//                    set to the remaining count before each output; exceeding it is CV_TOO_MUCH_WORK)
//   method        -> ignored (always BDF)
// Outputs: CVode(..., CV_NORMAL) to each output time in turn; CVODE steps past the output time
// and interpolates (its own dense output), so the output grid does not limit its steps. Output
// times equal to t0 return z0. Output times must increase from t0 (std::invalid_argument).
//
// Nonlinear and linear solvers: Newton iteration (SUNDIALS' default nonlinear solver for CVODE)
// with the dense direct linear solver (SUNDenseMatrix + SUNLinSol_Dense). Without `jacobian`,
// CVODE's internal difference-quotient Jacobian df/dz (one z' evaluation per column); with it,
// CVodeSetJacFn: jacobian(t, z, J) must set J (resized by the caller to n x n and zeroed) to
// df/dz at (t, z).
//
// Stats: steps = CVodeGetNumSteps, rejected = CVodeGetNumErrTestFails (local error test
// failures), rhs_evaluations = CVodeGetNumRhsEvals + CVodeGetNumLinRhsEvals (the latter are the
// difference-quotient Jacobian's evaluations; zero with an analytic Jacobian).
//
// Errors: a non-finite z' (NaN/Inf) is reported to CVODE as a recoverable right-hand-side error
// (it retries with a smaller step), or as unrecoverable (CV_RHSFUNC_FAIL, "z' is not finite")
// once it occurs within 1e-12 max(1, |t|) after a time where z' was finite (the trial step has
// shrunk to nothing), so that a singular time stops the integration instead of exhausting
// max_steps; an exception thrown by f or jacobian stops the integration and
// is rethrown unchanged. Any CVODE failure (flag < 0) throws std::runtime_error naming the flag
// (CVodeGetReturnFlagName, e.g. CV_CONV_FAILURE, CV_TOO_MUCH_WORK, CV_FIRST_RHSFUNC_ERR), the
// time reached and CVODE's own message; CVODE prints nothing to stderr. All SUNDIALS objects
// (context, vectors, matrix, linear solver, CVODE memory) are freed on every path.
#pragma once

#include "sim/integrator.h"

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace rotorad::sim {

using OdeJacobian = std::function<void(double t, const Eigen::VectorXd& z, Eigen::MatrixXd& J)>;

OdeSolution cvode_bdf(const OdeRhs& f, double t0, const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                      const RkOptions& options = {}, const OdeJacobian* jacobian = nullptr);

}  // namespace rotorad::sim
