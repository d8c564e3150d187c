// Scalar-type helpers that let one templated model run in double and in automatic
// differentiation types (Eigen's AutoDiffScalar with fixed-size derivative chunks).
//
// Eigen 3.4 quirks handled here: <Eigen/Core> must come before the AutoDiff module; its atan2
// returns a dynamic-derivative type (we return T); derivatives at sqrt(0) and atan2(0, 0)
// are undefined (callers regularise, these helpers never return NaN derivatives).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <unsupported/Eigen/AutoDiff>

#include "core/scalar_adolc.h"
#include "core/second_order_jet.h"

#include <cmath>
#include <limits>
#include <type_traits>

namespace rotorad {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using VectorX = Eigen::Matrix<T, Eigen::Dynamic, 1>;

// Forward-mode AD with a compile-time chunk of N directional derivatives (no heap).
template <int N>
using AutoDiffN = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
// Dynamic-size derivatives (heap per operation), kept for contrast in benchmarks.
using AutoDiffDynamic = Eigen::AutoDiffScalar<Eigen::VectorXd>;

template <typename T>
struct is_autodiff : std::false_type {};
template <typename D>
struct is_autodiff<Eigen::AutoDiffScalar<D>> : std::true_type {};
template <typename T>
inline constexpr bool is_autodiff_v = is_autodiff<T>::value;

// Second order: forward over forward, kSecondOrderChunk Jacobian directions each with
// its derivatives along kTangentDirections tangents of the state and of seeded coefficients, so
// one evaluation gives the Jacobian's directional derivatives dJ[t] exactly (ad/second_order.h).
// A hand-written jet (core/second_order_jet.h), not Eigen's AutoDiffScalar nested in itself,
// which carries the same numbers at several times the cost (benchmarks/SENSITIVITY_RESULTS.md).
inline constexpr int kSecondOrderChunk = 8;
inline constexpr int kTangentDirections = 4;
using TangentScalar = AutoDiffN<kTangentDirections>;  // first order along the tangents only
using SecondOrderScalar = SecondOrderJet<kSecondOrderChunk, kTangentDirections>;

template <typename T>
inline constexpr bool is_second_order_v = std::is_same_v<T, SecondOrderScalar>;

// Parameters as AD inputs (ad/parameter_seeding.h): a seeded model gives its seeded
// coefficients derivative direction k in SeedScalar (partials) and tangent k in SecondOrderScalar
// (ad/second_order.h), and only in those two types.
inline constexpr int kSeedDirections = 8;
using SeedScalar = AutoDiffN<kSeedDirections>;
template <typename T>
inline constexpr bool carries_seeds_v = std::is_same_v<T, SeedScalar> || is_second_order_v<T>;

// value as T with a unit derivative in direction `direction` (none for -1): the AD input of a
// seeded coefficient. A direction the type does not hold gives NaN, never a plausible number.
template <typename T>
T seed_input(double value, int direction) {
  static_assert(carries_seeds_v<T>, "seed_input: a seed-carrying scalar");
  if constexpr (std::is_same_v<T, SeedScalar>) {
    SeedScalar s(value);
    s.derivatives().setZero();
    if (direction >= kSeedDirections)
      s.value() = std::numeric_limits<double>::quiet_NaN();
    else if (direction >= 0)
      s.derivatives()(direction) = 1.0;
    return s;
  } else {
    T s(value);
    if (direction >= kTangentDirections)
      s = T(std::numeric_limits<double>::quiet_NaN());
    else if (direction >= 0)
      s.t(direction) = 1.0;
    return s;
  }
}

// The plain value, through any depth of nesting.
inline double value_of(double x) { return x; }
template <int N, int K>
inline double value_of(const SecondOrderJet<N, K>& x) {
  return x.v;
}
template <typename D>
inline double value_of(const Eigen::AutoDiffScalar<D>& x) {
  return value_of(x.value());
}

// atan2 returning the caller's scalar type; derivative set to zero at the origin.
inline double atan2_t(double y, double x) { return std::atan2(y, x); }
// (recursive: the value of a nested scalar is itself an AD scalar, whose atan2 this is too)
template <typename D>
inline Eigen::AutoDiffScalar<D> atan2_t(const Eigen::AutoDiffScalar<D>& y, const Eigen::AutoDiffScalar<D>& x) {
  using Inner = typename Eigen::AutoDiffScalar<D>::Scalar;
  Eigen::AutoDiffScalar<D> r;
  r.value() = atan2_t(y.value(), x.value());
  const Inner h2 = y.value() * y.value() + x.value() * x.value();
  if (value_of(h2) > 0.0) {
    r.derivatives() = (y.derivatives() * x.value() - x.derivatives() * y.value()) / h2;
  } else {
    r.derivatives() = y.derivatives() * Inner(0.0);
  }
  return r;
}

template <int N, int K>
inline SecondOrderJet<N, K> atan2_t(const SecondOrderJet<N, K>& y, const SecondOrderJet<N, K>& x) {
  return atan2_jet(y, x);
}

// Smooth magnitude sqrt(x^2 + eps^2): differentiable at 0, within eps of |x|.
template <typename T>
inline T smooth_abs(const T& x, double eps) {
  using std::sqrt;
  return sqrt(x * x + eps * eps);
}

// sqrt whose derivative stays finite at 0 (value sqrt(max(x, 0)), derivative 0 at x <= 0).
// A NaN stays NaN: a non-finite input must reach the caller's finiteness checks, never become a
// plausible 0.
inline double safe_sqrt(double x) { return x > 0.0 || std::isnan(x) ? std::sqrt(x) : 0.0; }
template <typename D>
inline Eigen::AutoDiffScalar<D> safe_sqrt(const Eigen::AutoDiffScalar<D>& x) {
  if (value_of(x) > 0.0 || std::isnan(value_of(x))) {
    using std::sqrt;
    return sqrt(x);
  }
  Eigen::AutoDiffScalar<D> r = x * typename Eigen::AutoDiffScalar<D>::Scalar(0.0);
  return r;
}

template <int N, int K>
inline SecondOrderJet<N, K> safe_sqrt(const SecondOrderJet<N, K>& x) {
  if (x.v > 0.0 || std::isnan(x.v)) return sqrt(x);
  return x * 0.0;
}

inline double sign_of(double x) { return x < 0.0 ? -1.0 : 1.0; }
template <int N, int K>
inline double sign_of(const SecondOrderJet<N, K>& x) {
  return x.v < 0.0 ? -1.0 : 1.0;
}
template <typename D>
inline double sign_of(const Eigen::AutoDiffScalar<D>& x) {
  return value_of(x) < 0.0 ? -1.0 : 1.0;
}

// |x| with derivative sign(x) (and +1 at exactly 0), as the drag function of eq. 103 needs.
template <typename T>
inline T abs_t(const T& x) {
  return sign_of(x) * x;
}

// Cast a double constant into T (zero derivatives).
template <typename T>
inline T constant(double v) {
  return T(v);
}

}  // namespace rotorad
