// ADOL-C's taped adouble as a scalar of the templated model (a peer AD implementation to
// Eigen's AutoDiffScalar): the Eigen traits it needs and the helpers of core/scalar.h.
#pragma once

#include <Eigen/Core>
#include <adolc/adouble.h>

#include <cmath>

namespace Eigen {

template <>
struct NumTraits<adouble> : NumTraits<double> {
  using Real = adouble;
  using NonInteger = adouble;
  using Nested = adouble;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 3,
    MulCost = 3
  };
};

template <typename BinaryOp>
struct ScalarBinaryOpTraits<adouble, double, BinaryOp> {
  using ReturnType = adouble;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, adouble, BinaryOp> {
  using ReturnType = adouble;
};

// Eigen's cross product conjugates products of scalars; for adouble those are ADOL-C's
// non-copyable adub temporaries: take them by reference and return an adouble.
namespace numext {
inline adouble conj(const adub& x) { return adouble(x); }
inline adouble real(const adub& x) { return adouble(x); }
}  // namespace numext

}  // namespace Eigen

namespace rotorad {

inline double value_of(const adouble& x) { return x.getValue(); }
inline double sign_of(const adouble& x) { return x.getValue() < 0.0 ? -1.0 : 1.0; }
inline adouble atan2_t(const adouble& y, const adouble& x) {
  const double h2 = y.getValue() * y.getValue() + x.getValue() * x.getValue();
  if (h2 > 0.0) return atan2(y, x);
  adouble r = 0.0 * y;  // derivative set to zero at the origin, as for the other scalars
  return r;
}
inline adouble safe_sqrt(const adouble& x) {
  if (x.getValue() > 0.0 || std::isnan(x.getValue())) return sqrt(x);  // NaN propagates (scalar.h)
  adouble r = 0.0 * x;
  return r;
}

}  // namespace rotorad
