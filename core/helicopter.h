// The helicopter equations of motion in the seed's implicit form (eq. 200):
//   (E, Y) = evaluate(X),  E = (r_eq, f_eq, x_eq) = 0 when X satisfies the equations.
//
// E is written in d'Alembert form (applied plus inertial loads), projected on the partial
// velocities of each generalized coordinate, so that every equation equals the one a
// Lagrangian derivation gives (the seed's remark after eq. 60): the Jacobian of E with respect
// to the accelerations is minus the (symmetric) mass matrix, eq. 186-188.
//
// Templated on the scalar type; instantiated for ROTORAD_FOR_EACH_SCALAR. No heap allocation
// happens for fixed-size scalars when E and Y are presized (layout().size_e(), size_y()).
#pragma once

#include "core/model.h"

namespace rotorad {

inline constexpr int kMaxTailSurfaces = 5;
static_assert(kMaxTailSurfaces == kMaxSeededTailSurfaces, "a seed for every tail surface (core/model.h)");

// A load one component applies to the fuselage: force and moment about the body-frame origin m,
// both resolved in F. The fixed-DOF equations (eq. 8-13) are linear in these, so loads of
// components add and a budget can be taken about any point (trim/moment_budget.h).
template <typename T>
struct BodyLoad {
  Vec3<T> force_F = Vec3<T>::Zero();
  Vec3<T> moment_m_F = Vec3<T>::Zero();
};

// Every term of Q_total and L_total (eq. 1-13) by component. main_rotor is the hub's Q_H and
// M_H + p_mh x Q_H; its parts (aerodynamic, the weight of blades and hub, and the rest: the
// blades' and hub's d'Alembert inertia) sum to it. The rest sum to the fixed equations' loads.
template <typename T>
struct ComponentLoads {
  BodyLoad<T> main_rotor, main_rotor_aero, main_rotor_gravity, main_rotor_inertia;
  Vec3<T> hub_moment_F = Vec3<T>::Zero();           // M_H, about the hub center h
  Vec3<T> hinge_offset_moment_F = Vec3<T>::Zero();  // the part of M_H from the first offset e
  BodyLoad<T> fuselage_aero, fuselage_gravity, fuselage_inertia, mount, tail_rotor;
  BodyLoad<T> tail_surfaces[kMaxTailSurfaces];
  int tail_surface_count = 0;
};

// Quantities of interest computed along the way (diagnostics, trim reports).
template <typename T>
struct RotorSummary {
  T thrust_coefficient;  // C_T in the disk frame A (eq. 128)
  T roll_coefficient;    // C_s: moment coefficient of thrust weighted by sin psi (docs/model.md)
  T pitch_coefficient;   // C_c: weighted by cos psi
  T advance_ratio;       // mu (eq. 115)
  T inflow_ratio;        // lambda = lambda_fs + lambda_0 (eq. 117)
  T flap_1c, flap_1s;    // cyclic flapping that tilts the disk frame A
  Vec3<T> hub_force_F;   // Q_H: rotor loads on the fuselage at the hub (eq. 52)
  Vec3<T> hub_moment_F;  // M_H about the hub (eq. 53)
  T shaft_torque;        // torque the drive supplies at constant speed: -M_H . z_R
  T aerodynamic_torque;  // aerodynamic part of it
  // Tail rotor (zero without one): thrust along -z_T before blockage, torque, C_T, inflow,
  // and whether its inflow/flapping Newton solve converged (never silently used: callers
  // must check it).
  T tail_rotor_thrust, tail_rotor_torque, tail_rotor_thrust_coefficient, tail_rotor_inflow;
  bool tail_rotor_converged = true;
  double tail_rotor_residual = 0.0;
  ComponentLoads<T> loads;  // the fixed equations' loads by component
};

template <typename T>
void evaluate(const Model& model, const Representation& representation, const VectorX<T>& X, VectorX<T>& E,
              VectorX<T>& Y, RotorSummary<T>* summary = nullptr);

#define ROTORAD_DECLARE_EVALUATE(T)                                                                                  \
  extern template void evaluate<T>(const Model&, const Representation&, const VectorX<T>&, VectorX<T>&, VectorX<T>&, \
                                   RotorSummary<T>*);
ROTORAD_FOR_EACH_SCALAR(ROTORAD_DECLARE_EVALUATE)
#undef ROTORAD_DECLARE_EVALUATE

}  // namespace rotorad
