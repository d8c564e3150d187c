// Data of the seed's figure 32 from the flat-wake model (core/flat_wake.h): downwash per unit
// C_T, v_z / (Omega R C_T) positive down, 0.1 R below the disk along radial lines at the
// azimuths 0, 90, 180 and 270 deg (psi from aft, counter-clockwise from above: 90 deg is the
// advancing side), r/R from 0 to 1.2, edgewise flow at advance ratio MU. No arguments; CSV on
// stdout (lines starting with '#' are comments). Plot with scripts/figure32_downwash.py.
#include "core/flat_wake.h"

#include <cmath>
#include <cstdio>

int main() {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kMu = 0.15;    // V/(Omega R); the flat wake needs mu > 1.63 sqrt(C_T) = 0.126
  constexpr double kCt = 0.006;   // figure 32: C_T = 0.006 (downwash scales with C_T)
  constexpr double kBelow = 0.1;  // z_V / R, below the disk
  const double azimuths[] = {0.0, 90.0, 180.0, 270.0};

  rotorad::FlatWakeOptions opt;
  opt.mu = kMu;
  opt.r_panels = 8;
  opt.psi_panels = 48;

  std::printf("# flat-wake downwash per C_T, v_z/(Omega R C_T) positive down, z/R = %.2f below the disk\n", kBelow);
  std::printf("# mu = %.3f, C_T = %.4f (v_z/(Omega R) = C_T * column), momentum C_T/(2 mu) per C_T = %.4f\n", kMu, kCt,
              rotorad::flat_wake_momentum_downwash_per_ct(kMu));
  std::printf("# Gamma = 20 pi C_T r^2 (1 - r); psi from aft, counter-clockwise from above (90 = advancing)\n");
  std::printf("r_over_R,psi000,psi090,psi180,psi270\n");
  for (int i = 0; i <= 60; ++i) {
    const double r = 1.2 * i / 60.0;
    std::printf("%.3f", r);
    for (const double a : azimuths) {
      const double p = a * kPi / 180.0;
      const Eigen::Vector3d pos(r * std::cos(p), -r * std::sin(p), kBelow);
      std::printf(",%.6f", rotorad::flat_wake_velocity_per_ct(pos, opt).z());
    }
    std::printf("\n");
  }
  return 0;
}
