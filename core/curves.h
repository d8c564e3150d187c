// Smooth interpolation through break points: monotone piecewise-cubic Hermite (Fritsch-
// Carlson, "PCHIP"), C1 and shape preserving, templated so AD scalars pass through.
#pragma once

#include "core/case_error.h"
#include "core/scalar.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace rotorad {

class MonotoneCubic {
 public:
  MonotoneCubic() = default;
  MonotoneCubic(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
    const size_t n = x_.size();
    if (n < 2 || y_.size() != n) throw InvalidInput("MonotoneCubic: need >= 2 matching points");
    for (size_t i = 1; i < n; ++i)
      if (!(x_[i] > x_[i - 1])) throw InvalidInput("MonotoneCubic: breakpoints must increase");
    std::vector<double> delta(n - 1);
    for (size_t i = 0; i + 1 < n; ++i) delta[i] = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
    m_.assign(n, 0.0);
    m_[0] = delta[0];
    m_[n - 1] = delta[n - 2];
    for (size_t i = 1; i + 1 < n; ++i) {
      if (delta[i - 1] * delta[i] <= 0.0) {
        m_[i] = 0.0;  // local extremum: flat
      } else {        // weighted harmonic mean (Fritsch-Butland), keeps monotonicity
        const double h0 = x_[i] - x_[i - 1], h1 = x_[i + 1] - x_[i];
        const double w1 = 2.0 * h1 + h0, w2 = h1 + 2.0 * h0;
        m_[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
      }
    }
  }

  // Value at x (clamped to the end values outside the range, with zero slope).
  template <typename T>
  T operator()(const T& x) const {
    const double xv = value_of(x);
    if (xv <= x_.front()) return T(y_.front()) + 0.0 * x;
    if (xv >= x_.back()) return T(y_.back()) + 0.0 * x;
    const auto it = std::upper_bound(x_.begin(), x_.end(), xv);
    const size_t i = static_cast<size_t>(it - x_.begin()) - 1;
    const double h = x_[i + 1] - x_[i];
    const T t = (x - x_[i]) / h;
    const T t2 = t * t, t3 = t2 * t;
    const T h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h10 = t3 - 2.0 * t2 + t;
    const T h01 = -2.0 * t3 + 3.0 * t2, h11 = t3 - t2;
    return h00 * y_[i] + h10 * (h * m_[i]) + h01 * y_[i + 1] + h11 * (h * m_[i + 1]);
  }

  double slope_at_node(size_t i) const { return m_.at(i); }
  bool empty() const { return x_.empty(); }

 private:
  std::vector<double> x_, y_, m_;
};

}  // namespace rotorad
