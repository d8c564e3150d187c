// A fixed-size second-order forward-mode scalar: the value of a function, its
// derivatives along K tangents, along N Jacobian directions, and the N x K mixed derivatives (the
// tangents of the Jacobian directions). It is what Eigen's AutoDiffScalar nested in itself carries,
// AutoDiffScalar<Matrix<AutoDiffN<K>, N, 1>>, held as plain arrays and differentiated by the rules
// written out below instead of through nested expression templates: on the UH-60A model the nested
// type cost about 17 evaluations of AutoDiffN<8> per evaluation (benchmarks/SENSITIVITY_RESULTS.md).
//
// Only what a second-order forward sweep needs: the product rule
//   (ab)_jt = a b_jt + b a_jt + a_j b_t^T + b_j a_t^T,
// and for a function f of one argument
//   f(a)_t = f' a_t,  f(a)_j = f' a_j,  f(a)_jt = f' a_jt + f'' a_j a_t^T,
// (two arguments for atan2). Pure second derivatives along two Jacobian directions or two tangents
// are not carried: they are not needed for dJ/ds.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <limits>

namespace rotorad {

template <int N, int K>
struct SecondOrderJet {
  using Tangents = Eigen::Matrix<double, K, 1>;
  using Directions = Eigen::Matrix<double, N, 1>;
  using Mixed = Eigen::Matrix<double, N, K>;

  double v = 0.0;
  Tangents t = Tangents::Zero();
  Directions j = Directions::Zero();
  Mixed jt = Mixed::Zero();

  SecondOrderJet() = default;
  // a result whose every part the caller writes (no zeroing first)
  struct Unset {};
  explicit SecondOrderJet(Unset) : t(), j(), jt() {}
  SecondOrderJet(double value) : v(value) {}  // NOLINT: a constant converts implicitly, as in AutoDiffScalar

  SecondOrderJet& operator+=(const SecondOrderJet& b) {
    v += b.v, t += b.t, j += b.j, jt += b.jt;
    return *this;
  }
  SecondOrderJet& operator-=(const SecondOrderJet& b) {
    v -= b.v, t -= b.t, j -= b.j, jt -= b.jt;
    return *this;
  }
  SecondOrderJet& operator*=(const SecondOrderJet& b) { return *this = *this * b; }
  SecondOrderJet& operator/=(const SecondOrderJet& b) { return *this = *this / b; }
  SecondOrderJet& operator+=(double b) {
    v += b;
    return *this;
  }
  SecondOrderJet& operator-=(double b) {
    v -= b;
    return *this;
  }
  SecondOrderJet& operator*=(double b) {
    v *= b, t *= b, j *= b, jt *= b;
    return *this;
  }
  SecondOrderJet& operator/=(double b) { return *this *= 1.0 / b; }

  // f(a) from f(a.v), f'(a.v), f''(a.v)
  SecondOrderJet chain(double f0, double f1, double f2) const {
    SecondOrderJet r{Unset{}};
    r.v = f0;
    r.t = f1 * t;
    r.j = f1 * j;
    for (int k = 0; k < K; ++k) r.jt.col(k) = f1 * jt.col(k) + (f2 * t(k)) * j;
    return r;
  }

