#include "periodic/floquet.h"

#include "core/case_error.h"
#include "core/units.h"
#include "core/quadrature.h"
#include "linear/trim_linearization.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace rotorad::periodic {

namespace {

using units::kPi;
using cd = std::complex<double>;

// Butcher tableau of the collocation method with nodes c on [0, 1]: a_ij = int_0^{c_i} l_j,
// b_j = int_0^1 l_j with the Lagrange basis l_j on the nodes.
struct Tableau {
  std::vector<double> c, b;
  Eigen::MatrixXd a;
};

Tableau collocation_tableau(const std::vector<double>& c) {
  const int s = static_cast<int>(c.size());
  std::vector<double> x, w;
  gauss_legendre(s, x, w);  // exact for the degree s - 1 of l_j
  auto integral = [&](int j, double upper) {
    double sum = 0.0;
    for (int q = 0; q < s; ++q) {
      const double tau = 0.5 * upper * (x[q] + 1.0);
      double l = 1.0;
      for (int m = 0; m < s; ++m)
        if (m != j) l *= (tau - c[m]) / (c[j] - c[m]);
      sum += 0.5 * upper * w[q] * l;
    }
    return sum;
  };
  Tableau t;
  t.c = c;
  t.a.resize(s, s);
  for (int j = 0; j < s; ++j) t.b.push_back(integral(j, 1.0));
  for (int i = 0; i < s; ++i)
    for (int j = 0; j < s; ++j) t.a(i, j) = integral(j, c[i]);
  return t;
}

// Gauss-Lobatto nodes on [0, 1] (the ends and the roots of P'_{s-1}).
std::vector<double> lobatto_nodes(int s) {
  switch (s) {
    case 2: return {0.0, 1.0};
    case 3: return {0.0, 0.5, 1.0};
    case 4: return {0.0, 0.5 - 0.5 / std::sqrt(5.0), 0.5 + 0.5 / std::sqrt(5.0), 1.0};
    case 5: return {0.0, 0.5 - 0.5 * std::sqrt(3.0 / 7.0), 0.5, 0.5 + 0.5 * std::sqrt(3.0 / 7.0), 1.0};
  }
  throw std::invalid_argument("Floquet analysis: Lobatto points must be 2..5");
}

// A(psi) with the values at the step ends kept for the neighbouring steps.
class Sampler {
 public:
  Sampler(const std::function<Eigen::MatrixXd(double)>& A_at, int& evaluations)
      : A_at_(A_at), evaluations_(evaluations) {}
  const Eigen::MatrixXd& at(double psi, bool keep) {
    if (keep) {
      auto it = kept_.find(psi);
      if (it != kept_.end()) return it->second;
    }
    Eigen::MatrixXd A = A_at_(psi);
    ++evaluations_;
    if (A.rows() != A.cols() || (n_ >= 0 && A.rows() != n_))
      throw std::invalid_argument("Floquet analysis: A is not square or changes size");
    n_ = static_cast<int>(A.rows());
    if (keep) return kept_.emplace(psi, std::move(A)).first->second;
    scratch_ = std::move(A);
    return scratch_;
  }
  // forget the values left of psi (the integration has passed them)
  void forget_before(double psi) { kept_.erase(kept_.begin(), kept_.lower_bound(psi)); }

