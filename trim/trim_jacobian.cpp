#include "trim/trim_jacobian.h"

#include <algorithm>
#include <random>
#include <set>

namespace rotorad::trim {

TrimSparseJacobian::TrimSparseJacobian(const HarmonicBalance& hb, const Eigen::VectorXd& V, int probes,
                                       unsigned seed)
    : hb_(&hb) {
  const int m = hb.equations(), n = hb.unknowns();
  std::vector<std::set<int>> rows(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int p = 0; p < std::max(probes, 1); ++p) {
    Eigen::VectorXd Vp = V;
    for (int j = 0; j < n; ++j) Vp(j) += u(rng) * (0.05 * std::abs(V(j)) + 0.01);
    const Eigen::MatrixXd J = hb.jacobian(Vp);
    setup_chunks_ += (n + kChunk - 1) / kChunk;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j)
        if (J(i, j) != 0.0) rows[i].insert(j);
  }
  pattern_.rows = m;
  pattern_.cols = n;
  pattern_.columns_of_row.resize(m);
  for (int i = 0; i < m; ++i) pattern_.columns_of_row[i].assign(rows[i].begin(), rows[i].end());
  colours_ = ad::colour_columns(pattern_);
  colour_count_ = colours_.empty() ? 0 : *std::max_element(colours_.begin(), colours_.end()) + 1;
  // column-major structure
  std::vector<std::vector<int>> rows_of_col(n);
  for (int i = 0; i < m; ++i)
    for (int j : pattern_.columns_of_row[i]) rows_of_col[j].push_back(i);
  for (int j = 0; j < n; ++j)
    for (int i : rows_of_col[j]) row_.push_back(i), col_.push_back(j);
}

void TrimSparseJacobian::evaluate(const Eigen::VectorXd& V, std::vector<double>& values, Eigen::VectorXd* F) const {
  using Scalar = AutoDiffN<kChunk>;
  const int n = cols();
  VectorX<Scalar> Va(n), Fa;
  values.assign(row_.size(), 0.0);
  for (int first = 0; first < colour_count_; first += kChunk) {
    for (int j = 0; j < n; ++j) {
      Va(j).value() = V(j);
      Va(j).derivatives().setZero();
      const int d = colours_[j] - first;
      if (d >= 0 && d < kChunk) Va(j).derivatives()(d) = 1.0;
    }
    hb_->residual<Scalar>(Va, Fa);
    if (F && first == 0) {
      F->resize(Fa.size());
      for (int i = 0; i < Fa.size(); ++i) (*F)(i) = Fa(i).value();
    }
    for (size_t k = 0; k < row_.size(); ++k) {
      const int d = colours_[col_[k]] - first;
      if (d >= 0 && d < kChunk) values[k] = Fa(row_[k]).derivatives()(d);
    }
  }
}

}  // namespace rotorad::trim