  friend SecondOrderJet operator-(const SecondOrderJet& a) {
    SecondOrderJet r{Unset{}};
    r.v = -a.v, r.t = -a.t, r.j = -a.j, r.jt = -a.jt;
    return r;
  }
  friend SecondOrderJet operator+(const SecondOrderJet& a) { return a; }
  friend SecondOrderJet operator+(SecondOrderJet a, const SecondOrderJet& b) { return a += b; }
  friend SecondOrderJet operator-(SecondOrderJet a, const SecondOrderJet& b) { return a -= b; }
  friend SecondOrderJet operator+(SecondOrderJet a, double b) { return a += b; }
  friend SecondOrderJet operator+(double a, SecondOrderJet b) { return b += a; }
  friend SecondOrderJet operator-(SecondOrderJet a, double b) { return a -= b; }
  friend SecondOrderJet operator-(double a, const SecondOrderJet& b) { return -b + a; }
  friend SecondOrderJet operator*(SecondOrderJet a, double b) { return a *= b; }
  friend SecondOrderJet operator*(double a, SecondOrderJet b) { return b *= a; }
  friend SecondOrderJet operator/(SecondOrderJet a, double b) { return a /= b; }
  friend SecondOrderJet operator*(const SecondOrderJet& a, const SecondOrderJet& b) {
    SecondOrderJet r{Unset{}};
    r.v = a.v * b.v;
    r.t = a.v * b.t + b.v * a.t;
    r.j = a.v * b.j + b.v * a.j;
    for (int k = 0; k < K; ++k) r.jt.col(k) = a.v * b.jt.col(k) + b.v * a.jt.col(k) + b.t(k) * a.j + a.t(k) * b.j;
    return r;
  }
  friend SecondOrderJet operator/(const SecondOrderJet& a, const SecondOrderJet& b) {
    const double inv = 1.0 / b.v;
    return a * b.chain(inv, -inv * inv, 2.0 * inv * inv * inv);
  }
  friend SecondOrderJet operator/(double a, const SecondOrderJet& b) {
    const double inv = 1.0 / b.v;
    return b.chain(a * inv, -a * inv * inv, 2.0 * a * inv * inv * inv);
  }

  // comparisons by value, as AutoDiffScalar's
  friend bool operator<(const SecondOrderJet& a, const SecondOrderJet& b) { return a.v < b.v; }
  friend bool operator>(const SecondOrderJet& a, const SecondOrderJet& b) { return a.v > b.v; }
  friend bool operator<=(const SecondOrderJet& a, const SecondOrderJet& b) { return a.v <= b.v; }
  friend bool operator>=(const SecondOrderJet& a, const SecondOrderJet& b) { return a.v >= b.v; }
  friend bool operator==(const SecondOrderJet& a, const SecondOrderJet& b) { return a.v == b.v; }
  friend bool operator!=(const SecondOrderJet& a, const SecondOrderJet& b) { return a.v != b.v; }
  friend bool operator<(const SecondOrderJet& a, double b) { return a.v < b; }
  friend bool operator>(const SecondOrderJet& a, double b) { return a.v > b; }
  friend bool operator<=(const SecondOrderJet& a, double b) { return a.v <= b; }
  friend bool operator>=(const SecondOrderJet& a, double b) { return a.v >= b; }
  friend bool operator<(double a, const SecondOrderJet& b) { return a < b.v; }
  friend bool operator>(double a, const SecondOrderJet& b) { return a > b.v; }

