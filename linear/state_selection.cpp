#include "linear/state_selection.h"
#include "core/case_error.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotorad::linear {

namespace {

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

}  // namespace

std::vector<int> StateSelection::states() const {
  std::vector<int> idx = q;
  idx.insert(idx.end(), v.begin(), v.end());
  idx.insert(idx.end(), x.begin(), x.end());
  return idx;
}

std::vector<int> StateSelection::accelerations() const {
  std::vector<int> idx = a;
  idx.insert(idx.end(), xd.begin(), xd.end());
  return idx;
}

StateSelection state_selection(const Layout& L, const Selection& s, const std::string& operation,
                               const StateSelectionRules& rules) {
  auto fail = [&](const std::string& why) { throw InvalidInput(operation + ": " + why); };
  for (int t : s.rotor_dofs)
    if (t < 0 || t >= kRotorDofTypes) fail("unknown rotor DOF type");
  for (const auto* list : {&s.fixed_dofs, &s.fixed_rate_dofs, &s.fixed_equations})
    for (int i : *list)
      if (i < 0 || i >= L.nf) fail("unknown fixed DOF");
  for (int i : s.fixed_dofs)
    if (!contains(s.fixed_rate_dofs, i))
      fail(fixed_dof_names()[i] + " is a displacement state without its rate (add it to fixed_rate_dofs)");
  if (!rules.allow_positions)
    for (int i : s.fixed_dofs)
      if (i >= kRmx && i <= kRmz)
        fail("the position " + fixed_dof_names()[i] +
             " is not a state of the flight dynamics (nothing depends on it); select its rate only");
  if (!rules.psi_with_its_rate && contains(s.fixed_dofs, int(kPsi)))
    fail(
        "the azimuth psi is not a state; select the rotor-speed DOF by its rate (fixed_rate_dofs psi, with "
        "fixed_equations psi)");

  StateSelection out;
  // displacement states
  for (int t : s.rotor_dofs)
    for (int k = 0; k < L.nb; ++k) out.q.push_back(L.r() + L.blade_index(t, k));
  for (int i : s.fixed_dofs) out.q.push_back(L.f() + i);
  if (rules.psi_with_its_rate && contains(s.fixed_rate_dofs, int(kPsi)) && !contains(s.fixed_dofs, int(kPsi)))
    out.q.push_back(L.f() + kPsi);
  // rate states and the matching accelerations
  for (int t : s.rotor_dofs)
    for (int k = 0; k < L.nb; ++k) {
      out.v.push_back(L.rd() + L.blade_index(t, k));
      out.a.push_back(L.rdd() + L.blade_index(t, k));
    }
  for (int i : s.fixed_rate_dofs) out.v.push_back(L.fd() + i), out.a.push_back(L.fdd() + i);
  for (int i : s.augmented) {
    if (i < 0 || i >= L.nx) fail("augmented states need Pitt/Peters inflow");
    out.x.push_back(L.x() + i), out.xd.push_back(L.xd() + i);
  }
  // inputs: blade controls in nonrotating components, then fixed controls
  const auto comps = multiblade_component_names(L.nb);
  for (int t : s.blade_control_types)
    for (const auto& c : s.blade_control_components) {
      const int j = static_cast<int>(std::find(comps.begin(), comps.end(), c) - comps.begin());
      if (j >= L.nb) fail("unknown blade control component " + c);
      out.u.push_back(L.theta() + t * L.nb + j);
    }
  for (int i : s.fixed_controls) {
    if (i < 0 || i >= L.nu) fail("unknown fixed control");
    out.u.push_back(L.u() + i);
  }
  // equations: one per rate state and augmented state
  for (int t : s.rotor_dofs)
    for (int k = 0; k < L.nb; ++k) out.equations.push_back(L.r_eq() + L.blade_index(t, k));
  for (int i : s.fixed_equations) out.equations.push_back(L.f_eq() + i);
  for (int i : s.augmented) out.equations.push_back(L.x_eq() + i);
  if (out.equations.size() != out.v.size() + out.x.size())
    fail(std::to_string(out.equations.size()) + " equations for " + std::to_string(out.v.size()) + " rate states and " +
         std::to_string(out.x.size()) + " augmented states; select one fixed equation per fixed rate DOF");
  for (int qi : out.q) {
    // the rate of displacement X(qi) sits nr (rotor) or nf (fixed) entries later
    const int rate_index = qi < L.f() ? qi + L.nr : qi + L.nf;
    out.q_in_v.push_back(static_cast<int>(std::find(out.v.begin(), out.v.end(), rate_index) - out.v.begin()));
  }
  return out;
}

namespace {

// The accelerations a kernel vector of M can move: every one without inertia, whatever the
// pivot order of the factorisation (an orthonormal basis of the kernel has the same support
// as any other). Zero columns first, which is what a DOF without inertia gives exactly.
std::vector<std::string> dofs_without_inertia(const Eigen::MatrixXd& M, const Eigen::FullPivLU<Eigen::MatrixXd>& lu,
                                              const std::vector<std::string>& names) {
  auto name = [&](Eigen::Index i) { return i < static_cast<Eigen::Index>(names.size()) ? names[i] : "?"; };
  std::vector<std::string> out;
  const double scale = M.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < M.cols(); ++j)
    if (M.col(j).cwiseAbs().maxCoeff() <= 1e-13 * scale) out.push_back(name(j));
  if (!out.empty()) return out;
  const Eigen::MatrixXd K = lu.kernel();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(K);
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(K.rows(), K.cols());
  for (Eigen::Index i = 0; i < Q.rows(); ++i)
    if (Q.row(i).norm() > 1e-8) out.push_back(name(i));
  return out;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s + (names.size() == 1 ? " has no inertia" : " have no inertia");
}

}  // namespace

void check_mass_matrix(const Eigen::MatrixXd& M, const std::vector<std::string>& names, const std::string& operation) {
  if (M.size() == 0) return;  // nothing selected: nothing to invert
  if (!M.allFinite()) throw OperationFailed(operation + ": the mass matrix of the selected equations is not finite");
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
  if (lu.rank() == M.cols()) return;
  throw SingularMassMatrix(operation + ": the mass matrix of the selected equations is singular (rank " +
                           std::to_string(lu.rank()) + " of " + std::to_string(M.cols()) +
                           "): " + join_names(dofs_without_inertia(M, lu, names)) +
                           " (e.g. torsion selected with zero torsional inertia, rotor.blade.inertia[0]); "
                           "give the DOF an inertia or leave it out of the selection");
}

}  // namespace rotorad::linear
