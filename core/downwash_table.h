// Main-rotor downwash tables for one tail surface or the tail rotor (seed eq. 161-165):
// the downwash along the element's normal (z_S or z_T) per unit C_T, nondimensional by
// Omega R, tabulated over the wake angles (alpha_V, beta_V) of the air velocity at the hub and
// its speed |V_V|, and interpolated (trilinear, clamped at the table ends) so that AD scalars
// pass through.
//
// alpha_V: angle of the hub air velocity below the hub plane (positive: the wake goes down);
// beta_V: its azimuth in the hub plane from aft, positive to the right. The angle grids are
// offsets alpha_PT, beta_PT from the angles alpha_V0, beta_V0 that point the wake at the
// element (seed: "center the wake on the given surface").
#pragma once

#include "core/scalar.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace rotorad {

// The nodes of a table computed on first use: a node (ia, ib) holds the values at every speed,
// and the first lookup that touches it computes them (under a mutex; later reads only check an
// atomic flag). A model rebuilt at a perturbed geometry (sensitivities, io/case_parameter.h)
// then pays for the few nodes its trim and linear model touch, not for the whole grid. The
// values are those of the eager table, bit for bit: the same function computes them.
class LazyDownwashNodes {
 public:
  // compute(ia, ib, out): the node's speed.size() values into out
  using NodeFunction = std::function<void(size_t ia, size_t ib, double* out)>;
  LazyDownwashNodes(size_t n_alpha, size_t n_beta, size_t n_speed, NodeFunction compute)
      : n_beta_(n_beta),
        n_speed_(n_speed),
        values_(n_alpha * n_beta * n_speed, 0.0),
        ready_(new std::atomic<bool>[n_alpha * n_beta]),
        compute_(std::move(compute)) {
    for (size_t k = 0; k < n_alpha * n_beta; ++k) ready_[k].store(false, std::memory_order_relaxed);
  }
  double at(size_t ia, size_t ib, size_t iv) const {
    const size_t node = ia * n_beta_ + ib;
    if (!ready_[node].load(std::memory_order_acquire)) fill(ia, ib);
    return values_[node * n_speed_ + iv];
  }
  // Nodes computed so far (for tests and benchmarks).
  size_t computed_nodes() const {
    size_t n = 0;
    for (size_t k = 0; k < values_.size() / std::max<size_t>(n_speed_, 1); ++k) n += ready_[k].load() ? 1 : 0;
    return n;
  }

 private:
  void fill(size_t ia, size_t ib) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const size_t node = ia * n_beta_ + ib;
    if (ready_[node].load(std::memory_order_relaxed)) return;
    compute_(ia, ib, &values_[node * n_speed_]);
    ready_[node].store(true, std::memory_order_release);
  }
  size_t n_beta_, n_speed_;
  mutable std::vector<double> values_;
  std::unique_ptr<std::atomic<bool>[]> ready_;
  NodeFunction compute_;
  mutable std::mutex mutex_;
};

struct DownwashTable {
  std::vector<double> alpha;   // absolute alpha_V grid (increasing), rad
  std::vector<double> beta;    // absolute beta_V grid (increasing), rad
  std::vector<double> speed;   // |V_V| grid (increasing), case velocity units
  std::vector<double> values;  // f_DW, index (ia * beta.size() + ib) * speed.size() + iv
  // Instead of `values` (then empty): the nodes computed on first use. Copies share them.
  std::shared_ptr<const LazyDownwashNodes> lazy;

  bool empty() const { return values.empty() && !lazy; }
  double at(size_t ia, size_t ib, size_t iv) const {
    if (lazy) return lazy->at(ia, ib, iv);
    return values[(ia * beta.size() + ib) * speed.size() + iv];
  }

  // Trilinear interpolation, clamped at the ends. At an interior node exactly (symmetric
  // flight puts the wake straight aft, on the beta node of elements on the centreline) the
  // two neighbouring cells are averaged: same value, and the derivative is the mean of the
  // one-sided slopes, which is what a central difference sees.
  template <typename T>
  T lookup(const T& a, const T& b, const T& v) const {
    struct Piece {
      size_t i = 0;
      T w1;          // weight of node i + 1 (node i gets 1 - w1)
      double share;  // 1, or 0.5 for each of the two cells at a node
    };
    const auto pieces = [](const std::vector<double>& g, const T& x, Piece out[2]) -> int {
      const double xv = value_of(x);
      if (g.size() == 1) {
        out[0] = {0, T(0.0), 1.0};
        return 1;
      }
      if (xv <= g.front()) {
        out[0] = {0, T(0.0), 1.0};
        return 1;
      }
      if (xv >= g.back()) {
        out[0] = {g.size() - 2, T(1.0), 1.0};
        return 1;
      }
      const size_t i = static_cast<size_t>(std::upper_bound(g.begin(), g.end(), xv) - g.begin()) - 1;
      if (xv == g[i] && i > 0) {
        out[0] = {i - 1, T((x - g[i - 1]) / (g[i] - g[i - 1])), 0.5};
        out[1] = {i, T((x - g[i]) / (g[i + 1] - g[i])), 0.5};
        return 2;
      }
      out[0] = {i, T((x - g[i]) / (g[i + 1] - g[i])), 1.0};
      return 1;
    };
    Piece pa[2], pb[2], pv[2];
    const int na = pieces(alpha, a, pa), nb = pieces(beta, b, pb), nv = pieces(speed, v, pv);
    const bool da_ok = alpha.size() > 1, db_ok = beta.size() > 1, dv_ok = speed.size() > 1;
    T out(0.0);
    for (int ka = 0; ka < na; ++ka)
      for (int kb = 0; kb < nb; ++kb)
        for (int kv = 0; kv < nv; ++kv) {
          const double share = pa[ka].share * pb[kb].share * pv[kv].share;
          for (int ea = 0; ea <= (da_ok ? 1 : 0); ++ea)
            for (int eb = 0; eb <= (db_ok ? 1 : 0); ++eb)
              for (int ev = 0; ev <= (dv_ok ? 1 : 0); ++ev) {
                const T fa = da_ok ? (ea ? pa[ka].w1 : T(1.0 - pa[ka].w1)) : T(1.0);
                const T fb = db_ok ? (eb ? pb[kb].w1 : T(1.0 - pb[kb].w1)) : T(1.0);
                const T fv = dv_ok ? (ev ? pv[kv].w1 : T(1.0 - pv[kv].w1)) : T(1.0);
                out += share * fa * fb * fv * at(pa[ka].i + ea, pb[kb].i + eb, pv[kv].i + ev);
              }
        }
    return out;
  }
};

// Below the flat-wake limit mu < 1.63 sqrt(C_T) (seed, after Baskin) the model does not hold:
// the tabulated downwash is faded out smoothly, to zero at half the limit (docs/model.md).
template <typename T>
T flat_wake_validity(const T& mu, const T& ct) {
  using std::sqrt;
  // |C_T|: the wake of a rotor at negative thrust is as invalid at low speed
  const T abs_ct = abs_t(ct);
  if (value_of(abs_ct) <= 0.0) return T(1.0) + 0.0 * mu;
  const T limit = 1.63 * sqrt(abs_ct);
  const T x = mu / limit;
  const double xv = value_of(x);
  if (xv >= 1.0) return T(1.0) + 0.0 * x;
  if (xv <= 0.5) return T(0.0) * x;
  const T s = (x - 0.5) / 0.5;
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace rotorad
