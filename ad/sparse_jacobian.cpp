#include "ad/sparse_jacobian.h"

#include "ad/colpack_plugin.h"
#include "core/plugin_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <stdexcept>

namespace rotorad::ad {

namespace {

// librotorad_colpack.so (ad/colpack_plugin.h), opened on the first colouring of the process and
// kept; PluginUnavailable naming the plugin and every place tried when it cannot be opened.
rotorad_colpack_colour_fn colpack_colour() {
  static const rotorad_colpack_colour_fn f = [] {
    const Plugin p = open_plugin("librotorad_colpack.so", "the column colouring of sparse Jacobians, with ColPack",
                                 RTLD_NOW | RTLD_LOCAL);
    return reinterpret_cast<rotorad_colpack_colour_fn>(plugin_symbol(p, "rotorad_colpack_colour_columns"));
  }();
  return f;
}

}  // namespace

void load_colouring() { colpack_colour(); }

int SparsityPattern::nonzeros() const {
  int n = 0;
  for (const auto& r : columns_of_row) n += static_cast<int>(r.size());
  return n;
}

SparsityPattern detect_sparsity(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                                const std::vector<int>& columns, int probes, unsigned seed) {
  const Layout& L = model.layout();
  SparsityPattern p;
  p.rows = L.size_e() + L.size_y();
  p.cols = static_cast<int>(columns.size());
  std::vector<std::set<int>> nz(p.rows);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k <= probes; ++k) {
    Eigen::VectorXd Xp = X;
    if (k > 0)
      for (int i = 0; i < Xp.size(); ++i) Xp(i) += 0.05 * (1.0 + std::abs(X(i))) * u(gen);
    Eigen::MatrixXd dE, dY;
    jacobian(model, rep, Xp, columns, dE, dY);
    for (int j = 0; j < p.cols; ++j) {
      for (int i = 0; i < L.size_e(); ++i)
        if (dE(i, j) != 0.0) nz[i].insert(j);
      for (int i = 0; i < L.size_y(); ++i)
        if (dY(i, j) != 0.0) nz[L.size_e() + i].insert(j);
    }
  }
  p.columns_of_row.resize(p.rows);
  for (int i = 0; i < p.rows; ++i) p.columns_of_row[i].assign(nz[i].begin(), nz[i].end());
  return p;
}

std::vector<int> colour_columns(const SparsityPattern& p) {
  std::vector<int> colours(p.cols, 0);
  if (p.cols == 0) return colours;
  // ColPack's compressed-row input: row i holds its count, then its column indices.
  std::vector<std::vector<unsigned int>> storage(p.rows);
  std::vector<unsigned int*> rows(p.rows);
  for (int i = 0; i < p.rows; ++i) {
    storage[i].push_back(static_cast<unsigned int>(p.columns_of_row[i].size()));
    for (int j : p.columns_of_row[i]) storage[i].push_back(static_cast<unsigned int>(j));
    rows[i] = storage[i].data();
  }
  // (serial, largest first: ad/colpack_plugin.cpp)
  std::vector<int> raw(static_cast<size_t>(p.cols), -1);
  std::array<char, 512> error{};
  if (colpack_colour()(p.rows, p.cols, rows.data(), raw.data(), error.data(), error.size()) != 0)
    throw std::runtime_error(error.data());
  // renumber to 0..k-1 in order of first appearance
  std::vector<int> map;
  const int max_colour = *std::max_element(raw.begin(), raw.end());
  map.assign(static_cast<size_t>(std::max(0, max_colour) + 1), -1);
  int next = 0;
  for (int j = 0; j < p.cols; ++j) {
    int& m = map.at(static_cast<size_t>(std::max(0, raw[j])));
    if (m < 0) m = next++;
    colours[j] = m;
  }
  if (!colouring_is_valid(p, colours)) throw std::runtime_error("ColPack colouring is not structurally orthogonal");
  return colours;
}

bool colouring_is_valid(const SparsityPattern& p, const std::vector<int>& colours) {
  if (static_cast<int>(colours.size()) != p.cols) return false;
  for (const auto& row : p.columns_of_row) {
    std::set<int> seen;
    for (int j : row)
      if (!seen.insert(colours[j]).second) return false;
  }
  return true;
}

SparseJacobian::SparseJacobian(const Model& model, const Representation& rep, std::vector<int> columns,
                               SparsityPattern pattern)
    : model_(&model), rep_(rep), columns_(std::move(columns)), pattern_(std::move(pattern)) {
  build();
}

