// The general model form of the seed (eq. 200-209, figure 21): sizes, offsets and names of
// the input vector X and the output vectors E (equations) and Y (measurements).
//
//   X = [ r, r', r'', f, f', f'', x, x', theta, u ]
//   E = [ r_eq, f_eq, x_eq ]          Y = [ w, y ]
//
// r: blade DOF grouped by type then blade (eq. 203): flap_1..flap_nb, lag_1.., torsion_1..
//    (nonrotating: flap_0, flap_d (even nb), flap_1s, flap_1c, ..., eq. 204).
// f: fixed DOF (eq. 207): theta_x, theta_y, theta_z, R_mx, R_my, R_mz, psi.
// x: augmented states (eq. 208): lambda_0, lambda_1s, lambda_1c (Pitt-Peters only).
// theta: blade controls grouped by type then blade (eq. 205): flap_moment, lag_moment, pitch.
// u: fixed controls (eq. 209): theta_0TR, torque, gust_x, gust_y, gust_z, i_TS1..i_TSns.
// w: blade outputs (eq. 105-112): accelerometers, then the flap, lag and torsion hinge moments.
// y: fixed outputs (eq. 40-47): fuselage accelerometers, c.g. velocity (F), angular rates (F).
#pragma once

#include <string>
#include <vector>

namespace rotorad {

inline constexpr int kRotorDofTypes = 3;      // flap, lag, torsion
inline constexpr int kFixedDofs = 7;          // theta_x..z, R_mx..z, psi
inline constexpr int kBladeControlTypes = 3;  // flap_moment, lag_moment, pitch
inline constexpr int kFixedControlsBase = 5;  // theta_0TR, torque, gust_x..z

enum RotorDofType { kFlap = 0, kLag = 1, kTorsion = 2 };
enum FixedDof { kThetaX = 0, kThetaY, kThetaZ, kRmx, kRmy, kRmz, kPsi };
enum BladeControlType { kFlapMoment = 0, kLagMoment = 1, kPitch = 2 };
enum FixedControl { kTailRotorCollective = 0, kTorque, kGustX, kGustY, kGustZ, kTailSurface0 };

// Names of the multiblade components of nb blades in the seed's order (eq. 190):
// "0", "d" (even nb only), "1s", "1c", "2s", "2c", ...
std::vector<std::string> multiblade_component_names(int nb);

struct Layout {
  int nb = 0;  // blades
  int nr = 0;  // rotor DOF = 3 nb
  int nf = kFixedDofs;
  int nx = 0;      // augmented states
  int ntheta = 0;  // blade controls = 3 nb
  int nu = 0;      // fixed controls
  int nw = 0;      // blade outputs
  int ny = 0;      // fixed outputs
  int n_blade_accelerometers = 0;
  int n_fuselage_accelerometers = 0;
  // Names of the accelerometers (from the case; defaults blade_accel<n>, accel_<n>).
  std::vector<std::string> blade_accelerometer_names;
  std::vector<std::string> fuselage_accelerometer_names;

  Layout() = default;
  Layout(int blade_count, int augmented_states, int tail_surfaces, int blade_accelerometers,
         int fuselage_accelerometers);

  // Offsets of the blocks of X.
  int r() const { return 0; }
  int rd() const { return nr; }
  int rdd() const { return 2 * nr; }
  int f() const { return 3 * nr; }
  int fd() const { return 3 * nr + nf; }
  int fdd() const { return 3 * nr + 2 * nf; }
  int x() const { return 3 * nr + 3 * nf; }
  int xd() const { return 3 * nr + 3 * nf + nx; }
  int theta() const { return 3 * nr + 3 * nf + 2 * nx; }
  int u() const { return 3 * nr + 3 * nf + 2 * nx + ntheta; }
  int size_x() const { return u() + nu; }
  // Offsets of E and Y.
  int r_eq() const { return 0; }
  int f_eq() const { return nr; }
  int x_eq() const { return nr + nf; }
  int size_e() const { return nr + nf + nx; }
  int w() const { return 0; }
  int y() const { return nw; }
  int size_y() const { return nw + ny; }

  // Index of blade k (0-based) of DOF type j in r (and of control type j in theta).
  int blade_index(int type, int k) const { return type * nb + k; }
};

// Names of every entry, for the rotating or nonrotating representation of blade quantities.
struct LayoutNames {
  std::vector<std::string> x, e, y;
};
LayoutNames layout_names(const Layout& layout, bool rotor_nonrotating, bool controls_nonrotating,
                         bool outputs_nonrotating);

const std::vector<std::string>& rotor_dof_type_names();      // flap lag torsion
const std::vector<std::string>& fixed_dof_names();           // theta_x ... psi
const std::vector<std::string>& blade_control_type_names();  // flap_moment lag_moment pitch
std::vector<std::string> fixed_control_names(int tail_surfaces);
std::vector<std::string> augmented_state_names(int nx);

}  // namespace rotorad
