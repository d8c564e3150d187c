// Harmonic decomposition of a periodic linear model (seed eq. 227-230): the matrices S = A, B, C,
// D of the linear model about a trim vary with the blade-1 azimuth psi with the fundamental
// period T_psi (linear/trim_linearization.h: nonrotating 2 pi / nb for odd nb, 4 pi / nb for
// even nb; rotating 2 pi), i.e. with the fundamental frequency w_f = 2 pi Omega / T_psi
// (nb Omega, nb Omega / 2 or Omega). Their Fourier coefficients over one period,
//   S_0  = (1/T) int_0^T S dt,
//   S_nc = (2/T) int_0^T S cos(n w_f t) dt,   S_ns = (2/T) int_0^T S sin(n w_f t) dt,   n = 1..N,
// are computed with Gauss-Legendre quadrature of M azimuths (MPTLIN) on [0, T], and
//   S(psi) = S_0 + sum_n ( S_nc cos(n w_f t) + S_ns sin(n w_f t) ),   w_f t = 2 pi psi / T_psi  (230).
//
// Two ways to use the quadrature (HarmonicMethod):
//  - kQuadrature: the seed's formulas (227-229) literally, each integral replaced by the M-point
//    rule. Gauss-Legendre nodes are not equally spaced, so the rule does not integrate
//    cos(n w_f t) to zero exactly: a constant S gets harmonics of relative size
//    |sum_k w_k cos(n theta_k)| (1e-8 for n = 1, 1e-5 for n = 3 with M = 10), and S_0 is exactly
//    linear::averaged_model.
//  - kGalerkin (default): the same quadrature as the inner product, with the Gram matrix of the
//    truncated Fourier basis under it solved for (the Gauss-weighted least-squares fit of the
//    order-N Fourier series to the M samples, M >= 2 N + 1). It reproduces every trigonometric
//    polynomial of order <= N exactly (a constant model has harmonics zero to round-off) and
//    tends to the same coefficients as kQuadrature as M grows; S_0 then differs from the plain
//    average by the quadrature's cross terms with the harmonics.
#pragma once

#include "core/enum_names.h"
#include "linear/linearizer.h"
#include "linear/state_space.h"
#include "trim/harmonic_balance.h"

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace rotorad::periodic {

enum class HarmonicMethod { kGalerkin, kQuadrature };

struct SystemMatrices {
  Eigen::MatrixXd A, B, C, D;
};

struct HarmonicModel {
  std::string frame;  // rotating or nonrotating rotor coordinates
  std::vector<linear::Signal> states, inputs, outputs;
  double period = 0.0;  // fundamental period in blade-1 azimuth, rad
  int points = 0;       // quadrature azimuths M
  HarmonicMethod method = HarmonicMethod::kGalerkin;
  SystemMatrices mean;                       // S_0
  std::vector<SystemMatrices> cosine, sine;  // S_nc, S_ns for n = 1..N (index n - 1)

  int harmonics() const { return static_cast<int>(cosine.size()); }
  // The reconstruction (230) truncated at `harmonics` (default: all) at blade-1 azimuth psi.
  linear::StateSpace at(double psi, int harmonics = -1) const;
  // The constant-coefficient model S_0 (azimuth NaN).
  linear::StateSpace constant() const;
  // Every matrix by name, in the order A0, A1c, A1s, A2c, ..., then B0, B1c, ..., C..., D...
  std::vector<std::pair<std::string, const Eigen::MatrixXd*>> named() const;
};

// The decomposition of any periodic model given by its value at an azimuth (`model_at(psi)`, the
// same signals at every psi), with period `period` (azimuth, rad), N harmonics and M points.
// Throws std::invalid_argument for N < 0, M < 1, or (kGalerkin) M < 2 N + 1.
HarmonicModel decompose(const std::function<linear::StateSpace(double psi)>& model_at, double period, int harmonics,
                        int points, HarmonicMethod method = HarmonicMethod::kGalerkin);

// The decomposition of the linear model about a harmonic-balance trim V over the linearizer's
// fundamental period.
HarmonicModel harmonic_model(const linear::Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V,
                             int harmonics, int points, linear::Derivatives d = linear::Derivatives::kAD,
                             double step = 1e-5, HarmonicMethod method = HarmonicMethod::kGalerkin);

// max |S(psi) - S_N(psi)| over the entries of A (relative to max |A(psi)|) between a direct model
// and the reconstruction with `harmonics` harmonics.
double reconstruction_error(const HarmonicModel& h, const linear::StateSpace& direct, int harmonics = -1);

}  // namespace rotorad::periodic

namespace rotorad {

template <>
struct EnumNames<periodic::HarmonicMethod> {
  static constexpr const char* option = "harmonic_method";
  static constexpr std::array<EnumName<periodic::HarmonicMethod>, 2> names{
      {{periodic::HarmonicMethod::kGalerkin, "galerkin"}, {periodic::HarmonicMethod::kQuadrature, "quadrature"}}};
};

}  // namespace rotorad
