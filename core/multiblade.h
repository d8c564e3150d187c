// Multiblade coordinate transformation (seed eq. 189-199), templated on scalar.
//
// Blade k (0-based here, k + 1 in the seed) sits at psi_k = psi + 2 pi k / nb. The nonrotating
// components are ordered as in eq. 190: x_0, x_d (even nb only), x_1s, x_1c, x_2s, x_2c, ...
//   x_R = T_RN(psi) x_N                                   (eq. 194, matrix eq. 197)
//   x_R' = T_RN x_N' + psi' dT_RN/dpsi x_N                (eq. 195)
//   x_R'' = T_RN x_N'' + 2 psi' dT_RN/dpsi x_N'
//           + (psi'' dT_RN/dpsi + psi'^2 d2T_RN/dpsi2) x_N  (eq. 196)
//   x_N = T_NR(psi) x_R, T_NR = T_RN^-1                    (eq. 191, matrix eq. 198)
#pragma once

#include "core/scalar.h"
#include "core/units.h"

#include <cmath>

namespace rotorad::multiblade {

using units::kPi;

// Highest cyclic harmonic carried by nb blades: (nb - 1) / 2 for odd, (nb - 2) / 2 for even.
inline int harmonic_count(int nb) { return nb % 2 == 1 ? (nb - 1) / 2 : (nb - 2) / 2; }

inline double blade_azimuth_offset(int nb, int k) { return 2.0 * kPi * k / nb; }

// Row k of T_RN and of its first and second derivatives with respect to psi, evaluated at
// blade azimuth psi_k. `row`, `drow`, `ddrow` must have nb entries (any may be null).
template <typename T, typename Row>
void transform_row(int nb, const T& psi_k, Row* row, Row* drow, Row* ddrow, int k) {
  using std::cos;
  using std::sin;
  int col = 0;
  auto put = [&](const T& v, const T& dv, const T& ddv) {
    if (row) (*row)(col) = v;
    if (drow) (*drow)(col) = dv;
    if (ddrow) (*ddrow)(col) = ddv;
    ++col;
  };
  put(T(1.0), T(0.0), T(0.0));
  if (nb % 2 == 0) {
    const double sgn = (k % 2 == 0) ? -1.0 : 1.0;  // (-1)^(k+1) with k from 1: blade 1 -> -1
    put(T(sgn), T(0.0), T(0.0));
  }
  for (int n = 1; n <= harmonic_count(nb); ++n) {
    const T s = sin(double(n) * psi_k);
    const T c = cos(double(n) * psi_k);
    const double n2 = double(n) * n;
    put(s, T(double(n) * c), T(-n2 * s));
    put(c, T(-double(n) * s), T(-n2 * c));
  }
}

// One group of nb blade quantities from nonrotating to rotating, with rates (eq. 194-196).
template <typename T, typename VecIn, typename VecOut>
void to_rotating(int nb, const T& psi, const T& psi_dot, const T& psi_ddot, const VecIn& xN, const VecIn& xN_dot,
                 const VecIn& xN_ddot, VecOut& xR, VecOut& xR_dot, VecOut& xR_ddot) {
  using RowT = Eigen::Matrix<T, 1, Eigen::Dynamic, Eigen::RowMajor, 1, 16>;
  RowT row(nb), drow(nb), ddrow(nb);
  for (int k = 0; k < nb; ++k) {
    const T psi_k = psi + blade_azimuth_offset(nb, k);
    transform_row(nb, psi_k, &row, &drow, &ddrow, k);
    T x(0.0), xd(0.0), xdd(0.0);
    for (int j = 0; j < nb; ++j) {
      x += row(j) * xN(j);
      xd += row(j) * xN_dot(j) + psi_dot * drow(j) * xN(j);
      xdd += row(j) * xN_ddot(j) + 2.0 * psi_dot * drow(j) * xN_dot(j) +
             (psi_ddot * drow(j) + psi_dot * psi_dot * ddrow(j)) * xN(j);
    }
    xR(k) = x;
    xR_dot(k) = xd;
    xR_ddot(k) = xdd;
  }
}

// Values only (no rates): x_R = T_RN x_N.
template <typename T, typename VecIn, typename VecOut>
void to_rotating(int nb, const T& psi, const VecIn& xN, VecOut& xR) {
  using RowT = Eigen::Matrix<T, 1, Eigen::Dynamic, Eigen::RowMajor, 1, 16>;
  RowT row(nb);
  for (int k = 0; k < nb; ++k) {
    const T psi_k = psi + blade_azimuth_offset(nb, k);
    transform_row<T, RowT>(nb, psi_k, &row, nullptr, nullptr, k);
    T x(0.0);
    for (int j = 0; j < nb; ++j) x += row(j) * xN(j);
    xR(k) = x;
  }
}

// x_N = T_NR x_R (eq. 191, 198): averages for x_0 and x_d, 2/nb weighted sums for harmonics.
template <typename T, typename VecIn, typename VecOut>
void to_nonrotating(int nb, const T& psi, const VecIn& xR, VecOut& xN) {
  using RowT = Eigen::Matrix<T, 1, Eigen::Dynamic, Eigen::RowMajor, 1, 16>;
  RowT row(nb);
  for (int j = 0; j < nb; ++j) xN(j) = T(0.0);
  for (int k = 0; k < nb; ++k) {
    const T psi_k = psi + blade_azimuth_offset(nb, k);
    transform_row<T, RowT>(nb, psi_k, &row, nullptr, nullptr, k);
    for (int j = 0; j < nb; ++j) {
      const double weight = (j == 0 || (nb % 2 == 0 && j == 1)) ? 1.0 / nb : 2.0 / nb;
      xN(j) += weight * row(j) * xR(k);
    }
  }
}

// Generalized forces of the multiblade coordinates, Q_N = T_RN^T Q_R (virtual work), which
// keeps the nonrotating mass matrix symmetric.
template <typename T, typename VecIn, typename VecOut>
void generalized_to_nonrotating(int nb, const T& psi, const VecIn& QR, VecOut& QN) {
  using RowT = Eigen::Matrix<T, 1, Eigen::Dynamic, Eigen::RowMajor, 1, 16>;
  RowT row(nb);
  for (int j = 0; j < nb; ++j) QN(j) = T(0.0);
  for (int k = 0; k < nb; ++k) {
    const T psi_k = psi + blade_azimuth_offset(nb, k);
    transform_row<T, RowT>(nb, psi_k, &row, nullptr, nullptr, k);
    for (int j = 0; j < nb; ++j) QN(j) += row(j) * QR(k);
  }
}

}  // namespace rotorad::multiblade