 private:
  const std::function<Eigen::MatrixXd(double)>& A_at_;
  int& evaluations_;
  int n_ = -1;
  std::map<double, Eigen::MatrixXd> kept_;
  Eigen::MatrixXd scratch_;
};

// The propagator R of one step [a, b] (Y(b) = R Y(a)): the collocation stages
// K_i = A(psi_i) (Y0 + h sum_j a_ij K_j), psi_i = a + c_i (b - a), Y1 = Y0 + h sum_i b_i K_i, with
// h = (b - a) / omega. The values of A at the ends (c = 0, 1) are kept for the neighbours.
Eigen::MatrixXd step_propagator(Sampler& A, double omega, double a, double b, const Tableau& t) {
  const int s = static_cast<int>(t.c.size());
  const double h = (b - a) / omega;
  std::vector<Eigen::MatrixXd> Ai(s);
  for (int i = 0; i < s; ++i) {
    const bool end = t.c[i] == 0.0 || t.c[i] == 1.0;
    const double psi = t.c[i] == 0.0 ? a : t.c[i] == 1.0 ? b : a + t.c[i] * (b - a);
    Ai[i] = A.at(psi, end);
  }
  const int n = static_cast<int>(Ai[0].rows());
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(s * n, s * n);
  Eigen::MatrixXd rhs(s * n, n);
  for (int i = 0; i < s; ++i) {
    for (int j = 0; j < s; ++j)
      if (t.a(i, j) != 0.0) M.block(i * n, j * n, n, n) -= (h * t.a(i, j)) * Ai[i];
    rhs.middleRows(i * n, n) = Ai[i];
  }
  const Eigen::MatrixXd K = M.partialPivLu().solve(rhs);
  Eigen::MatrixXd R = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < s; ++i) R += (h * t.b[i]) * K.middleRows(i * n, n);
  return R;
}

// Phi over the period in `steps` equal steps.
Eigen::MatrixXd integrate(Sampler& A, double omega, double period, double psi0, int steps, const Tableau& t) {
  Eigen::MatrixXd Phi;
  for (int m = 0; m < steps; ++m) {
    const double a = psi0 + period * m / steps, b = psi0 + period * (m + 1) / steps;
    const Eigen::MatrixXd R = step_propagator(A, omega, a, b, t);
    Phi = m == 0 ? R : Eigen::MatrixXd(R * Phi);
  }
  return Phi;
}

// max |fine - coarse| / max(1, max |fine|) (infinite when an entry is not finite)
double relative_change(const Eigen::MatrixXd& fine, const Eigen::MatrixXd& coarse) {
  double scale = 1.0, diff = 0.0;
  for (Eigen::Index j = 0; j < fine.cols(); ++j)
    for (Eigen::Index i = 0; i < fine.rows(); ++i) {
      const double d = std::abs(fine(i, j) - coarse(i, j));
      if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
      scale = std::max(scale, std::abs(fine(i, j)));
      diff = std::max(diff, d);
    }
  return diff / scale;
}

bool is_rate(const std::string& n) { return n.size() > 4 && n.compare(n.size() - 4, 4, "_dot") == 0; }

std::string base_name(std::string n) {
  if (is_rate(n)) n.resize(n.size() - 4);
  return n;
}

}  // namespace

