#include "ad/jacobian.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotorad::ad {

void evaluate_double(const Model& model, const Representation& rep, const Eigen::VectorXd& X, Eigen::VectorXd& E,
                     Eigen::VectorXd& Y, RotorSummary<double>* summary) {
  E.resize(model.layout().size_e());
  Y.resize(model.layout().size_y());
  evaluate<double>(model, rep, X, E, Y, summary);
}

namespace {

// Columns [begin, end) of columns in passes of N directions (N = 0: one dynamic-size pass),
// into the presized dE and dY; E and Y receive the values when begin == 0.
template <typename Scalar, int N>
void jacobian_range(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                    const std::vector<int>& columns, int begin, int end, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY,
                    Eigen::VectorXd* E, Eigen::VectorXd* Y) {
  const Layout& L = model.layout();
  const int n = end - begin;
  const int width_max = N > 0 ? N : std::max(n, 1);
  VectorX<Scalar> Xa(L.size_x()), Ea(L.size_e()), Ya(L.size_y());
  for (int i = 0; i < L.size_x(); ++i) {
    Xa(i).value() = X(i);
    Xa(i).derivatives().setZero(width_max);
  }
  for (int start = begin; start < begin + std::max(n, 1); start += width_max) {
    const int width = std::min(width_max, end - start);
    for (int j = 0; j < width; ++j) Xa(columns[start + j]).derivatives()(j) = 1.0;
    evaluate<Scalar>(model, rep, Xa, Ea, Ya);
    for (int j = 0; j < width; ++j) Xa(columns[start + j]).derivatives()(j) = 0.0;
    for (int j = 0; j < width; ++j) {
      for (int i = 0; i < L.size_e(); ++i) dE(i, start + j) = Ea(i).derivatives().size() ? Ea(i).derivatives()(j) : 0.0;
      for (int i = 0; i < L.size_y(); ++i) dY(i, start + j) = Ya(i).derivatives().size() ? Ya(i).derivatives()(j) : 0.0;
    }
    if (start == 0) {
      if (E) {
        E->resize(L.size_e());
        for (int i = 0; i < L.size_e(); ++i) (*E)(i) = Ea(i).value();
      }
      if (Y) {
        Y->resize(L.size_y());
        for (int i = 0; i < L.size_y(); ++i) (*Y)(i) = Ya(i).value();
      }
    }
    if (n == 0) break;
  }
}

// Directions g = 0..groups.size()-1 (seed 1 at every index of groups[g]) in passes of N.
template <typename Scalar, int N>
void jacobian_groups(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                     const std::vector<std::vector<int>>& groups, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY,
                     Eigen::VectorXd* E, Eigen::VectorXd* Y) {
  const Layout& L = model.layout();
  const int n = static_cast<int>(groups.size());
  for (const auto& g : groups)
    for (int c : g)
      if (c < 0 || c >= L.size_x()) throw std::out_of_range("jacobian_of_groups: index out of range");
  dE.resize(L.size_e(), n);
  dY.resize(L.size_y(), n);
  VectorX<Scalar> Xa(L.size_x()), Ea(L.size_e()), Ya(L.size_y());
  for (int i = 0; i < L.size_x(); ++i) {
    Xa(i).value() = X(i);
    Xa(i).derivatives().setZero();
  }
  for (int start = 0; start < std::max(n, 1); start += N) {
    const int width = std::min(N, n - start);
    for (int j = 0; j < width; ++j)
      for (int c : groups[start + j]) Xa(c).derivatives()(j) = 1.0;
    evaluate<Scalar>(model, rep, Xa, Ea, Ya);
    for (int j = 0; j < width; ++j)
      for (int c : groups[start + j]) Xa(c).derivatives()(j) = 0.0;
    for (int j = 0; j < width; ++j) {
      for (int i = 0; i < L.size_e(); ++i) dE(i, start + j) = Ea(i).derivatives()(j);
      for (int i = 0; i < L.size_y(); ++i) dY(i, start + j) = Ya(i).derivatives()(j);
    }
    if (start == 0) {
      if (E) *E = Ea.unaryExpr([](const Scalar& v) { return v.value(); });
      if (Y) *Y = Ya.unaryExpr([](const Scalar& v) { return v.value(); });
    }
    if (n == 0) break;
  }
}

// Directions [begin, end) of `directions` (columns) in passes of N into the presized dE, dY.
template <typename Scalar, int N>
void directions_range(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                      const Eigen::MatrixXd& directions, const std::vector<int>& moved, int begin, int end,
                      Eigen::MatrixXd& dE, Eigen::MatrixXd& dY) {
  const Layout& L = model.layout();
  VectorX<Scalar> Xa(L.size_x()), Ea(L.size_e()), Ya(L.size_y());
  for (int i = 0; i < L.size_x(); ++i) {
    Xa(i).value() = X(i);
    Xa(i).derivatives().setZero();
  }
  for (int start = begin; start < end; start += N) {
    const int width = std::min(N, end - start);
    for (int i : moved)
      for (int j = 0; j < width; ++j) Xa(i).derivatives()(j) = directions(i, start + j);
    evaluate<Scalar>(model, rep, Xa, Ea, Ya);
    for (int i : moved) Xa(i).derivatives().setZero();
    for (int j = 0; j < width; ++j) {
      for (int i = 0; i < L.size_e(); ++i) dE(i, start + j) = Ea(i).derivatives()(j);
      for (int i = 0; i < L.size_y(); ++i) dY(i, start + j) = Ya(i).derivatives()(j);
    }
  }
}

// Throws for a column outside X; sizes dE and dY for the columns; returns their count.
int checked_and_sized(const Model& model, const std::vector<int>& columns, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY) {
  const Layout& L = model.layout();
  for (int c : columns)
    if (c < 0 || c >= L.size_x()) throw std::out_of_range("jacobian: column out of range");
  const int n = static_cast<int>(columns.size());
  dE.resize(L.size_e(), n);
  dY.resize(L.size_y(), n);
  return n;
}

template <typename Scalar, int N>
void jacobian_chunked(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                      const std::vector<int>& columns, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY,
                      Eigen::VectorXd* E = nullptr, Eigen::VectorXd* Y = nullptr) {
  const int n = checked_and_sized(model, columns, dE, dY);
  jacobian_range<Scalar, N>(model, rep, X, columns, 0, n, dE, dY, E, Y);
}

}  // namespace

