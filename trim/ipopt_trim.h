// The harmonic-balance trim posed for Ipopt (interior point, Debian coinor-libipopt-dev):
//
//   minimise   f(V)                 (zero: the seed's square feasibility problem, the default)
//   subject to F(V) = 0             (eq. 214, scaled as in HarmonicBalance)
//              0 <= s(V) <= 100     (stick positions in percent of travel, when the case has a
//                                    mixer; linear in the controls)
//              lo <= V_i <= hi      (optional bounds on named unknowns)
//
// with the exact sparse constraint Jacobian of trim/trim_jacobian.h and a limited-memory
// quasi-Newton Hessian of the Lagrangian. When the selection has more unknowns than equations
// (for example the stabilator incidence or the heading freed as well), the objective picks one
// of the many trims: minimum main-rotor power, or minimum weighted distance of the controls
// from a reference point. The seed's Powell-hybrid solver cannot pose either.
#pragma once

#include "core/enum_names.h"
#include "trim/harmonic_balance.h"
#include "trim/trim_limits.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rotorad::trim {

class TrimStructureCache;  // trim/trim_jacobian.h

enum class TrimObjective { kNone, kMinimumPower, kMinimumControlDeviation };

struct UnknownBound {
  std::string name;  // an unknown of the trim (HarmonicBalance::unknown_names)
  double lower = -1e19, upper = 1e19;
};

struct IpoptTrimOptions {
  TrimObjective objective = TrimObjective::kNone;
  // Reference controls for kMinimumControlDeviation (unknown name, value in rad); controls not
  // listed are referred to the starting point.
  std::vector<std::pair<std::string, double>> reference;
  bool stick_travel_bounds = true;  // 0..100 % of travel when the case has a mixer
  std::vector<UnknownBound> bounds;
  TrimLimits limits;    // tolerance on max |F| (scaled) and on the optimality error
  int print_level = 0;  // Ipopt's own output (0: none)
  // The feasibility problem (no objective) is solved without a Hessian (Newton's step on F = 0);
  // true: with the L-BFGS approximation the objectives use (for comparison).
  bool limited_memory_hessian = false;
  // Feasibility problem only: at an iterate whose residual already meets `tolerance`, Ipopt asks
  // for the Jacobian only to test its dual infeasibility J^T y, whose multipliers y vanish there
  // (no objective); the previous iterate's Jacobian is handed over instead of a new one, once in
  // a row (a second request in a row gets a fresh one). The solution and the convergence test on
  // max |F| are unchanged; it saves the last of Ipopt's Jacobians. false: always fresh.
  bool reuse_jacobian_at_trim = true;
  // The Jacobian's sparsity structure by selection (trim/trim_jacobian.h): trims of one model that
  // share a cache probe the structure once; null probes at every solve.
  std::shared_ptr<TrimStructureCache> structure_cache;
};

// Solves from V0 (default: the harmonic balance's initial guess). Throws InvalidInput
// for options that name unknown variables. Ipopt itself runs in the plugin librotorad_ipopt.so
// (trim/ipopt_plugin.h), opened on the first call: PluginUnavailable (core/plugin_loader.h) naming
// it and every place tried when it cannot be opened; OperationFailed when Ipopt fails.
TrimResult solve_ipopt(const HarmonicBalance& hb, const IpoptTrimOptions& options, const Eigen::VectorXd* V0 = nullptr);

// Opens librotorad_ipopt.so (and librotorad_colpack.so, ad/colpack_plugin.h) now (solve_ipopt
// otherwise opens them on its first call), e.g. before a sweep forks its workers, so that they
// inherit one mapping instead of each opening it.
// PluginUnavailable when it cannot be opened.
void load_ipopt();

// Unknowns not fixed by a bound with lower == upper.
int free_unknowns(const HarmonicBalance& hb, const IpoptTrimOptions& options);

}  // namespace rotorad::trim

namespace rotorad {

template <>
struct EnumNames<trim::TrimObjective> {
  static constexpr const char* option = "objective";
  static constexpr std::array<EnumName<trim::TrimObjective>, 3> names{
      {{trim::TrimObjective::kNone, "none"},
       {trim::TrimObjective::kMinimumPower, "power"},
       {trim::TrimObjective::kMinimumControlDeviation, "control-deviation"}}};
};

}  // namespace rotorad
