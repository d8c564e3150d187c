// The first-order state layout of a selection (a case's [linearization] or [integration]
// table), shared by the linearizer and the simulator: which entries of X are displacement
// states q, rate states v (with their accelerations a), augmented states x (with their rates
// xd) and inputs u, and which entries of E are the equations, one per rate and augmented state.
#pragma once

#include "core/case_error.h"

#include "core/layout.h"
#include "core/selection.h"

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorad::linear {

struct StateSelection {
  std::vector<int> q, v, a, x, xd, u;  // X indices
  std::vector<int> equations;          // E indices
  std::vector<int> q_in_v;             // position in v of each displacement's rate

  int size() const { return static_cast<int>(q.size() + v.size() + x.size()); }
  // X indices of z = [q, v, x].
  std::vector<int> states() const;
  // X indices of the solved accelerations: a, then xd.
  std::vector<int> accelerations() const;
};

struct StateSelectionRules {
  // R_m positions as displacement states (the simulation integrates them; nothing in the
  // flight dynamics depends on them, so a linear model refuses them).
  bool allow_positions = false;
  // With the rotor-speed DOF (psi in fixed_rate_dofs), psi itself becomes a displacement state;
  // otherwise psi in fixed_dofs is refused.
  bool psi_with_its_rate = false;
};

// A selected DOF without inertia: the mass matrix of the selected equations is singular (e.g.
// torsion selected for a blade with zero torsional inertia). An input error, not a failure.
class SingularMassMatrix : public InvalidInput {
 public:
  using InvalidInput::InvalidInput;
};

// Throws SingularMassMatrix when M (equations x accelerations) is singular, naming the
// acceleration (names: of the columns) the kernel points at most. `operation` prefixes the message.
void check_mass_matrix(const Eigen::MatrixXd& M, const std::vector<std::string>& acceleration_names,
                       const std::string& operation);

// Throws InvalidInput, prefixed with `operation` ("linearization: ..."), for a
// selection that is not a state-space model: unknown indices, a displacement without its rate,
// augmented states without Pitt/Peters inflow, equations not matching the states.
StateSelection state_selection(const Layout& layout, const Selection& selection, const std::string& operation,
                               const StateSelectionRules& rules);

}  // namespace rotorad::linear