// A pass of 16 directions costs about 1.4 passes of 8 (benchmarks/RESULTS.md), so a remainder of
// at most 8 columns after the 16-wide passes goes in one 8-wide pass (23 columns: 16 + 8 costs
// 2.4 passes of 8 against 2.8 for 16 + 16).
int chunk_split(int columns) {
  if (kChunk == 8) return columns;
  const int remainder = columns % 16;
  return remainder > 0 && remainder <= 8 ? columns - remainder : columns;
}

int chunk_passes(int columns) {
  const int wide = chunk_split(columns);
  return (wide + kChunk - 1) / kChunk + (wide < columns ? 1 : 0);
}

void jacobian(const Model& model, const Representation& rep, const Eigen::VectorXd& X, const std::vector<int>& columns,
              Eigen::MatrixXd& dE, Eigen::MatrixXd& dY, Eigen::VectorXd* E, Eigen::VectorXd* Y) {
#ifdef ROTORAD_FEW_SCALARS
  jacobian_chunked<AutoDiffN<8>, 8>(model, rep, X, columns, dE, dY, E, Y);
#else
  const int n = checked_and_sized(model, columns, dE, dY);
  const int wide = chunk_split(n);
  if (wide > 0 || n == 0) jacobian_range<AutoDiffN<16>, 16>(model, rep, X, columns, 0, wide, dE, dY, E, Y);
  if (wide < n)
    jacobian_range<AutoDiffN<8>, 8>(model, rep, X, columns, wide, n, dE, dY, wide == 0 ? E : nullptr,
                                    wide == 0 ? Y : nullptr);
#endif
}

void jacobian_of_groups(int chunk, const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                        const std::vector<std::vector<int>>& groups, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY,
                        Eigen::VectorXd* E, Eigen::VectorXd* Y) {
  switch (chunk) {
    case 8: return jacobian_groups<AutoDiffN<8>, 8>(model, rep, X, groups, dE, dY, E, Y);
#ifndef ROTORAD_FEW_SCALARS
    case 16: return jacobian_groups<AutoDiffN<16>, 16>(model, rep, X, groups, dE, dY, E, Y);
#endif
    default: throw std::invalid_argument("jacobian_of_groups: chunk must be 8 or 16 (8 in this build)");
  }
}

std::vector<int> moved_inputs(const Eigen::MatrixXd& directions) {
  std::vector<int> moved;
  for (Eigen::Index i = 0; i < directions.rows(); ++i)
    for (Eigen::Index j = 0; j < directions.cols(); ++j)
      if (directions(i, j) != 0.0) {
        moved.push_back(static_cast<int>(i));
        break;
      }
  return moved;
}

void directional_jacobian(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                          const Eigen::MatrixXd& directions, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY) {
  const Layout& L = model.layout();
  if (X.size() != L.size_x() || directions.rows() != L.size_x())
    throw std::invalid_argument("directional_jacobian: X or the directions do not fit the model's inputs");
  const int n = static_cast<int>(directions.cols());
  dE.resize(L.size_e(), n);
  dY.resize(L.size_y(), n);
  const std::vector<int> moved = moved_inputs(directions);
#ifndef ROTORAD_FEW_SCALARS
  const int wide = chunk_split(n);
  directions_range<AutoDiffN<16>, 16>(model, rep, X, directions, moved, 0, wide, dE, dY);
#else
  const int wide = 0;
#endif
  directions_range<AutoDiffN<8>, 8>(model, rep, X, directions, moved, wide, n, dE, dY);
}