SparseJacobian::SparseJacobian(const Model& model, const Representation& rep, std::vector<int> columns,
                               const Eigen::VectorXd& X)
    : model_(&model), rep_(rep), columns_(std::move(columns)) {
  pattern_ = detect_sparsity(model, rep, X, columns_);
  build();
}

void SparseJacobian::build() {
  if (pattern_.cols != static_cast<int>(columns_.size()))
    throw std::invalid_argument("SparseJacobian: pattern and columns disagree");
  colours_ = colour_columns(pattern_);
  colour_count_ = colours_.empty() ? 0 : *std::max_element(colours_.begin(), colours_.end()) + 1;
  // CSC structure
  std::vector<std::vector<int>> rows_of_col(pattern_.cols);
  for (int i = 0; i < pattern_.rows; ++i)
    for (int j : pattern_.columns_of_row[i]) rows_of_col[j].push_back(i);
  row_.clear();
  col_.clear();
  std::vector<int> entry_colour;
  for (int j = 0; j < pattern_.cols; ++j)
    for (int i : rows_of_col[j]) {
      row_.push_back(i);
      col_.push_back(j);
      entry_colour.push_back(colours_[j]);
    }
  chunks_.clear();
  for (int first = 0; first < colour_count_; first += kChunk) {
    Chunk c;
    c.first_colour = first;
    c.width = std::min(kChunk, colour_count_ - first);
    for (int j = 0; j < pattern_.cols; ++j)
      if (colours_[j] >= first && colours_[j] < first + c.width) {
        c.seeded_columns.push_back(j);
        c.seeded_directions.push_back(colours_[j] - first);
      }
    for (size_t k = 0; k < row_.size(); ++k)
      if (entry_colour[k] >= first && entry_colour[k] < first + c.width) {
        c.entries.push_back(static_cast<int>(k));
        c.entry_directions.push_back(entry_colour[k] - first);
      }
    chunks_.push_back(std::move(c));
  }
}

void SparseJacobian::evaluate(const Eigen::VectorXd& X, std::vector<double>& values, Eigen::VectorXd* E,
                              Eigen::VectorXd* Y) const {
  using Scalar = AutoDiffN<kChunk>;
  const Layout& L = model_->layout();
  values.assign(row_.size(), 0.0);
  VectorX<Scalar> Xa(L.size_x()), Ea(L.size_e()), Ya(L.size_y());
  for (int i = 0; i < L.size_x(); ++i) {
    Xa(i).value() = X(i);
    Xa(i).derivatives().setZero();
  }
  const int ne = L.size_e();
  auto output = [&](int row) -> const Scalar& { return row < ne ? Ea(row) : Ya(row - ne); };
  bool have_values = false;
  for (const Chunk& c : chunks_) {
    for (size_t s = 0; s < c.seeded_columns.size(); ++s)
      Xa(columns_[c.seeded_columns[s]]).derivatives()(c.seeded_directions[s]) = 1.0;
    rotorad::evaluate<Scalar>(*model_, rep_, Xa, Ea, Ya);
    for (size_t s = 0; s < c.seeded_columns.size(); ++s)
      Xa(columns_[c.seeded_columns[s]]).derivatives()(c.seeded_directions[s]) = 0.0;
    for (size_t e = 0; e < c.entries.size(); ++e)
      values[c.entries[e]] = output(row_[c.entries[e]]).derivatives()(c.entry_directions[e]);
    if (!have_values) {
      if (E) {
        E->resize(ne);
        for (int i = 0; i < ne; ++i) (*E)(i) = Ea(i).value();
      }
      if (Y) {
        Y->resize(L.size_y());
        for (int i = 0; i < L.size_y(); ++i) (*Y)(i) = Ya(i).value();
      }
      have_values = true;
    }
  }
  if (!have_values && (E || Y)) {
    Eigen::VectorXd e, y;
    evaluate_double(*model_, rep_, X, e, y);
    if (E) *E = e;
    if (Y) *Y = y;
  }
}

void SparseJacobian::evaluate(const Eigen::VectorXd& X, Eigen::SparseMatrix<double>& J) const {
  std::vector<double> values;
  evaluate(X, values);
  if (J.rows() != rows() || J.cols() != cols() || J.nonZeros() != nonzeros()) {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(values.size());
    for (size_t k = 0; k < values.size(); ++k) t.emplace_back(row_[k], col_[k], 1.0);
    J.resize(rows(), cols());
    J.setFromTriplets(t.begin(), t.end());
    J.makeCompressed();
  }
  // CSC order of the structure equals Eigen's column-major storage order
  std::copy(values.begin(), values.end(), J.valuePtr());
}

}  // namespace rotorad::ad
