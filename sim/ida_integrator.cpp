#include "sim/ida_integrator.h"
#include "core/case_error.h"
#include "sim/sundials_plugin.h"
#include "sim/sundials_support.h"

#include <ida/ida.h>
#include <ida/ida_ls.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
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

struct IdaDeleter {
  void operator()(void* mem) const { IDAFree(&mem); }
};

std::string flag_name(int flag) { return owned_name(IDAGetReturnFlagName(flag)); }

struct UserData {
  const DaeResidual* F = nullptr;
  const DaeJacobian* jacobian = nullptr;
  Eigen::Index n = 0;
  Eigen::VectorXd y, yp, r;
  Eigen::MatrixXd J;
  std::exception_ptr exception;
  std::string message;
};

int residual_callback(sunrealtype t, N_Vector y, N_Vector yp, N_Vector rr, void* user_data) {
  auto* d = static_cast<UserData*>(user_data);
  try {
    d->y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), d->n);
    d->yp = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yp), d->n);
    d->r.setZero(d->n);
    (*d->F)(t, d->y, d->yp, d->r);
    if (d->r.size() != d->n) throw std::runtime_error("ida_bdf: the residual has the wrong size");
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(rr), d->n) = d->r;
    return d->r.allFinite() ? 0 : 1;  // not finite: recoverable, IDA retries with a smaller step
  } catch (...) {
    d->exception = std::current_exception();
    return -1;
  }
}

int jacobian_callback(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector /*rr*/, SUNMatrix Jac,
                      void* user_data, N_Vector, N_Vector, N_Vector) {
  auto* d = static_cast<UserData*>(user_data);
  try {
    d->y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), d->n);
    d->yp = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yp), d->n);
    d->J.setZero(d->n, d->n);
    (*d->jacobian)(t, cj, d->y, d->yp, d->J);
    if (d->J.rows() != d->n || d->J.cols() != d->n)
      throw std::runtime_error("ida_bdf: the Jacobian has the wrong size");
    Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(Jac), d->n, d->n) = d->J;  // column-major, as Eigen
    return d->J.allFinite() ? 0 : 1;
  } catch (...) {
    d->exception = std::current_exception();
    return -1;
  }
}

void error_handler(int, const char* module, const char* function, char* msg, void* user_data) {
  auto* d = static_cast<UserData*>(user_data);
  d->message = std::string(module ? module : "") + "::" + (function ? function : "") + ": " + (msg ? msg : "");
}

}  // namespace

namespace sundials_plugin {

OdeSolution ida_bdf(const DaeResidual& F, double t0, const Eigen::VectorXd& y0, const Eigen::VectorXd& yp0,
                    const std::vector<double>& output_times, const RkOptions& options, const DaeJacobian* jacobian) {
  if (!(options.rtol > 0.0) || !(options.atol >= 0.0))
    throw std::invalid_argument("ida_bdf: tolerances must be positive");
  for (std::size_t i = 0; i < output_times.size(); ++i)
    if (!(output_times[i] >= t0) || (i > 0 && output_times[i] < output_times[i - 1]))
      throw std::invalid_argument("ida_bdf: output times must increase from t0");
  if (y0.size() == 0 || yp0.size() != y0.size()) throw std::invalid_argument("ida_bdf: y0 and y'0 must have one size");
  if (!y0.allFinite() || !yp0.allFinite()) throw std::invalid_argument("ida_bdf: y0 or y'0 is not finite");

  OdeSolution sol;
  std::size_t next_out = 0;
  while (next_out < output_times.size() && output_times[next_out] <= t0) {
    sol.t.push_back(output_times[next_out++]);
    sol.z.push_back(y0);
  }
  if (next_out == output_times.size()) return sol;

  UserData data;
  data.F = &F;
  data.jacobian = (jacobian && *jacobian) ? jacobian : nullptr;
  data.n = y0.size();
  const auto n = static_cast<sunindextype>(y0.size());
  auto check = [&](int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string("ida_bdf: ") + what + " failed (" + flag_name(flag) + ")");
  };

