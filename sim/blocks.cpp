#include "sim/blocks.h"
#include "core/case_error.h"

#include <fmt/core.h>

#include <stdexcept>

namespace rotorad::sim {

namespace {

// The linear block as a template on the scalar, so that it goes through the same adapter as a
// user block (its AD Jacobians are then exact by construction, and tested like any other).
struct LinearDynamics {
  Eigen::MatrixXd A, B, C, D;
  // Scalar loops rather than Eigen products: with AutoDiffScalar<VectorXd>, a product whose
  // derivatives are empty added to one whose derivatives are not can lose them (Eigen 3.4's
  // product kernels skip make_coherent); scalar operations are coherent.
  template <class T>
  static void affine(const Eigen::MatrixXd& M, const VectorX<T>& a, const Eigen::MatrixXd& N, const VectorX<T>& b,
                     VectorX<T>& out) {
    out.resize(M.rows());
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      T s(0.0);
      for (Eigen::Index j = 0; j < M.cols(); ++j)
        if (M(i, j) != 0.0) s += M(i, j) * a(j);
      for (Eigen::Index j = 0; j < N.cols(); ++j)
        if (N(i, j) != 0.0) s += N(i, j) * b(j);
      out(i) = s;
    }
  }
  template <class T>
  void operator()(const VectorX<T>& x, const VectorX<T>& u, VectorX<T>& x_dot, VectorX<T>& y) const {
    affine(A, x, B, u, x_dot);
    affine(C, x, D, u, y);
  }
};

}  // namespace

std::shared_ptr<const Block> linear_block(std::string name, Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C,
                                          Eigen::MatrixXd D) {
  const auto n = A.rows(), m = B.cols(), p = C.rows();
  if (A.cols() != n) throw InvalidInput(fmt::format("block {}: A is {}x{}, not square", name, A.rows(), A.cols()));
  if (B.rows() != n)
    throw InvalidInput(fmt::format("block {}: B has {} rows, A has {} (one per state)", name, B.rows(), n));
  if (C.cols() != n) throw InvalidInput(fmt::format("block {}: C has {} columns, A has {} states", name, C.cols(), n));
  if (D.rows() != p || D.cols() != m)
    throw InvalidInput(fmt::format("block {}: D is {}x{}, expected {}x{} (outputs of C by inputs of B)", name, D.rows(),
                                   D.cols(), p, m));
  if (!A.allFinite() || !B.allFinite() || !C.allFinite() || !D.allFinite())
    throw InvalidInput(fmt::format("block {}: the matrices must be finite", name));
  const bool feedthrough = (D.array() != 0.0).any();
  return std::make_shared<BlockAdapter<LinearDynamics>>(
      LinearDynamics{std::move(A), std::move(B), std::move(C), std::move(D)}, std::move(name), int(n), int(m), int(p),
      feedthrough);
}

std::shared_ptr<const Block> identity_block(std::string name, int size) {
  return linear_block(std::move(name), Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, size), Eigen::MatrixXd(size, 0),
                      Eigen::MatrixXd::Identity(size, size));
}

std::shared_ptr<const Block> zero_block(std::string name, int inputs, int outputs) {
  return linear_block(std::move(name), Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, inputs), Eigen::MatrixXd(outputs, 0),
                      Eigen::MatrixXd::Zero(outputs, inputs));
}

void evaluate_block(const Block& b, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& x_dot,
                    Eigen::VectorXd& y) {
  if (x.size() != b.states() || u.size() != b.inputs())
    throw std::invalid_argument(fmt::format("block {}: called with {} states and {} inputs, it has {} and {}", b.name(),
                                            x.size(), u.size(), b.states(), b.inputs()));
  b.evaluate(x, u, x_dot, y);
  if (x_dot.size() != b.states() || y.size() != b.outputs())
    throw std::runtime_error(fmt::format("block {}: returned {} state rates and {} outputs, expected {} and {}",
                                         b.name(), x_dot.size(), y.size(), b.states(), b.outputs()));
}

BlockLinearization linearize_block(const Block& b, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  const int nx = b.states(), nu = b.inputs(), ny = b.outputs(), n = nx + nu;
  if (x.size() != nx || u.size() != nu)
    throw std::invalid_argument(fmt::format("block {}: linearized with {} states and {} inputs, it has {} and {}",
                                            b.name(), x.size(), u.size(), nx, nu));
  VectorX<AutoDiffDynamic> xa(nx), ua(nu), dxa, ya;
  for (int i = 0; i < nx; ++i) xa(i) = AutoDiffDynamic(x(i), n, i);
  for (int j = 0; j < nu; ++j) ua(j) = AutoDiffDynamic(u(j), n, nx + j);
  b.evaluate(xa, ua, dxa, ya);
  if (dxa.size() != nx || ya.size() != ny)
    throw std::runtime_error(fmt::format("block {}: returned {} state rates and {} outputs, expected {} and {}",
                                         b.name(), dxa.size(), ya.size(), nx, ny));
  BlockLinearization L;
  L.A.resize(nx, nx), L.B.resize(nx, nu), L.C.resize(ny, nx), L.D.resize(ny, nu);
  L.x_dot.resize(nx), L.y.resize(ny);
  // A constant output (e.g. the zero block) has an empty derivative vector.
  auto row = [n](const AutoDiffDynamic& v) {
    return v.derivatives().size() == n ? Eigen::VectorXd(v.derivatives()) : Eigen::VectorXd(Eigen::VectorXd::Zero(n));
  };
  for (int i = 0; i < nx; ++i) {
    const Eigen::VectorXd d = row(dxa(i));
    L.A.row(i) = d.head(nx).transpose(), L.B.row(i) = d.tail(nu).transpose(), L.x_dot(i) = dxa(i).value();
  }
  for (int i = 0; i < ny; ++i) {
    const Eigen::VectorXd d = row(ya(i));
    L.C.row(i) = d.head(nx).transpose(), L.D.row(i) = d.tail(nu).transpose(), L.y(i) = ya(i).value();
  }
  return L;
}

}  // namespace rotorad::sim
