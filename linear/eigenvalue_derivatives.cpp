#include "linear/eigenvalue_derivatives.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace rotorad::linear {

EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& A, double repeat_tolerance, double max_condition) {
  EigenDecomposition d;
  const Eigen::Index n = A.rows();
  d.eigenvalues.resize(n);
  d.right.resize(n, n);
  d.left.resize(n, n);
  d.simple.assign(static_cast<size_t>(n), true);
  d.reason.assign(static_cast<size_t>(n), "");
  d.separation = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  d.condition = Eigen::VectorXd::Ones(n);
  if (n == 0) return d;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  const Eigen::VectorXcd lambda = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  std::vector<Eigen::Index> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    const double fa = std::abs(lambda(a)), fb = std::abs(lambda(b));
    if (fa != fb) return fa < fb;
    return lambda(a).imag() > lambda(b).imag();
  });
  for (Eigen::Index k = 0; k < n; ++k) {
    d.eigenvalues(k) = lambda(order[static_cast<size_t>(k)]);
    d.right.col(k) = V.col(order[static_cast<size_t>(k)]);
  }
  // The left eigenvectors are the rows of V^-1 (normalised so that W V = I); a defective A has a
  // (numerically) singular V, which shows as huge condition numbers below.
  const Eigen::FullPivLU<Eigen::MatrixXcd> lu(d.right);
  if (lu.rank() == n) d.left = lu.inverse();
  const double scale = std::max(1.0, A.cwiseAbs().rowwise().sum().maxCoeff());
  // the groups of repeated eigenvalues: closer than the tolerance, transitively
  d.group.assign(static_cast<size_t>(n), {});
  d.semisimple.assign(static_cast<size_t>(n), false);
  std::vector<Eigen::Index> root(static_cast<size_t>(n));
  std::iota(root.begin(), root.end(), 0);
  const auto find = [&](Eigen::Index i) {
    while (root[static_cast<size_t>(i)] != i) i = root[static_cast<size_t>(i)];
    return i;
  };
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j)
      if (std::abs(d.eigenvalues(i) - d.eigenvalues(j)) <= repeat_tolerance * scale)
        root[static_cast<size_t>(find(j))] = find(i);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      if (find(j) == find(i)) d.group[static_cast<size_t>(i)].push_back(j);
  for (Eigen::Index i = 0; i < n; ++i) {
    const size_t si = static_cast<size_t>(i);
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i) d.separation(i) = std::min(d.separation(i), std::abs(d.eigenvalues(i) - d.eigenvalues(j)));
    if (lu.rank() < n) {
      d.condition(i) = std::numeric_limits<double>::infinity();
    } else {
      const double wv = std::abs((d.left.row(i) * d.right.col(i))(0));  // 1 by construction
      d.condition(i) = d.left.row(i).norm() * d.right.col(i).norm() / wv;
    }
    if (!std::isfinite(d.eigenvalues(i).real()) || !std::isfinite(d.eigenvalues(i).imag())) {
      d.simple[si] = false;
      d.reason[si] = "not finite";
    } else if (d.group[si].size() > 1) {
      d.simple[si] = false;
      // semisimple: the group's eigenvectors independent (their matrix well conditioned) and the
      // left vectors there (V invertible)
      const auto& g = d.group[si];
      Eigen::MatrixXcd Vg(n, static_cast<Eigen::Index>(g.size()));
      for (size_t k = 0; k < g.size(); ++k) Vg.col(static_cast<Eigen::Index>(k)) = d.right.col(g[k]).normalized();
      const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(Vg);
      const Eigen::VectorXd sv = svd.singularValues();
      const bool independent = lu.rank() == n && sv(sv.size() - 1) * max_condition > sv(0);
      d.semisimple[si] = independent;
      d.reason[si] = independent ? "repeated eigenvalue, semisimple (a group of " + std::to_string(g.size()) +
                                       "): the group's derivatives, in ascending order"
                                 : "repeated, defective eigenvalue (not differentiable)";
    } else if (!(d.condition(i) <= max_condition)) {
      d.simple[si] = false;
      d.reason[si] = "defective or nearly defective eigenvalue (condition number above the limit)";
    }
  }
  return d;
}

Eigen::VectorXcd eigenvalue_derivatives(const EigenDecomposition& e, const Eigen::MatrixXd& dA) {
  const Eigen::Index n = e.eigenvalues.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXcd out(n);
  const Eigen::MatrixXcd dAc = dA.cast<std::complex<double>>();
  for (Eigen::Index i = 0; i < n; ++i) {
    const size_t si = static_cast<size_t>(i);
    if (e.simple[si]) {
      out(i) = (e.left.row(i) * dAc * e.right.col(i))(0);       // w_i^H v_i = 1 by construction of `left`
    } else if (e.semisimple[si] && e.group[si].front() == i) {  // the group, once, at its first member
      const auto& g = e.group[si];
      const Eigen::Index m = static_cast<Eigen::Index>(g.size());
      Eigen::MatrixXcd W(m, n), V(n, m);
      for (Eigen::Index k = 0; k < m; ++k) {
        W.row(k) = e.left.row(g[static_cast<size_t>(k)]);
        V.col(k) = e.right.col(g[static_cast<size_t>(k)]);
      }
      const Eigen::VectorXcd mu = group_derivatives(W * dAc * V);
      for (Eigen::Index k = 0; k < m; ++k) out(g[static_cast<size_t>(k)]) = mu(k);
    } else if (!e.semisimple[si]) {
      out(i) = {nan, nan};
    }
  }
  return out;
}

Eigen::VectorXcd group_derivatives(const Eigen::MatrixXcd& block) {
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(block, false);
  Eigen::VectorXcd mu = es.eigenvalues();
  std::sort(mu.data(), mu.data() + mu.size(), [](const std::complex<double>& a, const std::complex<double>& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return mu;
}

double frequency_derivative(std::complex<double> lambda, std::complex<double> dlambda) {
  const double f = std::abs(lambda);
  if (!(f > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return (lambda.real() * dlambda.real() + lambda.imag() * dlambda.imag()) / f;
}

double damping_derivative(std::complex<double> lambda, std::complex<double> dlambda) {
  const double f = std::abs(lambda);
  if (!(f > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double df = frequency_derivative(lambda, dlambda);
  return -dlambda.real() / f + lambda.real() * df / (f * f);
}

}  // namespace rotorad::linear
