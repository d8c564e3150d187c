#include "sim/cvode_integrator.h"
#include "core/case_error.h"
#include "sim/sundials_plugin.h"
#include "sim/sundials_support.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace rotorad::sim {
namespace {

using sundials::ContextDeleter;
using sundials::format_time;
using sundials::LinSolDeleter;
using sundials::MatrixDeleter;
using sundials::owned_name;
using sundials::VectorDeleter;

struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

std::string flag_name(int flag) { return owned_name(CVodeGetReturnFlagName(flag)); }
std::string ls_flag_name(int flag) { return owned_name(CVodeGetLinReturnFlagName(flag)); }

struct UserData {
  const OdeRhs* f = nullptr;
  const OdeJacobian* jacobian = nullptr;
  Eigen::Index n = 0;
  Eigen::VectorXd z, dz;  // work space: CVODE's vectors copied in and out
  Eigen::MatrixXd J;
  double t_finite = -std::numeric_limits<double>::infinity();  // latest t with a finite z'
  std::string rhs_failure;       // why f failed unrecoverably (non-finite z' at a vanishing step)
  std::exception_ptr exception;  // thrown by f or jacobian; rethrown after CVode returns
  std::string message;           // CVODE's last error message
};

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* d = static_cast<UserData*>(user_data);
  try {
    d->z = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), d->n);
    d->dz.setZero(d->n);
    (*d->f)(t, d->z, d->dz);
    if (d->dz.size() != d->n) throw std::runtime_error("cvode_bdf: f returned z' of the wrong size");
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), d->n) = d->dz;
    if (d->dz.allFinite()) {
      d->t_finite = std::max(d->t_finite, double(t));
      return 0;
    }
    // Not finite: recoverable (CVODE retries with a smaller step), unless z' was finite at most
    // 1e-12 max(1, |t|) before t: the step has shrunk to nothing and CVODE would otherwise creep
    // towards the singular time until it runs out of steps. Before any finite z' (CVODE's first
    // call) it stays recoverable: CV_FIRST_RHSFUNC_ERR.
    if (t > d->t_finite && t - d->t_finite <= 1e-12 * std::max(1.0, std::abs(double(t)))) {
      d->rhs_failure =
          "z' is not finite at t = " + format_time(t) + " but finite " + format_time(t - d->t_finite) + " earlier";
      return -1;
    }
    return 1;
  } catch (...) {
    d->exception = std::current_exception();
    return -1;  // unrecoverable
  }
}

int jacobian_callback(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix Jac, void* user_data, N_Vector, N_Vector,
                      N_Vector) {
  auto* d = static_cast<UserData*>(user_data);
  try {
    d->z = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), d->n);
    d->J.setZero(d->n, d->n);
    (*d->jacobian)(t, d->z, d->J);
    if (d->J.rows() != d->n || d->J.cols() != d->n)
      throw std::runtime_error("cvode_bdf: the Jacobian function returned a matrix of the wrong size");
    // SUNDenseMatrix data are column-major with leading dimension M = n, as Eigen's default.
    Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(Jac), d->n, d->n) = d->J;
    return d->J.allFinite() ? 0 : 1;
  } catch (...) {
    d->exception = std::current_exception();
    return -1;
  }
}

void error_handler(int /*error_code*/, const char* module, const char* function, char* msg, void* user_data) {
  auto* d = static_cast<UserData*>(user_data);
  d->message = std::string(module ? module : "") + "::" + (function ? function : "") + ": " + (msg ? msg : "");
}

}  // namespace

