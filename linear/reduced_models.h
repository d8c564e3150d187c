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

namespace rotorad::linear {

// Rotor states are those in the rotating or nonrotating frame, inflow states those in the disk
// frame. Throws std::runtime_error when A_rr is singular.
// tangents (optional): derivatives of `model` on entry, of the result on return (each transform
// below is differentiated exactly: d(M^-1 N) = M^-1 (dN - dM M^-1 N)).
StateSpace quasi_static(const StateSpace& model, std::vector<StateSpaceTangent>* tangents = nullptr);

// From a quasi-static model whose states are exactly the Euler angles theta_x, theta_y, theta_z,
// their rates and R_mx', R_my', R_mz' (any order), with outputs u_cg, v_cg, w_cg, p, q, r that do
// not depend on the inputs (D = 0 for them). Outputs of the result are its states (C = I, D = 0).
// Throws std::invalid_argument otherwise.
StateSpace body8(const StateSpace& quasi_static_model, std::vector<StateSpaceTangent>* tangents = nullptr);

// B, D on the mixer's inputs: B_pilot = B(:, controls) gain (rad per inch); inputs the mixer
// does not drive are dropped. Throws std::invalid_argument when a mixer control is not an input.
StateSpace with_pilot_inputs(const StateSpace& model, const MixerParameters& mixer,
                             std::vector<StateSpaceTangent>* tangents = nullptr);

}  // namespace rotorad::linear
