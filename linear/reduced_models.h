// Reduced linear models for comparison with quasi-static 8-state models such as GEN HEL's
// (seed eq. 231-240):
//  - quasi_static: the rotor and inflow states follow the fuselage instantly (their derivatives
//    set to zero, eq. 233-238): A_red = A_ff - A_fr A_rr^-1 A_rf, B_red = B_f - A_fr A_rr^-1 B_r,
//    C_red = C_f - C_r A_rr^-1 A_rf, D_red = D - C_r A_rr^-1 B_r;
//  - body8: the fuselage states (Euler angles, their rates and the inertial velocity) transformed
//    to body axes, x = (u, w, q, theta, v, p, phi, r) in (ft/s, ft/s, deg/s, deg, ft/s, deg/s, deg,
//    deg/s) (eq. 239-240), using the model's c.g.-velocity and body-rate outputs, with the
//    heading removed;
//  - with_pilot_inputs: inputs replaced by the mixer's pilot controls (inches).
#pragma once

#include "core/mixer.h"
#include "linear/state_space.h"

#include <Eigen/Core>

namespace rotorad::linear {

// Rotor states are those in the rotating or nonrotating frame, inflow states those in the disk
// frame. Throws std::runtime_error when A_rr is singular.
// tangents (optional): derivatives of `model` on entry, of the result on return (each transform
// below is differentiated exactly: d(M^-1 N) = M^-1 (dN - dM M^-1 N)).
StateSpace quasi_static(const StateSpace& model, std::vector<StateSpaceTangent>* tangents = nullptr);

// From a quasi-static model whose states are exactly the Euler angles theta_x, theta_y, theta_z,
// their rates and R_mx', R_my', R_mz' (any order), with outputs u_cg, v_cg, w_cg, p, q, r that do
// not depend on the inputs (D = 0 for them). Outputs of the result are its states (C = I, D = 0).
// Throws InvalidInput otherwise.
StateSpace body8(const StateSpace& quasi_static_model, std::vector<StateSpaceTangent>* tangents = nullptr);

// Bilinear forms through the reductions (eigenvalue derivatives w dA v without dA, for
// LinearizerTangents::bilinear_tangents): forms on a reduced model become forms on the model it was
// reduced from whose derivatives are theirs, for every derivative of that model (exactly: the
// reductions' own derivatives, as the tangents above, written for one form).
//
// quasi_static: a form (l_A, l_C, r) becomes (in `model`'s state order)
//   L_A = [l_A, -(l_A A_fr + l_C C_r) A_rr^-1],   L_C = l_C,   R = [r; -A_rr^-1 A_rf r].
BilinearForms quasi_static_pullback(const StateSpace& model, const BilinearForms& reduced);
// body8 (forms of its A; its C = I has no derivative): with A8 = S F9 S^-1 on the first eight of
// F9 = T A T^-1 (S the scaling to degrees), l = [w S, 0] and rho = [S^-1 v; 0],
//   w dA8 v = l dF9 rho = (l T) dA R1 - (l F9) dT R1 + l dT (A R1),   R1 = T^-1 rho,
// and dT's rows are rows of dC (eq. 239): two forms on the quasi-static model, 2i and 2i + 1,
// whose derivatives sum to form i's.
BilinearForms body8_pullback(const StateSpace& quasi_static_model, const BilinearForms& body8_forms);

// B, D on the mixer's inputs: B_pilot = B(:, controls) gain (rad per inch); inputs the mixer
// does not drive are dropped. Throws InvalidInput when a mixer control is not an input.
StateSpace with_pilot_inputs(const StateSpace& model, const MixerParameters& mixer,
                             std::vector<StateSpaceTangent>* tangents = nullptr);

}  // namespace rotorad::linear
