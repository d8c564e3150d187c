#include "ad/second_order.h"

#include "ad/jacobian.h"

#include <algorithm>
#include <stdexcept>

namespace rotorad::ad {

#ifdef ROTORAD_FEW_SCALARS

bool has_second_order() { return false; }

JacobianTangents jacobian_tangents(const Model&, const Representation&, const Eigen::VectorXd&, const Eigen::MatrixXd&,
                                   const std::vector<int>&) {
  throw std::logic_error("jacobian_tangents: this build (ROTORAD_FEW_SCALARS) has no second-order scalar");
}

JacobianTangents directional_tangents(const Model&, const Representation&, const Eigen::VectorXd&,
                                      const Eigen::MatrixXd&, const Eigen::MatrixXd&) {
  throw std::logic_error("directional_tangents: this build (ROTORAD_FEW_SCALARS) has no second-order scalar");
}

#else

bool has_second_order() { return true; }

namespace {

void check_tangents(const Layout& L, const Eigen::VectorXd& X, const Eigen::MatrixXd& dX) {
  if (X.size() != L.size_x() || dX.rows() != L.size_x())
    throw std::invalid_argument("jacobian_tangents: X or dX does not fit the model's inputs");
  if (dX.cols() > kTangentDirections)
    throw std::invalid_argument("jacobian_tangents: more tangents than kTangentDirections");
}

// The passes of kSecondOrderChunk Jacobian directions: seed(Xa, start, width, on) sets (on) or
// clears the directions start .. start + width - 1 in Xa's Jacobian parts.
template <class Seed>
JacobianTangents tangent_passes(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                                const Eigen::MatrixXd& dX, int n, Seed seed) {
  using S = SecondOrderScalar;
  const Layout& L = model.layout();
  const int nt = static_cast<int>(dX.cols());
  JacobianTangents out;
  out.dE.resize(L.size_e(), n);
  out.dY.resize(L.size_y(), n);
  out.dE_t.assign(static_cast<size_t>(nt), Eigen::MatrixXd(L.size_e(), n));
  out.dY_t.assign(static_cast<size_t>(nt), Eigen::MatrixXd(L.size_y(), n));

  // the inputs: values carry the tangents, Jacobian directions start at zero
  VectorX<S> Xa(L.size_x()), Ea(L.size_e()), Ya(L.size_y());
  for (int i = 0; i < L.size_x(); ++i) {
    Xa(i) = S(X(i));
    for (int t = 0; t < nt; ++t) Xa(i).t(t) = dX(i, t);
  }
  // (one pass even without directions: the values)
  for (int start = 0; start < std::max(n, 1); start += kSecondOrderChunk) {
    const int width = std::min(kSecondOrderChunk, n - start);
    seed(Xa, start, width, true);
    evaluate<S>(model, rep, Xa, Ea, Ya);
    seed(Xa, start, width, false);
    const auto take = [&](const VectorX<S>& v, Eigen::MatrixXd& d, std::vector<Eigen::MatrixXd>& d_t) {
      for (Eigen::Index i = 0; i < v.size(); ++i)
        for (int j = 0; j < width; ++j) {
          d(i, start + j) = v(i).j(j);
          for (int t = 0; t < nt; ++t) d_t[static_cast<size_t>(t)](i, start + j) = v(i).jt(j, t);
        }
    };
    take(Ea, out.dE, out.dE_t);
    take(Ya, out.dY, out.dY_t);
    if (start == 0) {
      out.E.resize(L.size_e());
      out.Y.resize(L.size_y());
      for (int i = 0; i < L.size_e(); ++i) out.E(i) = Ea(i).v;
      for (int i = 0; i < L.size_y(); ++i) out.Y(i) = Ya(i).v;
    }
    if (n == 0) break;
  }
  return out;
}

}  // namespace

JacobianTangents jacobian_tangents(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                                   const Eigen::MatrixXd& dX, const std::vector<int>& columns) {
  const Layout& L = model.layout();
  check_tangents(L, X, dX);
  for (int c : columns)
    if (c < 0 || c >= L.size_x()) throw std::out_of_range("jacobian_tangents: column out of range");
  return tangent_passes(model, rep, X, dX, static_cast<int>(columns.size()),
                        [&](VectorX<SecondOrderScalar>& Xa, int start, int width, bool on) {
                          for (int j = 0; j < width; ++j)
                            Xa(columns[static_cast<size_t>(start + j)]).j(j) = on ? 1.0 : 0.0;
                        });
}

JacobianTangents directional_tangents(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                                      const Eigen::MatrixXd& dX, const Eigen::MatrixXd& directions) {
  const Layout& L = model.layout();
  check_tangents(L, X, dX);
  if (directions.rows() != L.size_x())
    throw std::invalid_argument("directional_tangents: the directions do not fit the model's inputs");
  // the inputs any direction moves (the others keep their zero Jacobian parts)
  const std::vector<int> moved = moved_inputs(directions);
  return tangent_passes(model, rep, X, dX, static_cast<int>(directions.cols()),
                        [&](VectorX<SecondOrderScalar>& Xa, int start, int width, bool on) {
                          for (int i : moved)
                            for (int j = 0; j < width; ++j) Xa(i).j(j) = on ? directions(i, start + j) : 0.0;
                        });
}

#endif

}  // namespace rotorad::ad
