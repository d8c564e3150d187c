// The interface of librotorad_sundials.so, the plugin that holds every call into SUNDIALS (CVODE
// and IDA), opened by sim/sundials_integrators.cpp on the first cvode_bdf or ida_bdf of the
// process (core/plugin_loader.h), so that a process that never integrates with them (`rotorad
// --help`, `trim`, a Dormand-Prince simulation) does not map SUNDIALS's libraries at start
// (about 0.3 ms of every start-up, benchmarks/RESULTS.md "Start-up").
//
// Unlike the Ipopt and ColPack plugins this one hands C++ functions across: it is built with the
// same compiler, flags and headers as the rest of rotorad and its ABI string is checked at open,
// so the types (Eigen vectors, std::function, OdeSolution) are the caller's own. Exceptions cross
// it as they would between two translation units: the integrators' own are standard-library
// types, and a callback's exception is rethrown by std::rethrow_exception, the same object.
#pragma once

#include "sim/cvode_integrator.h"
#include "sim/ida_integrator.h"

namespace rotorad::sim {

struct SundialsIntegrators {
  OdeSolution (*cvode_bdf)(const OdeRhs& f, double t0, const Eigen::VectorXd& z0,
                           const std::vector<double>& output_times, const RkOptions& options,
                           const OdeJacobian* jacobian);
  OdeSolution (*ida_bdf)(const DaeResidual& F, double t0, const Eigen::VectorXd& y0, const Eigen::VectorXd& yp0,
                         const std::vector<double>& output_times, const RkOptions& options,
                         const DaeJacobian* jacobian);
};

// The plugin's implementations (sim/cvode_integrator.cpp, sim/ida_integrator.cpp), compiled into
// it only.
namespace sundials_plugin {
OdeSolution cvode_bdf(const OdeRhs& f, double t0, const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                      const RkOptions& options, const OdeJacobian* jacobian);
OdeSolution ida_bdf(const DaeResidual& F, double t0, const Eigen::VectorXd& y0, const Eigen::VectorXd& yp0,
                    const std::vector<double>& output_times, const RkOptions& options, const DaeJacobian* jacobian);
}  // namespace sundials_plugin

}  // namespace rotorad::sim

extern "C" {
// The plugin's integrators (never null).
typedef const rotorad::sim::SundialsIntegrators* (*rotorad_sundials_integrators_fn)(void);
}