int widest_chunk() {
#ifndef ROTORAD_FEW_SCALARS
  return 16;
#else
  return 8;
#endif
}

void jacobian_with_chunk(int chunk, const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                         const std::vector<int>& columns, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY, Eigen::VectorXd* E,
                         Eigen::VectorXd* Y) {
  switch (chunk) {
    case 8: return jacobian_chunked<AutoDiffN<8>, 8>(model, rep, X, columns, dE, dY, E, Y);
#ifndef ROTORAD_FEW_SCALARS
    case 16: return jacobian_chunked<AutoDiffN<16>, 16>(model, rep, X, columns, dE, dY, E, Y);
#else
    case 16: throw std::invalid_argument("jacobian_with_chunk: this build (ROTORAD_FEW_SCALARS) has no 16-wide chunks");
#endif
    case 0: return jacobian_chunked<AutoDiffDynamic, 0>(model, rep, X, columns, dE, dY, E, Y);
    default: throw std::invalid_argument("jacobian_with_chunk: chunk must be 8, 16 or 0 (dynamic)");
  }
}

void central_difference(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                        const std::vector<int>& columns, const std::vector<double>& steps, Eigen::MatrixXd& dE,
                        Eigen::MatrixXd& dY) {
  const Layout& L = model.layout();
  if (steps.size() != columns.size()) throw std::invalid_argument("central_difference: one step per column");
  dE.resize(L.size_e(), columns.size());
  dY.resize(L.size_y(), columns.size());
  Eigen::VectorXd Xp = X, Xm = X, Ep, Em, Yp, Ym;
  for (size_t j = 0; j < columns.size(); ++j) {
    const int c = columns[j];
    Xp(c) = X(c) + steps[j];
    Xm(c) = X(c) - steps[j];
    evaluate_double(model, rep, Xp, Ep, Yp);
    evaluate_double(model, rep, Xm, Em, Ym);
    dE.col(j) = (Ep - Em) / (2.0 * steps[j]);
    dY.col(j) = (Yp - Ym) / (2.0 * steps[j]);
    Xp(c) = Xm(c) = X(c);
  }
}

void forward_difference(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                        const std::vector<int>& columns, const std::vector<double>& steps, Eigen::MatrixXd& dE,
                        Eigen::MatrixXd& dY) {
  const Layout& L = model.layout();
  if (steps.size() != columns.size()) throw std::invalid_argument("forward_difference: one step per column");
  dE.resize(L.size_e(), columns.size());
  dY.resize(L.size_y(), columns.size());
  Eigen::VectorXd E0, Y0, Ep, Yp, Xp = X;
  evaluate_double(model, rep, X, E0, Y0);
  for (size_t j = 0; j < columns.size(); ++j) {
    const int c = columns[j];
    Xp(c) = X(c) + steps[j];
    evaluate_double(model, rep, Xp, Ep, Yp);
    dE.col(j) = (Ep - E0) / steps[j];
    dY.col(j) = (Yp - Y0) / steps[j];
    Xp(c) = X(c);
  }
}

std::vector<double> finite_difference_steps(const Layout& L, const std::vector<int>& columns, const Eigen::VectorXd& X,
                                            const FiniteDifferenceSteps& s) {
  std::vector<double> h;
  for (int c : columns) {
    double base = s.fixed_control;
    if (c < L.rd())
      base = s.rotor;
    else if (c < L.rdd())
      base = s.rotor_rate;
    else if (c < L.f())
      base = s.rotor_accel;
    else if (c < L.fd())
      base = s.fixed;
    else if (c < L.fdd())
      base = s.fixed_rate;
    else if (c < L.x())
      base = s.fixed_accel;
    else if (c < L.xd())
      base = s.augmented;
    else if (c < L.theta())
      base = s.augmented_rate;
    else if (c < L.u())
      base = s.blade_control;
    h.push_back(base * (1.0 + std::abs(X(c))));
  }
  return h;
}

std::vector<int> acceleration_columns(const Layout& L) {
  std::vector<int> c;
  for (int i = 0; i < L.nr; ++i) c.push_back(L.rdd() + i);
  for (int i = 0; i < L.nf; ++i) c.push_back(L.fdd() + i);
  for (int i = 0; i < L.nx; ++i) c.push_back(L.xd() + i);
  return c;
}

Eigen::MatrixXd mass_matrix(const Model& model, const Representation& rep, const Eigen::VectorXd& X) {
  Eigen::MatrixXd dE, dY;
  jacobian(model, rep, X, acceleration_columns(model.layout()), dE, dY);
  return -dE;
}

}  // namespace rotorad::ad
