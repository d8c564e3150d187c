// The trim moment budget: the force and the moment about the c.g. of every component of the
// helicopter, in body axes F, averaged over one revolution at the azimuths of the trim (the
// trim's fixed equations are those averages), so that the components add up to the residual of
// the fixed equations (docs/model.md, "Trim moment budget").
//
// This header holds plain data only (Eigen and the standard library), so that io/budget_json can
// write it without depending on the trim.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rotorad::trim {

class HarmonicBalance;

// One line of the budget: force in F and moment about the c.g. (point c) in F, case units.
struct BudgetEntry {
  std::string name;
  Eigen::Vector3d force_F = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_F = Eigen::Vector3d::Zero();
};

struct MomentBudget {
  // main_rotor, fuselage_aero, <each tail surface by name>, tail_rotor, gravity (the fuselage's
  // weight), inertia (the fuselage's d'Alembert loads), mount: they sum to total.
  std::vector<BudgetEntry> components;
  // The main rotor's hub loads split into aerodynamic, gravity (blades and hub) and inertia
  // (blades and hub: centrifugal, Coriolis, ...); they sum to components' main_rotor.
  std::vector<BudgetEntry> main_rotor_parts;
  // Hub moment M_H about the hub center, and its part from the first hinge offset e
  // (sum over blades of p_he x F_T, eq. 53): what an offset-hinged rotor adds to thrust tilt.
  Eigen::Vector3d hub_moment_F = Eigen::Vector3d::Zero();
  Eigen::Vector3d hinge_offset_moment_F = Eigen::Vector3d::Zero();
  BudgetEntry total;  // the sum of components
  // The fixed equations' residual rebuilt from the total (eq. 8-13, revolution averages):
  // moments S^T (M_c + p_mc x F) about the Euler-angle axes, forces C_IF F in the inertial frame.
  Eigen::Vector3d residual_moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d residual_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_mc_F = Eigen::Vector3d::Zero();  // the c.g. from the reference point m, in F
  int azimuth_points = 0;
  std::string units;  // the case's unit system
};

// The budget at the trim unknowns V of hb (rotor state at the trim's azimuth points).
MomentBudget moment_budget(const HarmonicBalance& hb, const Eigen::VectorXd& V);

// The same entry by name, or nullptr.
const BudgetEntry* find_entry(const std::vector<BudgetEntry>& entries, const std::string& name);

}  // namespace rotorad::trim
