// Flat-wake main-rotor downwash (seed eq. 152-160; Baskin, Vil'dgrube, Vozhdayev and Maykapar,
// "Theory of the Lifting Airscrew", NASA TT-F 823, 1976, ch. 2). double only: it builds the
// downwash tables (seed eq. 161-165) that the model interpolates at run time.
//
// Vortex system (time average over a revolution, built here from first principles):
//  * circulation of all blades together, nondimensional by Omega R^2 (seed eq. 157-158):
//      Gamma(r) = Gamma_0 r^2 (1 - r),  Gamma_0 = 20 pi C_T,
//    from the Joukowsky thrust dT = rho (Omega r) Gamma dr averaged over psi:
//      C_T = (1/pi) int_0^1 Gamma(r) r dr = Gamma_0 / (20 pi)  (seed eq. 159-160);
//  * bound vorticity: a radial sheet in the disk, Gamma(r) / (2 pi) per radian of azimuth,
//    pointing outward (positive thrust, counter-clockwise rotor);
//  * trailed vorticity: -dGamma/dr from every radius along the blade-element paths. In the
//    flat-wake limit (no self-induced convection) the element of age tau of a filament emitted
//    at azimuth psi_e lies at r e(psi_e) + mu tau x_V: the time average of the cycloids is
//    exactly a set of straight streaks from every disk point (r, psi_e) downstream to infinity,
//    each carrying the constant vorticity vector (the cycloid tangent per unit length)
//      -(dGamma/dr)/(2 pi) dr dpsi_e * [ x_V + (r/mu) (sin psi_e, cos psi_e, 0) ];
//  * no shed vorticity (Gamma does not vary with azimuth); where Gamma jumps (at r_root > 0, or
//    at both ends for the uniform loading of FlatWakeLoading) the jump trails as a concentrated
//    root or tip vortex along the same streaks.
// The Biot-Savart integral is Gauss-Legendre in r and psi_e (composite panels) with the
// integral along each streak in closed form. The induced velocity therefore splits exactly into
//      v / (Omega R) = C_T * ( rotational + convected / mu ),
// the "rotational" part (bound sheet and the x_V part of the trailers: the swirl of the wake,
// independent of the advance ratio) and the "convected" part (the ring-vorticity of the trailers
// spread over mu * 2 pi per revolution: the momentum-theory downwash, proportional to 1/mu).
// mu = V / (Omega R) is the wake convection speed, i.e. the speed |V_V| of the seed's tables;
// the model holds for mu > 1.63 sqrt(C_T) (not enforced: the result is linear in C_T).
// The convected part is exactly the linear lifting surface (acceleration-potential actuator
// disk) with pressure jump = thrust density: its spanwise vorticity in the disk is
// -Gamma(r)/(2 pi mu). Hence (tested): v_conv(0, y, z) = v_conv(+inf, y, z) / 2 for this fore-aft
// symmetric loading; the uniform disk gives C_T/(2 mu) at the hub and twice that downstream;
// the thrust-weighted disk mean is kappa C_T/(2 mu), kappa = 1.19 from the Glauert series of
// the equivalent span loading; and since Gamma(0) = 0 the hub downwash tends to 0 as z -> 0.
//
// Frame V (wake frame, units of R, origin at the hub): x_V downstream along the free stream in
// the disk plane, z_V normal to the disk pointing DOWN, y_V = z_V x x_V (to the left of a
// helicopter flying into the wind, i.e. toward the retreating side). Azimuth psi from
// downstream (aft), counter-clockwise seen from above (rotorad's main rotor turns that way):
// the blade at psi lies along e(psi) = (cos psi, -sin psi, 0), so psi = 90 deg (advancing side)
// is -y_V and psi = 270 deg (retreating side) is +y_V. Downwash is positive along +z_V.
//
// Symmetries (exact for the continuous and the discretised model):
//  * z -> -z: the normal component v_z is even, the in-plane components v_x, v_y are odd
//    (they jump across the vortex sheet);
//  * y -> -y (mirror = opposite rotation): the convected part has v_x, v_z even and v_y odd;
//    the rotational part has v_x, v_z odd and v_y even. The total has no lateral symmetry:
//    the rotational part makes the 90/270 deg asymmetry of the seed's figure 32.
//
// Singular layer: the wake plane z = 0 (the disk and the wake behind it) carries vortex sheets.
// Points with |z| < gap (the seed's Delta_DW) are not integrated: the velocity there is built
// from the value at z = +gap and the z-symmetry above, v_z(z) = v_z(gap) and
// v_{x,y}(z) = v_{x,y}(gap) z / gap (continuous, finite; the in-plane jump of the sheet is
// smeared over 2 gap). Results are finite for every finite input; the quadrature spacing should
// stay below about gap (defaults: gap 0.05, spacing <= 0.03 R).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rotorad {

