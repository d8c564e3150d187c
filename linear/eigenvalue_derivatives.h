// First derivatives of the eigenvalues of a real matrix A(p): for a simple eigenvalue
// lambda with right eigenvector v and left eigenvector w (w^H A = lambda w^H),
//   d lambda / dp = w^H (dA/dp) v / (w^H v),
// and of its natural frequency |lambda| and damping ratio -Re(lambda)/|lambda|. A repeated
// eigenvalue has no derivative of its own; where it is semisimple (its group of m equal
// eigenvalues has m independent eigenvectors V_g, left vectors W_g with W_g V_g = I, as identical
// blades or the symmetric modes of a hovering rotor give), the group splits along dA as
// lambda + h mu_k + O(h^2), mu_k the eigenvalues of W_g dA V_g: those are the group's derivatives
// along that direction, given in ascending order (real part, then imaginary), which need not
// follow any one member. A defective eigenvalue has none: it is marked and its derivatives are
// NaN, never a number that looks valid.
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
  // Repeated eigenvalues: each one's group (the indices of its equal eigenvalues, itself included;
  // one index for a simple eigenvalue), and whether the group is semisimple (its derivatives are
  // the group's, above) rather than defective.
  std::vector<std::vector<Eigen::Index>> group;
  std::vector<bool> semisimple;
  Eigen::VectorXd separation, condition;
};

// Thresholds: an eigenvalue closer than repeat_tolerance * max(1, |A|) to another one is
// repeated; one whose condition number exceeds max_condition is treated as defective.
EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& A, double repeat_tolerance = 1e-8,
                                       double max_condition = 1e10);

// d lambda_i / dp for every eigenvalue: a simple one's own, a semisimple group's the group's in
// ascending order, NaN + NaN i where defective or not finite.
Eigen::VectorXcd eigenvalue_derivatives(const EigenDecomposition& e, const Eigen::MatrixXd& dA);

// A semisimple group's derivatives from its block M = W_g dA V_g (m x m, rows and columns in the
// group's order): the eigenvalues of M in ascending order.
Eigen::VectorXcd group_derivatives(const Eigen::MatrixXcd& block);

// d|lambda| and d(-Re lambda / |lambda|) from lambda and d lambda (NaN for lambda = 0).
double frequency_derivative(std::complex<double> lambda, std::complex<double> dlambda);
double damping_derivative(std::complex<double> lambda, std::complex<double> dlambda);

}  // namespace rotorad::linear
