// Trim as a library operation: a case, its model, a flight condition in engineering units and
// the solver's options in; the solved harmonic balance and everything a trim reports out, with
// its status. `rotorad trim`, every operation that starts from a trim (linearize, periodic,
// simulate), every sweep point and the Python module call this.
#pragma once

#include "core/enum_names.h"
#include "core/case.h"
#include "analysis/flight.h"
#include "trim/harmonic_balance.h"
#include "trim/ipopt_trim.h"
#include "trim/moment_budget.h"
#include "trim/trim_run.h"

#include <memory>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

namespace rotorad::analysis {

using trim::TrimSolver;

struct NamedRange {
  std::string name;
  double lower = 0.0, upper = 0.0;  // deg for angles
};

struct TrimOptions {
  FlightSpec flight;
  TrimSolver solver = TrimSolver::kHybridAd;
  trim::TrimObjective objective = trim::TrimObjective::kNone;    // Ipopt only
  std::vector<NamedValue> references;                            // control-deviation reference, deg for angles
  std::vector<NamedRange> bounds;                                // bounds on trim unknowns, deg for angles (Ipopt only)
  bool stick_travel_bounds = true;                               // Ipopt: sticks within 0-100 % of travel
  double tolerance = trim::TrimLimits::kDefaultTolerance;        // max |F| (scaled residuals)
  int max_iterations = trim::TrimLimits::kDefaultMaxIterations;  // Ipopt iterations; hybrid: residual evaluations
  int ipopt_print_level = 0;                                     // 0 (none) to 12
  // A starting point (the unknowns in the harmonic balance's order); default its initial guess.
  std::optional<Eigen::VectorXd> initial_unknowns;
  // Adds the rotor-speed DOF (psi' a state, the shaft-torque equation) with the torque as a
  // control: the trim then balances the torque (simulate's --rotor-speed-dof).
  bool rotor_speed_dof = false;
  // Ipopt: the Jacobian structure by selection (trim/trim_jacobian.h), shared by the trims of one
  // model so that only the first probes it (a sweep sets one for its points); null: every trim probes.
  std::shared_ptr<trim::TrimStructureCache> structure_cache;

  // The checks that need no case (Ceres' Options::IsValid): OptionError naming the option as the
  // Python module's keyword spells it (tolerance, max_iterations, ipopt_print_level, reference,
  // bound, objective). The flight condition is checked against the case (flight_condition).
  void validate() const;
};

using trim::TrimStatus;

// A trim as the operation gives it: the trim layer's outcome (status, the solver's point, its
// summary, the wall time: trim::TrimRun) with the operation's context.
struct TrimSolution : trim::TrimRun {
  TrimSolver solver = TrimSolver::kHybridAd;
  double tolerance = 0.0;
  std::string case_name;
  FlightSpec flight;  // as given (knots, ft/min, deg), holds included
  trim::TrimObjective objective = trim::TrimObjective::kNone;
  // The harmonic balance the trim solved (it refers to the model it was built on, which must
  // outlive it); the operations that start from a trim use it to rebuild X at any azimuth.
  std::shared_ptr<const trim::HarmonicBalance> balance;
  // The settings the trim used (the case's, with the rotor-speed DOF when asked).
  TrimSettings settings;
  // Force and moment about the c.g. of every component, revolution-averaged like the fixed
  // equations (trim/moment_budget.h); empty when the solver returned no point.
  std::optional<trim::MomentBudget> budget;
};

// The harmonic balance of a flight condition with the holds applied (no solve).
std::shared_ptr<trim::HarmonicBalance> harmonic_balance(const Case& c, const Model& model, const TrimOptions& options);

// The solver options of a trim in model units, names checked against the unknowns, and the
// checks that the selection fits the solver (OptionError, or CaseError(source, "trim", ...) for
// the case's selection).
trim::TrimRunOptions run_options(const TrimOptions& options, const trim::HarmonicBalance& hb,
                                 const std::string& source);

// Trims. Throws OptionError for options that do not fit the case (names, bounds, objectives,
// a selection the solver cannot pose); a trim that does not converge is a result with its
// status, not an exception.
TrimSolution trim(const Case& c, const Model& model, const TrimOptions& options);

// A trim whose solver could not start (the selection, the starting point) is an input error:
// CaseError(source, "trim", message).
void require_point(const TrimSolution& trim, const std::string& source);

// OperationFailed (core/case_error.h), here too for the library's users of analysis/.
using rotorad::OperationFailed;

// The error of an operation that starts from a trim that did not converge: the operation gives
// no result (Python's rotorad.TrimNotConverged).
class TrimNotConverged : public OperationFailed {
 public:
  TrimNotConverged(const TrimSolution& trim, const std::string& what_is_missing);
  std::shared_ptr<const TrimSolution> trim;  // the trim as it ended, for reports
};
// require_point, then TrimNotConverged unless converged; `what_is_missing` ends the message:
// "the trim did not converge (MESSAGE); no linear model".
void require_converged(const TrimSolution& trim, const std::string& source, const std::string& what_is_missing);

// The trim settings with the rotor-speed DOF added (fixed equation and control), and the same
// for an integration or linearization selection.
void add_rotor_speed_dof(TrimSettings& trim_settings);
void add_rotor_speed_dof(Selection& selection);

}  // namespace rotorad::analysis