// Radial circulation shape. kBaskin is the seed's Gamma_0 r^2 (1 - r); kUniform (Gamma_0
// constant, a root vortex and a tip vortex, Gamma_0 = 2 pi C_T) is the uniformly loaded disk of
// classical momentum theory, kept for validation.
enum class FlatWakeLoading { kBaskin, kUniform };

struct FlatWakeOptions {
  FlatWakeLoading loading = FlatWakeLoading::kBaskin;
  double mu = 0.2;      // advance ratio V / (Omega R) (wake convection speed); > 0
  int n_r = 8;          // Gauss-Legendre points per radial panel (n_r = 20, r_panels = 1 is
                        // the seed's MPTDW = 20 rule, coarse within 0.1 R of the disk)
  int r_panels = 4;     // radial panels on [r_root, 1]
  int n_psi = 8;        // Gauss-Legendre points per azimuth panel
  int psi_panels = 24;  // azimuth panels on [0, 2 pi)
  double r_root = 0.0;  // inner limit r1 / R of the circulation (seed Table 10: r1 = 1.25 ft)
  double gap = 0.05;    // half-thickness of the excluded layer around z = 0, units of R; > 0
};

// Split of the velocity per unit C_T: v = rotational + convected / mu.
struct FlatWakeParts {
  Eigen::Vector3d rotational = Eigen::Vector3d::Zero();
  Eigen::Vector3d convected = Eigen::Vector3d::Zero();
};

// Gamma_0 for a thrust coefficient (20 pi C_T for kBaskin, 2 pi C_T for kUniform; both ignore
// r_root, as the seed does: with r_root = r1/R = 0.047 the thrust represented is 1 - 2e-5 of C_T)
// and Gamma(r) (0 outside [r_root, 1]).
double flat_wake_gamma0(double ct, FlatWakeLoading loading = FlatWakeLoading::kBaskin);
double flat_wake_circulation(double r, double gamma0, const FlatWakeOptions& opt);

// Induced velocity / (Omega R) in frame V at p (units of R) of the circulation amplitude gamma0.
Eigen::Vector3d flat_wake_velocity(const Eigen::Vector3d& p_over_R, double gamma0, const FlatWakeOptions& opt);
// The same per unit C_T (gamma0 = flat_wake_gamma0(1, opt.loading)).
Eigen::Vector3d flat_wake_velocity_per_ct(const Eigen::Vector3d& p_over_R, const FlatWakeOptions& opt);
// Both parts per unit C_T (opt.mu is not used), so that tables over several speeds share one
// integration: flat_wake_velocity_per_ct = rotational + convected / mu.
FlatWakeParts flat_wake_parts_per_ct(const Eigen::Vector3d& p_over_R, const FlatWakeOptions& opt);

// Momentum theory in edgewise flow (uniform inflow): v / (Omega R) = C_T / (2 mu) at the disk.
inline double flat_wake_momentum_downwash_per_ct(double mu) { return 0.5 / mu; }

}  // namespace rotorad