Monodromy monodromy(const std::function<Eigen::MatrixXd(double)>& A_at, double omega, double period,
                    const MonodromyOptions& o) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw std::invalid_argument("Floquet analysis: the rotor speed must be positive");
  if (!(period > 0.0) || !std::isfinite(period))
    throw std::invalid_argument("Floquet analysis: the period must be positive");
  if (o.steps != 0 && (o.steps < 2 || o.steps % 2 != 0))
    throw std::invalid_argument("Floquet analysis: the step count must be even and at least 2 (or 0: adaptive)");
  if (o.steps == 0 && (o.initial_steps < 1 || o.max_depth < 0 || !(o.tolerance > 0.0)))
    throw std::invalid_argument(
        "Floquet analysis: adaptive steps need initial steps >= 1, a depth >= 0 and a tolerance > 0");
  const Tableau t = collocation_tableau(lobatto_nodes(o.points));
  Monodromy r;
  Sampler A(A_at, r.evaluations);
  if (o.steps != 0) {
    r.Phi = integrate(A, omega, period, o.psi0, o.steps, t);
    const Eigen::MatrixXd half = integrate(A, omega, period, o.psi0, o.steps / 2, t);
    r.steps = o.steps;
    r.smallest_step = period / o.steps;
    r.error_estimate = relative_change(r.Phi, half);
    return r;
  }
  // Adaptive bisection: a step is accepted as its two half steps when those differ from the whole
  // step by at most tolerance / initial_steps (relative to max(1, max |R|)); otherwise each half is
  // treated the same way, left to right. Every step samples A at both ends (Lobatto nodes), so a
  // jump of A anywhere inside a step changes the halves' result against the whole step's by a
  // fixed fraction of h |jump|: the steps shrink around jumps until that is below the tolerance,
  // while smooth stretches keep the initial steps (order 2 s - 2).
  struct Node {
    double a, b;
    Eigen::MatrixXd R;
    int depth;
  };
  const double local_tol = o.tolerance / o.initial_steps;
  r.smallest_step = period / o.initial_steps;
  std::vector<Node> stack;  // the top is the leftmost interval
  for (int m = o.initial_steps - 1; m >= 0; --m)
    stack.push_back(
        {o.psi0 + period * m / o.initial_steps, o.psi0 + period * (m + 1) / o.initial_steps, Eigen::MatrixXd(), 0});
  while (!stack.empty()) {
    Node node = std::move(stack.back());
    stack.pop_back();
    if (node.R.size() == 0) node.R = step_propagator(A, omega, node.a, node.b, t);
    const double mid = node.a + 0.5 * (node.b - node.a);
    Eigen::MatrixXd left = step_propagator(A, omega, node.a, mid, t);
    Eigen::MatrixXd right = step_propagator(A, omega, mid, node.b, t);
    const Eigen::MatrixXd both = right * left;
    const double err = relative_change(both, node.R);
    if (!std::isfinite(err)) throw OperationFailed("Floquet analysis: A(psi) or the step propagator is not finite");
    if (err <= local_tol || node.depth >= o.max_depth || r.evaluations >= o.max_evaluations) {
      if (err > local_tol) r.converged = false;
      r.Phi = r.Phi.size() == 0 ? both : Eigen::MatrixXd(both * r.Phi);
      r.error_estimate += err;
      r.steps += 2;
      r.smallest_step = std::min(r.smallest_step, mid - node.a);
      A.forget_before(node.b);
    } else {
      stack.push_back({mid, node.b, std::move(right), node.depth + 1});
      stack.push_back({node.a, mid, std::move(left), node.depth + 1});
    }
  }
  return r;
}

double distance_modulo(cd a, cd b, double w) {
  const double re = a.real() - b.real();
  double im = a.imag() - b.imag();
  if (w > 0.0) im -= w * std::round(im / w);
  return std::hypot(re, im);
}

std::vector<int> resolve_shifts(const std::vector<cd>& principal, const std::vector<cd>& constant, double w_f,
                                std::vector<int>* matched) {
  const int n = static_cast<int>(principal.size()), m = static_cast<int>(constant.size());
  std::vector<int> shift(n, 0), match(n, -1);
  if (m > 0) {
    struct Pair {
      double d;
      int i, j, k;
    };
    std::vector<Pair> pairs;
    pairs.reserve(static_cast<size_t>(n) * m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) {
        const int k = static_cast<int>(std::round((constant[j].imag() - principal[i].imag()) / w_f));
        const cd e = principal[i] + cd(0.0, k * w_f);
        pairs.push_back({std::abs(e - constant[j]), i, j, k});
      }
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    std::vector<bool> used(m, false);
    int left = n;
    for (const Pair& p : pairs) {
      if (left == 0) break;
      if (match[p.i] >= 0 || used[p.j]) continue;
      match[p.i] = p.j, shift[p.i] = p.k, used[p.j] = true, --left;
    }
    // more exponents than eigenvalues (not for a consistent A_0): the nearest eigenvalue, reused
    for (int i = 0; i < n; ++i)
      if (match[i] < 0) {
        double best = std::numeric_limits<double>::infinity();
        for (const Pair& p : pairs)
          if (p.i == i && p.d < best) best = p.d, match[i] = p.j, shift[i] = p.k;
      }
  }
  if (matched) *matched = match;
  return shift;
}

