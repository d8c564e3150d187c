// A surface's steady incidence schedule (core/parameters.h, IncidenceSchedule): bilinear in the
// body-x airspeed and a pilot input's position, abscissae held at the table's ends, the result
// limited to [min, max]. Templated so that the trim's AD Jacobian sees the schedule's slopes
// (zero where held or limited: one-sided at the break points, as every table in rotorad).
#pragma once

#include "core/parameters.h"
#include "core/scalar.h"

#include <algorithm>

namespace rotorad::trim {

namespace detail {
// interval i and the abscissa, held inside [x.front(), x.back()]
template <typename T>
int schedule_interval(const std::vector<double>& x, T& v) {
  if (value_of(v) <= x.front()) v = T(x.front()) + 0.0 * v;
  if (value_of(v) >= x.back()) v = T(x.back()) + 0.0 * v;
  const auto it = std::upper_bound(x.begin(), x.end(), value_of(v));
  return std::clamp(static_cast<int>(it - x.begin()) - 1, 0, static_cast<int>(x.size()) - 2);
}
}  // namespace detail

template <typename T>
T scheduled_incidence(const IncidenceSchedule& s, T airspeed, T position) {
  const int np = static_cast<int>(s.position.size());
  const int i = detail::schedule_interval(s.airspeed, airspeed);
  const int j = detail::schedule_interval(s.position, position);
  const T u = (airspeed - s.airspeed[i]) / (s.airspeed[i + 1] - s.airspeed[i]);
  const T w = (position - s.position[j]) / (s.position[j + 1] - s.position[j]);
  auto at = [&](int a, int p) { return s.incidence[static_cast<size_t>(a * np + p)]; };
  T value =
      (1.0 - u) * ((1.0 - w) * at(i, j) + w * at(i, j + 1)) + u * ((1.0 - w) * at(i + 1, j) + w * at(i + 1, j + 1));
  if (value_of(value) < s.min) value = T(s.min) + 0.0 * value;
  if (value_of(value) > s.max) value = T(s.max) + 0.0 * value;
  return value;
}

}  // namespace rotorad::trim
