// cvode_bdf and ida_bdf through librotorad_sundials.so (sim/sundials_plugin.h), opened on the
// first call of the process and kept.
#include "core/plugin_loader.h"
#include "sim/sundials_plugin.h"

#include <dlfcn.h>

namespace rotorad::sim {

namespace {

// PluginUnavailable naming the plugin and every place tried when it cannot be opened.
const SundialsIntegrators& integrators() {
  static const SundialsIntegrators* table = [] {
    const Plugin p =
        open_plugin("librotorad_sundials.so", "the CVODE and IDA integrators, with SUNDIALS", RTLD_NOW | RTLD_LOCAL);
    return reinterpret_cast<rotorad_sundials_integrators_fn>(plugin_symbol(p, "rotorad_sundials_integrators"))();
  }();
  return *table;
}

}  // namespace

OdeSolution cvode_bdf(const OdeRhs& f, double t0, const Eigen::VectorXd& z0, const std::vector<double>& output_times,
                      const RkOptions& options, const OdeJacobian* jacobian) {
  return integrators().cvode_bdf(f, t0, z0, output_times, options, jacobian);
}

OdeSolution ida_bdf(const DaeResidual& F, double t0, const Eigen::VectorXd& y0, const Eigen::VectorXd& yp0,
                    const std::vector<double>& output_times, const RkOptions& options, const DaeJacobian* jacobian) {
  return integrators().ida_bdf(F, t0, y0, yp0, output_times, options, jacobian);
}

}  // namespace rotorad::sim
