#include "analysis/trim.h"

#include "core/units.h"
#include "trim/trim_jacobian.h"

#include "core/case_error.h"
#include "core/input_units.h"
#include "core/layout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotorad::analysis {

namespace {

using units::kRadPerDeg;

void require_unknown(const trim::HarmonicBalance& hb, const std::string& name, const std::string& option) {
  const auto& names = hb.unknown_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw OptionError(option, "\"" + name + "\" is not a trim unknown; the unknowns are " + list);
  }
}

double to_model_units(const trim::HarmonicBalance& hb, const std::string& name, double value) {
  return is_angle_input(name) ? value * kRadPerDeg : value;
}

void add_once(std::vector<int>& v, int i) {
  if (std::find(v.begin(), v.end(), i) == v.end()) v.push_back(i);
}

}  // namespace

void TrimOptions::validate() const {
  trim::TrimLimits{tolerance, max_iterations}.validate();
  if (ipopt_print_level < 0 || ipopt_print_level > 12) throw OptionError("ipopt_print_level", "must be 0 to 12");
  for (const NamedValue& ref : references)
    if (!std::isfinite(ref.value)) throw OptionError("reference", ref.name + ": the value is not finite");
  for (const NamedRange& b : bounds) {
    if (std::isnan(b.lower) || std::isnan(b.upper)) throw OptionError("bound", b.name + ": the bounds are not numbers");
    if (!(b.lower <= b.upper)) throw OptionError("bound", "lower bound above upper for " + b.name);
  }
  if (solver != TrimSolver::kIpopt && (objective != trim::TrimObjective::kNone || !bounds.empty()))
    throw OptionError("objective/bound", "objectives and bounds need the solver ipopt");
}

// The Ipopt options of a trim, names checked against the unknowns, and the checks that the
// selection fits the solver.
trim::TrimRunOptions run_options(const TrimOptions& o, const trim::HarmonicBalance& hb, const std::string& source) {
  o.validate();
  trim::IpoptTrimOptions r;
  r.objective = o.objective;
  r.stick_travel_bounds = o.stick_travel_bounds;
  r.print_level = o.ipopt_print_level;
  r.limits = {o.tolerance, o.max_iterations};
  // one of its own when the caller shares none: a first probe that finds the Jacobian dense gives
  // Ipopt's first Jacobian as well (trim/trim_jacobian.h)
  r.structure_cache = o.structure_cache ? o.structure_cache : std::make_shared<trim::TrimStructureCache>();
  for (const NamedValue& ref : o.references) {
    require_unknown(hb, ref.name, "reference");
    r.reference.emplace_back(ref.name, to_model_units(hb, ref.name, ref.value));
  }
  for (const NamedRange& b : o.bounds) {
    require_unknown(hb, b.name, "bound");
    r.bounds.push_back({b.name, to_model_units(hb, b.name, b.lower), to_model_units(hb, b.name, b.upper)});
  }
  const bool ipopt = o.solver == TrimSolver::kIpopt;
  const int free = trim::free_unknowns(hb, r);
  if (!ipopt && free != hb.equations())
    throw CaseError(source, "trim",
                    "the trim selection has " + std::to_string(free) + " free unknowns and " +
                        std::to_string(hb.equations()) +
                        " equations; the hybrid method needs a square system (use the solver ipopt with an objective)");
  if (free > hb.equations() && o.objective == trim::TrimObjective::kNone)
    throw OptionError("objective", "the trim selection has more free unknowns (" + std::to_string(free) +
                                       ") than equations (" + std::to_string(hb.equations()) +
                                       "): choose the objective power or control-deviation");
  if (free < hb.equations())
    throw CaseError(
        source, "trim",
        "more equations (" + std::to_string(hb.equations()) + ") than free unknowns (" + std::to_string(free) + ")");
  trim::TrimRunOptions run;
  run.solver = o.solver;
  run.limits = r.limits;
  run.ipopt = r;
  return run;
}

void require_point(const TrimSolution& t, const std::string& source) {
  if (t.status == TrimStatus::kNoPoint) throw CaseError(source, "trim", t.summary.message);
}

TrimNotConverged::TrimNotConverged(const TrimSolution& t, const std::string& what_is_missing)
    : OperationFailed("the trim did not converge (" + t.summary.message +
                      (t.summary.message.find(to_string(t.status)) == std::string::npos
                           ? std::string(", ") + to_string(t.status)
                           : std::string()) +
                      "); " + what_is_missing),
      trim(std::make_shared<TrimSolution>(t)) {}

void require_converged(const TrimSolution& t, const std::string& source, const std::string& what_is_missing) {
  require_point(t, source);
  if (!t.converged()) throw TrimNotConverged(t, what_is_missing);
}

void add_rotor_speed_dof(TrimSettings& t) {
  add_once(t.selection.fixed_equations, kPsi);
  add_once(t.selection.fixed_controls, kTorque);
}

void add_rotor_speed_dof(Selection& s) {
  add_once(s.fixed_rate_dofs, kPsi);
  add_once(s.fixed_equations, kPsi);
  add_once(s.fixed_controls, kTorque);
}

std::shared_ptr<trim::HarmonicBalance> harmonic_balance(const Case& c, const Model& model, const TrimOptions& o) {
  TrimSettings settings = c.trim;
  if (o.rotor_speed_dof) add_rotor_speed_dof(settings);
  const trim::FlightCondition flight = flight_condition(o.flight, c.helicopter);
  std::shared_ptr<trim::HarmonicBalance> hb;
  try {
    hb = std::make_shared<trim::HarmonicBalance>(model, settings, flight);
  } catch (const InvalidInput& e) {  // the case's selection does not make a trim
    throw CaseError(c.source, "trim", e.what());
  }
  apply_holds(o.flight, *hb);
  return hb;
}

TrimSolution trim(const Case& c, const Model& model, const TrimOptions& o) {
  const std::shared_ptr<trim::HarmonicBalance> hb = harmonic_balance(c, model, o);
  const trim::TrimRunOptions options = run_options(o, *hb, c.source);
  if (o.initial_unknowns && o.initial_unknowns->size() != hb->unknowns())
    throw OptionError("initial", "the starting point has " + std::to_string(o.initial_unknowns->size()) +
                                     " unknowns, the trim " + std::to_string(hb->unknowns()));
  const Eigen::VectorXd* V0 = o.initial_unknowns ? &*o.initial_unknowns : nullptr;

  TrimSolution s;
  s.solver = o.solver;
  s.tolerance = o.tolerance;
  s.case_name = c.helicopter.name;
  s.flight = o.flight;
  s.objective = o.objective;
  s.settings = hb->settings();
  // (a component that cannot evaluate a state throws OperationFailed itself: core/model.h)
  static_cast<trim::TrimRun&>(s) = trim::run_trim(*hb, options, V0);
  if (s.status != TrimStatus::kNoPoint) s.budget = trim::moment_budget(*hb, s.result.V);
  s.balance = hb;
  return s;
}

}  // namespace rotorad::analysis