namespace sundials_plugin {

OdeSolution cvode_bdf(const OdeRhs& f, double t0, const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                      const RkOptions& options, const OdeJacobian* jacobian) {
  if (!(options.rtol > 0.0) || !(options.atol >= 0.0))
    throw std::invalid_argument("cvode_bdf: tolerances must be positive");
  for (std::size_t i = 0; i < output_times.size(); ++i)
    if (!(output_times[i] >= t0) || (i > 0 && output_times[i] < output_times[i - 1]))
      throw std::invalid_argument("cvode_bdf: output times must increase from t0");
  if (z0.size() == 0) throw std::invalid_argument("cvode_bdf: empty state");
  if (!z0.allFinite()) throw std::invalid_argument("cvode_bdf: z0 is not finite");

  OdeSolution sol;
  std::size_t next_out = 0;
  while (next_out < output_times.size() && output_times[next_out] <= t0) {
    sol.t.push_back(output_times[next_out++]);
    sol.z.push_back(z0);
  }
  if (next_out == output_times.size()) return sol;

  UserData data;
  data.f = &f;
  data.jacobian = (jacobian && *jacobian) ? jacobian : nullptr;
  data.n = z0.size();
  const auto n = static_cast<sunindextype>(z0.size());

  auto setup_failure = [](const char* what, const std::string& name) {
    return std::runtime_error(std::string("cvode_bdf: ") + what + " failed (" + name + ")");
  };
  auto check = [&](int flag, const char* what) {
    if (flag < 0) throw setup_failure(what, flag_name(flag));
  };
  auto check_ls = [&](int flag, const char* what) {
    if (flag < 0) throw setup_failure(what, ls_flag_name(flag));
  };

  SUNContext raw_ctx = nullptr;
  if (SUNContext_Create(nullptr, &raw_ctx) != 0 || !raw_ctx)
    throw std::runtime_error("cvode_bdf: SUNContext_Create failed");
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx(raw_ctx);

  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y(N_VNew_Serial(n, ctx.get()));
  if (!y) throw std::runtime_error("cvode_bdf: N_VNew_Serial failed");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y.get()), data.n) = z0;

  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> A(SUNDenseMatrix(n, n, ctx.get()));
  if (!A) throw std::runtime_error("cvode_bdf: SUNDenseMatrix failed");
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter> LS(
      SUNLinSol_Dense(y.get(), A.get(), ctx.get()));
  if (!LS) throw std::runtime_error("cvode_bdf: SUNLinSol_Dense failed");

  std::unique_ptr<void, CvodeDeleter> mem(CVodeCreate(CV_BDF, ctx.get()));
  if (!mem) throw std::runtime_error("cvode_bdf: CVodeCreate failed");
  void* cv = mem.get();
  check(CVodeSetErrHandlerFn(cv, error_handler, &data), "CVodeSetErrHandlerFn");
  check(CVodeInit(cv, rhs_callback, t0, y.get()), "CVodeInit");
  check(CVodeSetUserData(cv, &data), "CVodeSetUserData");
  check(CVodeSStolerances(cv, options.rtol, options.atol), "CVodeSStolerances");
  check_ls(CVodeSetLinearSolver(cv, LS.get(), A.get()), "CVodeSetLinearSolver");
  if (data.jacobian) check_ls(CVodeSetJacFn(cv, jacobian_callback), "CVodeSetJacFn");
  check(CVodeSetStabLimDet(cv, SUNTRUE), "CVodeSetStabLimDet");
  if (options.initial_step > 0.0) check(CVodeSetInitStep(cv, options.initial_step), "CVodeSetInitStep");
  if (options.max_step > 0.0) check(CVodeSetMaxStep(cv, options.max_step), "CVodeSetMaxStep");
  // Silence the "t + h = t" warnings (they are reported through the error handler anyway).
  check(CVodeSetMaxHnilWarns(cv, -1), "CVodeSetMaxHnilWarns");

  auto fill_stats = [&] {
    long nst = 0, nfe = 0, nfels = 0, netf = 0;
    CVodeGetNumSteps(cv, &nst);
    CVodeGetNumRhsEvals(cv, &nfe);
    CVodeGetNumLinRhsEvals(cv, &nfels);
    CVodeGetNumErrTestFails(cv, &netf);
    sol.stats.steps = nst;
    sol.stats.rhs_evaluations = nfe + nfels;
    sol.stats.rejected = netf;
  };

  const long max_steps = options.max_steps > 0 ? options.max_steps : 10000000;
  sunrealtype t = t0;
  for (; next_out < output_times.size(); ++next_out) {
    const double tout = output_times[next_out];
    long nst = 0;
    CVodeGetNumSteps(cv, &nst);
    if (nst >= max_steps)
      throw OperationFailed("cvode_bdf: CV_TOO_MUCH_WORK: more than max_steps steps at t = " + format_time(t));
    check(CVodeSetMaxNumSteps(cv, max_steps - nst), "CVodeSetMaxNumSteps");
    data.message.clear();
    const int flag = CVode(cv, tout, y.get(), &t, CV_NORMAL);
    if (data.exception) std::rethrow_exception(data.exception);
    if (flag < 0) {
      std::string what = "cvode_bdf: " + flag_name(flag) + " at t = " + format_time(t);
      if (!data.rhs_failure.empty()) what += ": " + data.rhs_failure;
      if (!data.message.empty()) what += " (" + data.message + ")";
      throw OperationFailed(what);
    }
    Eigen::Map<const Eigen::VectorXd> z(N_VGetArrayPointer(y.get()), data.n);
    if (!z.allFinite()) throw OperationFailed("cvode_bdf: the solution is not finite at t = " + format_time(t));
    sol.t.push_back(tout);
    sol.z.emplace_back(z);
  }
  fill_stats();
  return sol;
}

}  // namespace sundials_plugin

}  // namespace rotorad::sim
