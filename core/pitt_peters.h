// Three-state nonlinear Pitt/Peters dynamic inflow (seed eq. 119-135), in the disk frame A.
//
// Inflow over the disk: lambda(r, psi) = lambda_0 + lambda_1s r sin(psi) + lambda_1c r cos(psi),
// positive down, psi from aft and counter-clockwise from above (so lambda_1c > 0 is more inflow
// at the rear). Loads: C_T (thrust up), C_s and C_c, the thrust moments weighted by r sin(psi)
// and r cos(psi) (positive for more thrust at psi = 90 and at psi = 0 deg). With these signs
//   (M_I / Omega) lambda' + L^-1 lambda = (C_T, C_s, C_c)
// with M_I = diag(m0, 16/(45 pi), 16/(45 pi)) and, in wind axes D (x along the in-plane wind),
//   L_D = [ 1/(2 V_T)           0                -k tan(chi/2)/V  ]
//         [ 0                   4/((1+cos chi)V)  0               ]
//         [ k tan(chi/2)/V      0                4 cos chi/((1+cos chi)V) ],  k = 15 pi / 64,
// which is the Peters form of the seed's eq. 131 after the change of sign of the two moment
// coefficients. L_A = R^T L_D R with R the rotation by the wind azimuth delta; written with
// tan(chi/2) cos(delta) and tan(chi/2) sin(delta) it is smooth through hover.
#pragma once

#include "core/scalar.h"
#include "core/units.h"

namespace rotorad {

inline constexpr double kPittPetersCyclicMass = 16.0 / (45.0 * units::kPi);

// Mass-flow floor: the model holds for lambda > 0 (no vortex-ring or windmill state); below
// the floor the wake parameters use the floor, so L stays finite at rest and in vacuum.
inline constexpr double kPittPetersLambdaFloor = 1e-6;

// L in the disk frame. mu_x = mu cos(delta) = -V_x / (Omega R), mu_y = mu sin(delta) =
// V_y / (Omega R) from the air velocity relative to the hub in A; lambda the total inflow
// (free stream plus lambda_0), lambda0 the induced mean state.
template <typename T>
Mat3<T> pitt_peters_L_disk(const T& mu_x, const T& mu_y, const T& lambda, const T& lambda0) {
  using std::sqrt;
  const double floor = kPittPetersLambdaFloor;
  const T mu2 = mu_x * mu_x + mu_y * mu_y;
  const T lambda_m = value_of(lambda) > floor ? lambda : T(floor) + 0.0 * lambda;
  const T V_T = sqrt(mu2 + lambda_m * lambda_m);        // eq. 134
  T V = (mu2 + lambda_m * (lambda_m + lambda0)) / V_T;  // eq. 133
  if (value_of(V) < floor) V = T(floor) + 0.0 * V;
  const T skew_den = V_T + lambda_m;              // tan(chi/2) = mu / (V_T + lambda), chi = atan(mu / lambda)
  const T tc = mu_x / skew_den;                   // tan(chi/2) cos(delta)
  const T ts = mu_y / skew_den;                   // tan(chi/2) sin(delta)
  const T L33 = 4.0 * lambda_m / (skew_den * V);  // 4 cos(chi) / ((1 + cos(chi)) V)
  const double k = 15.0 * units::kPi / 64.0;
  Mat3<T> L;
  L << 1.0 / (2.0 * V_T), -k * ts / V, -k * tc / V, k * ts / V, L33 + 4.0 * tc * tc / V, -4.0 * tc * ts / V, k * tc / V,
      -4.0 * tc * ts / V, L33 + 4.0 * ts * ts / V;
  return L;
}

}  // namespace rotorad
