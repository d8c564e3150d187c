// The linear model's tangents and the bilinear forms' derivatives (linear/linearizer_tangents.h).
#include "linear/linearizer_tangents.h"

#include "ad/jacobian.h"
#include "ad/second_order.h"
#include "core/case_error.h"
#include "core/layout.h"

#include <Eigen/LU>

#include <complex>
#include <stdexcept>

namespace rotorad::linear {

StateSpace LinearizerTangents::linearize_with_tangents(const Eigen::VectorXd& X, const Eigen::MatrixXd& dX,
                                                       const Model& evaluated,
                                                       std::vector<StateSpaceTangent>& tangents) const {
  const Layout& L = lin_->model_->layout();
  if (X.size() != L.size_x()) throw std::invalid_argument("linearize: X has the wrong size");
  if (!lin_->same_layout(evaluated))
    throw std::invalid_argument("linearize_with_tangents: the evaluated model is not a copy of this one");
  const std::vector<int> cols = lin_->columns();
  const ad::JacobianTangents j = ad::jacobian_tangents(evaluated, lin_->representation(), X, dX, cols);
  return lin_->assemble(X, cols, j.dE, j.dY, &j.dE_t, &j.dY_t, &tangents);
}

FormsAt LinearizerTangents::forms_at(const Linearizer::JacobianAt& Jx, const BilinearForms& forms) const {
  using cd = std::complex<double>;
  const Layout& L = lin_->model_->layout();
  const int nq = static_cast<int>(lin_->sel_.q.size()), nv = static_cast<int>(lin_->sel_.v.size()),
            nx = static_cast<int>(lin_->sel_.x.size());
  const int nz = nq + nv + nx, nu = static_cast<int>(lin_->sel_.u.size()),
            neq = static_cast<int>(lin_->sel_.equations.size());
  const int nforms = static_cast<int>(forms.size()), ny = L.size_y();
  const bool with_C = forms.left_C.rows() > 0;
  if (forms.left_A.cols() != nz || forms.right.rows() != nz || forms.left_A.rows() != nforms ||
      (with_C && (forms.left_C.rows() != nforms || forms.left_C.cols() != ny)))
    throw std::invalid_argument("bilinear forms: the vectors do not fit the states and outputs");
  const std::vector<int> cols = lin_->columns();
  lin_->require_finite(Jx);
  const Linearizer::Blocks J = lin_->split(Jx.dE);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu = lin_->factor_mass(J.Macc);

  FormsAt f;
  f.X = Jx.X;
  f.left_C = forms.left_C;
  // each form's direction of X: right_i on the state columns, A_lower right_i on the
  // accelerations (the inputs enter neither A nor C)
  const Eigen::MatrixXd lower_z = nv + nx > 0 ? Eigen::MatrixXd(-lu.solve(J.Ez)) : Eigen::MatrixXd::Zero(0, nz);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(L.size_x(), 2 * nforms);
  f.re_direction.assign(static_cast<size_t>(nforms), -1);
  f.im_direction.assign(static_cast<size_t>(nforms), -1);
  int nd = 0;
  for (int i = 0; i < nforms; ++i) {
    const Eigen::VectorXcd r = forms.right.col(i);
    const Eigen::VectorXcd acc = lower_z.cast<cd>() * r;
    Eigen::VectorXd re = Eigen::VectorXd::Zero(L.size_x()), im = Eigen::VectorXd::Zero(L.size_x());
    for (int j = 0; j < nz; ++j)
      re(cols[static_cast<size_t>(j)]) = r(j).real(), im(cols[static_cast<size_t>(j)]) = r(j).imag();
    for (int k = 0; k < nv + nx; ++k) {
      const int xi = cols[static_cast<size_t>(nz + nu + k)];
      re(xi) = acc(k).real(), im(xi) = acc(k).imag();
    }
    if (!re.isZero(0.0)) D.col(nd) = re, f.re_direction[static_cast<size_t>(i)] = nd++;
    if (!im.isZero(0.0)) D.col(nd) = im, f.im_direction[static_cast<size_t>(i)] = nd++;
  }
  f.directions = D.leftCols(nd);
  // c_i^T = M^-T (left_A,i,lower + left_C,i Y_acc)^T (M real: the real and imaginary parts)
  f.c_t = Eigen::MatrixXcd::Zero(neq, nforms);
  if (nv + nx > 0 && nforms > 0) {
    Eigen::MatrixXcd lower_t = forms.left_A.rightCols(nv + nx).transpose();
    if (with_C) lower_t += Jx.dY.rightCols(nv + nx).transpose().cast<cd>() * forms.left_C.transpose();
    const Eigen::FullPivLU<Eigen::MatrixXd> lu_t(J.Macc.transpose());
    f.c_t = lu_t.solve(Eigen::MatrixXd(lower_t.real())).cast<cd>() +
            cd(0.0, 1.0) * lu_t.solve(Eigen::MatrixXd(lower_t.imag())).cast<cd>();
  }
  return f;
}

namespace {

// left_C,i g_Y d_i - c_i g_E d_i for every form, from the products g_E = G_E directions and g_Y
// = G_Y directions of a Jacobian (or of its derivative) with the forms' directions.
Eigen::VectorXcd forms_of(const FormsAt& f, const std::vector<int>& equations, const Eigen::MatrixXd& g_E,
                          const Eigen::MatrixXd& g_Y) {
  using cd = std::complex<double>;
  const Eigen::Index nforms = static_cast<Eigen::Index>(f.re_direction.size());
  const auto along = [&](const Eigen::MatrixXd& g, Eigen::Index row, Eigen::Index i) {
    const int re = f.re_direction[static_cast<size_t>(i)], im = f.im_direction[static_cast<size_t>(i)];
    return cd(re >= 0 ? g(row, re) : 0.0, im >= 0 ? g(row, im) : 0.0);
  };
  Eigen::VectorXcd out(nforms);
  for (Eigen::Index i = 0; i < nforms; ++i) {
    cd sum = 0.0;
    for (size_t r = 0; r < equations.size(); ++r)
      sum -= f.c_t(static_cast<Eigen::Index>(r), i) * along(g_E, equations[r], i);
    if (f.left_C.rows() > 0)
      for (Eigen::Index y = 0; y < f.left_C.cols(); ++y)
        if (f.left_C(i, y) != 0.0) sum += f.left_C(i, y) * along(g_Y, y, i);
    out(i) = sum;
  }
  return out;
}

}  // namespace

Eigen::MatrixXcd LinearizerTangents::bilinear_tangents(const FormsAt& f, const std::vector<TangentPass>& passes) const {
  Eigen::Index tangents = 0;
  for (const TangentPass& p : passes) {
    if (!p.evaluated || !lin_->same_layout(*p.evaluated))
      throw std::invalid_argument("bilinear_tangents: the evaluated model is not a copy of this one");
    tangents += p.dX.cols();
  }
  const Eigen::Index nforms = static_cast<Eigen::Index>(f.re_direction.size());
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(nforms, tangents);
  if (nforms == 0 || f.directions.cols() == 0) return out;
  Eigen::Index col = 0;
  for (const TangentPass& p : passes) {
    const ad::JacobianTangents j =
        ad::directional_tangents(*p.evaluated, lin_->representation(), f.X, p.dX, f.directions);
    for (size_t t = 0; t < j.dE_t.size(); ++t) out.col(col++) = forms_of(f, lin_->sel_.equations, j.dE_t[t], j.dY_t[t]);
  }
  if (!out.allFinite()) throw OperationFailed("linearization: an eigenvalue derivative is not finite at this state");
  return out;
}

Eigen::VectorXcd LinearizerTangents::bilinear_functional(const FormsAt& f, const Model& evaluated,
                                                         const Eigen::VectorXd& X) const {
  if (!lin_->same_layout(evaluated))
    throw std::invalid_argument("bilinear_functional: the evaluated model's inputs and outputs are not this one's");
  const Eigen::Index nforms = static_cast<Eigen::Index>(f.re_direction.size());
  if (nforms == 0 || f.directions.cols() == 0) return Eigen::VectorXcd::Zero(nforms);
  Eigen::MatrixXd g_E, g_Y;
  ad::directional_jacobian(evaluated, lin_->representation(), X, f.directions, g_E, g_Y);
  const Eigen::VectorXcd out = forms_of(f, lin_->sel_.equations, g_E, g_Y);
  if (!out.allFinite()) throw OperationFailed("linearization: an eigenvalue derivative is not finite at this state");
  return out;
}

}  // namespace rotorad::linear