FloquetAnalysis floquet(const std::function<Eigen::MatrixXd(double)>& A_at, const linear::StateSpace& constant,
                        double omega, double period, const MonodromyOptions& options, double reference_speed) {
  FloquetAnalysis f;
  f.frame = constant.frame;
  f.states = constant.states;
  f.period_azimuth = period;
  f.omega = omega;
  f.period = period / omega;
  f.fundamental_frequency = 2.0 * kPi / f.period;
  f.monodromy = monodromy(A_at, omega, period, options);
  const Eigen::MatrixXd& Phi = f.monodromy.Phi;
  if (constant.A.rows() != Phi.rows())
    throw std::invalid_argument("Floquet analysis: the constant-coefficient model has another state count");
  if (!Phi.allFinite()) throw OperationFailed("Floquet analysis: the monodromy matrix is not finite");
  f.constant_modes = linear::modes(constant, reference_speed);
  const int n = static_cast<int>(Phi.rows());
  if (n == 0) return f;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(Phi, true);
  if (es.info() != Eigen::Success) throw OperationFailed("Floquet analysis: eigen-analysis of Phi did not converge");
  std::vector<cd> principal(n), lambdas;
  for (int i = 0; i < n; ++i) principal[i] = std::log(cd(es.eigenvalues()(i))) / f.period;
  for (const auto& m : f.constant_modes) lambdas.push_back(m.eigenvalue);
  std::vector<int> match;
  const std::vector<int> shift = resolve_shifts(principal, lambdas, f.fundamental_frequency, &match);
  for (int i = 0; i < n; ++i) {
    FloquetExponent e;
    e.multiplier = es.eigenvalues()(i);
    e.principal = principal[i];
    e.shift = shift[i];
    e.exponent = principal[i] + cd(0.0, shift[i] * f.fundamental_frequency);
    e.frequency = std::abs(e.exponent);
    e.damping = e.frequency > 0.0 ? -e.exponent.real() / e.frequency : 0.0;
    e.vector = es.eigenvectors().col(i);
    bool strip = false;
    const int d = linear::dominant_state(e.vector, f.states, e.frequency, reference_speed, &strip);
    if (std::abs(e.vector(d)) > 0.0) e.vector /= e.vector(d);
    e.label = d < static_cast<int>(f.states.size()) ? (strip ? base_name(f.states[d].name) : f.states[d].name)
                                                    : std::to_string(d);
    e.constant_index = match[i];
    if (match[i] >= 0) {
      e.constant_coefficient = f.constant_modes[match[i]].eigenvalue;
      e.constant_label = f.constant_modes[match[i]].label;
    }
    f.exponents.push_back(std::move(e));
  }
  std::stable_sort(f.exponents.begin(), f.exponents.end(), [](const FloquetExponent& a, const FloquetExponent& b) {
    if (std::abs(a.frequency - b.frequency) > 1e-12 * (1.0 + a.frequency)) return a.frequency < b.frequency;
    return a.exponent.imag() > b.exponent.imag();
  });
  return f;
}

FloquetAnalysis floquet(const linear::Linearizer& lin, const trim::HarmonicBalance& hb, const Eigen::VectorXd& V,
                        const linear::StateSpace& constant, const MonodromyOptions& options, linear::Derivatives d,
                        double step) {
  const double period = linear::fundamental_period(lin.frame(), hb.model().layout().nb);
  const double omega = hb.model().parameters().rotor.omega;
  const double reference_speed = omega * hb.model().parameters().rotor.radius;  // labels: velocities per Omega R
  return floquet([&](double psi) { return linear::linearize_trim(lin, hb, V, psi, d, step).A; }, constant, omega,
                 period, options, reference_speed);
}

std::vector<ExponentComparison> side_by_side(const FloquetAnalysis& f) {
  std::vector<ExponentComparison> out;
  for (const auto& e : f.exponents) out.push_back({e.exponent, e.constant_coefficient, e.label, e.constant_label});
  return out;
}

}  // namespace rotorad::periodic
