#include "linear/eigenvalue_derivatives.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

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
    } else if (d.separation(i) <= repeat_tolerance * scale) {
      d.simple[si] = false;
      d.reason[si] = "repeated eigenvalue (not differentiable)";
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
    if (!e.simple[static_cast<size_t>(i)]) {
      out(i) = {nan, nan};
      continue;
    }
    // w_i^H v_i = 1 by construction of `left`
    out(i) = (e.left.row(i) * dAc * e.right.col(i))(0);
  }
  return out;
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
