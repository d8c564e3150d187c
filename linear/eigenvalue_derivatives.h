// First derivatives of the eigenvalues of a real matrix A(p): for a simple eigenvalue
// lambda with right eigenvector v and left eigenvector w (w^H A = lambda w^H),
//   d lambda / dp = w^H (dA/dp) v / (w^H v),
// and of its natural frequency |lambda| and damping ratio -Re(lambda)/|lambda|. A repeated or
// defective eigenvalue has no such derivative (it is not differentiable in general): it is marked
// and its derivatives are NaN, never a number that looks valid.
#pragma once

#include <Eigen/Core>

#include <complex>
#include <string>
#include <vector>

namespace rotorad::linear {

struct EigenDecomposition {
  Eigen::VectorXcd eigenvalues;  // sorted by increasing |lambda|, then decreasing Im (as modes())
  Eigen::MatrixXcd right;        // columns v_i
  Eigen::MatrixXcd left;         // rows w_i^H, scaled so that left * right = I
  // Per eigenvalue: simple (differentiable) or not, and why not; the distance to the nearest
  // other eigenvalue; the eigenvalue's condition number |w| |v| / |w^H v| (1 for a normal A).
  std::vector<bool> simple;
  std::vector<std::string> reason;
  Eigen::VectorXd separation, condition;
};

// Thresholds: an eigenvalue closer than repeat_tolerance * max(1, |A|) to another one is
// repeated; one whose condition number exceeds max_condition is treated as defective.
EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& A, double repeat_tolerance = 1e-8,
                                       double max_condition = 1e10);

// d lambda_i / dp for every eigenvalue (NaN + NaN i where not simple).
Eigen::VectorXcd eigenvalue_derivatives(const EigenDecomposition& e, const Eigen::MatrixXd& dA);

// d|lambda| and d(-Re lambda / |lambda|) from lambda and d lambda (NaN for lambda = 0).
double frequency_derivative(std::complex<double> lambda, std::complex<double> dlambda);
double damping_derivative(std::complex<double> lambda, std::complex<double> dlambda);

}  // namespace rotorad::linear