  friend SecondOrderJet sin(const SecondOrderJet& a) {
    const double s = std::sin(a.v), c = std::cos(a.v);
    return a.chain(s, c, -s);
  }
  friend SecondOrderJet cos(const SecondOrderJet& a) {
    const double s = std::sin(a.v), c = std::cos(a.v);
    return a.chain(c, -s, -c);
  }
  friend SecondOrderJet tan(const SecondOrderJet& a) {
    const double tv = std::tan(a.v), d = 1.0 + tv * tv;
    return a.chain(tv, d, 2.0 * tv * d);
  }
  friend SecondOrderJet sqrt(const SecondOrderJet& a) {
    const double s = std::sqrt(a.v);
    return a.chain(s, 0.5 / s, -0.25 / (s * a.v));
  }
  friend SecondOrderJet exp(const SecondOrderJet& a) {
    const double e = std::exp(a.v);
    return a.chain(e, e, e);
  }
  friend SecondOrderJet log(const SecondOrderJet& a) { return a.chain(std::log(a.v), 1.0 / a.v, -1.0 / (a.v * a.v)); }
  friend SecondOrderJet asin(const SecondOrderJet& a) {
    const double q = 1.0 - a.v * a.v, r = 1.0 / std::sqrt(q);
    return a.chain(std::asin(a.v), r, a.v * r / q);
  }
  friend SecondOrderJet acos(const SecondOrderJet& a) {
    const double q = 1.0 - a.v * a.v, r = 1.0 / std::sqrt(q);
    return a.chain(std::acos(a.v), -r, -a.v * r / q);
  }
  friend SecondOrderJet atan(const SecondOrderJet& a) {
    const double q = 1.0 / (1.0 + a.v * a.v);
    return a.chain(std::atan(a.v), q, -2.0 * a.v * q * q);
  }
  friend SecondOrderJet pow(const SecondOrderJet& a, double p) {
    return a.chain(std::pow(a.v, p), p * std::pow(a.v, p - 1.0), p * (p - 1.0) * std::pow(a.v, p - 2.0));
  }
  friend SecondOrderJet abs(const SecondOrderJet& a) { return a.v < 0.0 ? -a : a; }
  friend SecondOrderJet abs2(const SecondOrderJet& a) { return a * a; }
  friend SecondOrderJet conj(const SecondOrderJet& a) { return a; }
  friend SecondOrderJet real(const SecondOrderJet& a) { return a; }
  friend SecondOrderJet imag(const SecondOrderJet&) { return SecondOrderJet(0.0); }
  friend bool isfinite(const SecondOrderJet& a) { return std::isfinite(a.v); }
  friend bool isnan(const SecondOrderJet& a) { return std::isnan(a.v); }
  friend bool isinf(const SecondOrderJet& a) { return std::isinf(a.v); }

  // atan2(y, x) with its partials g_y = x/r2, g_x = -y/r2 and second partials; derivatives zero
  // at the origin (as atan2_t's for AutoDiffScalar)
  friend SecondOrderJet atan2_jet(const SecondOrderJet& y, const SecondOrderJet& x) {
    SecondOrderJet r;
    r.v = std::atan2(y.v, x.v);
    const double r2 = x.v * x.v + y.v * y.v;
    if (!(r2 > 0.0)) return r;
    const double gy = x.v / r2, gx = -y.v / r2;
    const double r4 = r2 * r2;
    const double gyy = -2.0 * x.v * y.v / r4, gxx = 2.0 * x.v * y.v / r4, gxy = (y.v * y.v - x.v * x.v) / r4;
    r.t = gy * y.t + gx * x.t;
    r.j = gy * y.j + gx * x.j;
    for (int k = 0; k < K; ++k)
      r.jt.col(k) = gy * y.jt.col(k) + gx * x.jt.col(k) + (gyy * y.t(k) + gxy * x.t(k)) * y.j +
                    (gxx * x.t(k) + gxy * y.t(k)) * x.j;
    return r;
  }
};

}  // namespace rotorad

namespace Eigen {

template <int N, int K>
struct NumTraits<::rotorad::SecondOrderJet<N, K>> : NumTraits<double> {
  using Real = ::rotorad::SecondOrderJet<N, K>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = (1 + N) * (1 + K),
    AddCost = (1 + N) * (1 + K),
    MulCost = 4 * (1 + N) * (1 + K)
  };
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline Real highest() { return Real(std::numeric_limits<double>::max()); }
  static inline Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static inline int digits10() { return std::numeric_limits<double>::digits10; }
};

template <int N, int K, typename BinaryOp>
struct ScalarBinaryOpTraits<::rotorad::SecondOrderJet<N, K>, double, BinaryOp> {
  using ReturnType = ::rotorad::SecondOrderJet<N, K>;
};
template <int N, int K, typename BinaryOp>
struct ScalarBinaryOpTraits<double, ::rotorad::SecondOrderJet<N, K>, BinaryOp> {
  using ReturnType = ::rotorad::SecondOrderJet<N, K>;
};

}  // namespace Eigen