  SUNContext raw_ctx = nullptr;
  if (SUNContext_Create(nullptr, &raw_ctx) != 0 || !raw_ctx)
    throw std::runtime_error("ida_bdf: SUNContext_Create failed");
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx(raw_ctx);
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y(N_VNew_Serial(n, ctx.get()));
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> yp(N_VNew_Serial(n, ctx.get()));
  if (!y || !yp) throw std::runtime_error("ida_bdf: N_VNew_Serial failed");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y.get()), data.n) = y0;
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(yp.get()), data.n) = yp0;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> A(SUNDenseMatrix(n, n, ctx.get()));
  if (!A) throw std::runtime_error("ida_bdf: SUNDenseMatrix failed");
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter> LS(
      SUNLinSol_Dense(y.get(), A.get(), ctx.get()));
  if (!LS) throw std::runtime_error("ida_bdf: SUNLinSol_Dense failed");
  std::unique_ptr<void, IdaDeleter> mem(IDACreate(ctx.get()));
  if (!mem) throw std::runtime_error("ida_bdf: IDACreate failed");
  void* ida = mem.get();
  check(IDASetErrHandlerFn(ida, error_handler, &data), "IDASetErrHandlerFn");
  check(IDAInit(ida, residual_callback, t0, y.get(), yp.get()), "IDAInit");
  check(IDASetUserData(ida, &data), "IDASetUserData");
  check(IDASStolerances(ida, options.rtol, options.atol), "IDASStolerances");
  check(IDASetLinearSolver(ida, LS.get(), A.get()), "IDASetLinearSolver");
  if (data.jacobian) check(IDASetJacFn(ida, jacobian_callback), "IDASetJacFn");
  if (options.initial_step > 0.0) check(IDASetInitStep(ida, options.initial_step), "IDASetInitStep");
  if (options.max_step > 0.0) check(IDASetMaxStep(ida, options.max_step), "IDASetMaxStep");

  const long max_steps = options.max_steps > 0 ? options.max_steps : 10000000;
  sunrealtype t = t0;
  for (; next_out < output_times.size(); ++next_out) {
    const double tout = output_times[next_out];
    long nst = 0;
    IDAGetNumSteps(ida, &nst);
    if (nst >= max_steps)
      throw OperationFailed("ida_bdf: IDA_TOO_MUCH_WORK: more than max_steps steps at t = " + format_time(t));
    check(IDASetMaxNumSteps(ida, max_steps - nst), "IDASetMaxNumSteps");
    data.message.clear();
    const int flag = IDASolve(ida, tout, &t, y.get(), yp.get(), IDA_NORMAL);
    if (data.exception) std::rethrow_exception(data.exception);
    if (flag < 0) {
      std::string what = "ida_bdf: " + flag_name(flag) + " at t = " + format_time(t);
      if (!data.message.empty()) what += " (" + data.message + ")";
      throw OperationFailed(what);
    }
    Eigen::Map<const Eigen::VectorXd> z(N_VGetArrayPointer(y.get()), data.n);
    if (!z.allFinite()) throw OperationFailed("ida_bdf: the solution is not finite at t = " + format_time(t));
    sol.t.push_back(tout);
    sol.z.emplace_back(z);
  }
  long nst = 0, nre = 0, nreLS = 0, netf = 0;
  IDAGetNumSteps(ida, &nst);
  IDAGetNumResEvals(ida, &nre);
  IDAGetNumLinResEvals(ida, &nreLS);
  IDAGetNumErrTestFails(ida, &netf);
  sol.stats.steps = nst;
  sol.stats.rhs_evaluations = nre + nreLS;
  sol.stats.rejected = netf;
  return sol;
}

}  // namespace sundials_plugin

}  // namespace rotorad::sim
