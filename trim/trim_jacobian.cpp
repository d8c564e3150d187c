#include "trim/trim_jacobian.h"

#include <algorithm>
#include <random>
#include <set>
#include <sstream>

namespace rotorad::trim {

std::shared_ptr<const TrimJacobianStructure> probe_structure(const HarmonicBalance& hb, const Eigen::VectorXd& V,
                                                             int probes, unsigned seed, bool dense_without_saving) {
  auto s = std::make_shared<TrimJacobianStructure>();
  const int m = hb.equations(), n = hb.unknowns();
  std::vector<std::set<int>> rows(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int p = 0; p < std::max(probes, 1); ++p) {
    Eigen::VectorXd Vp = V;
    for (int j = 0; j < n; ++j) Vp(j) += u(rng) * (0.05 * std::abs(V(j)) + 0.01);
    const Eigen::MatrixXd J = hb.jacobian(Vp);
    s->setup_chunks += ad::chunk_passes(n);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j)
        if (J(i, j) != 0.0) rows[i].insert(j);
  }
  s->pattern.rows = m;
  s->pattern.cols = n;
  s->pattern.columns_of_row.resize(m);
  for (int i = 0; i < m; ++i) s->pattern.columns_of_row[i].assign(rows[i].begin(), rows[i].end());
  s->colours = ad::colour_columns(s->pattern);
  s->colour_count = s->colours.empty() ? 0 : *std::max_element(s->colours.begin(), s->colours.end()) + 1;
  if (dense_without_saving && ad::chunk_passes(s->colour_count) >= ad::chunk_passes(n)) {
    for (int i = 0; i < m; ++i) {
      s->pattern.columns_of_row[i].resize(n);
      for (int j = 0; j < n; ++j) s->pattern.columns_of_row[i][j] = j;
    }
    for (int j = 0; j < n; ++j) s->colours[j] = j;
    s->colour_count = n;
  }
  // column-major structure
  std::vector<std::vector<int>> rows_of_col(n);
  for (int i = 0; i < m; ++i)
    for (int j : s->pattern.columns_of_row[i]) rows_of_col[j].push_back(i);
  for (int j = 0; j < n; ++j)
    for (int i : rows_of_col[j]) s->row.push_back(i), s->col.push_back(j);
  return s;
}

namespace {

// The full dense pattern: every column its own colour.
void make_dense(TrimJacobianStructure& s, int m, int n) {
  s.pattern.rows = m;
  s.pattern.cols = n;
  s.pattern.columns_of_row.assign(m, std::vector<int>(n));
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) s.pattern.columns_of_row[i][j] = j;
  s.colours.resize(n);
  for (int j = 0; j < n; ++j) s.colours[j] = j;
  s.colour_count = n;
  s.row.clear();
  s.col.clear();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) s.row.push_back(i), s.col.push_back(j);
}

}  // namespace

std::shared_ptr<const TrimJacobianStructure> probe_structure_at_start(const HarmonicBalance& hb,
                                                                      const Eigen::VectorXd& V,
                                                                      Eigen::MatrixXd* J_at_V) {
  const int m = hb.equations(), n = hb.unknowns();
  Eigen::MatrixXd J = hb.jacobian(V);
  const int chunks = ad::chunk_passes(n);
  ad::SparsityPattern at_v;
  at_v.rows = m;
  at_v.cols = n;
  at_v.columns_of_row.resize(m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      if (J(i, j) != 0.0) at_v.columns_of_row[i].push_back(j);
  const std::vector<int> colours = ad::colour_columns(at_v);
  const int colour_count = colours.empty() ? 0 : *std::max_element(colours.begin(), colours.end()) + 1;
  if (ad::chunk_passes(colour_count) >= chunks) {
    auto s = std::make_shared<TrimJacobianStructure>();
    make_dense(*s, m, n);
    s->setup_chunks = chunks;
    if (J_at_V) *J_at_V = std::move(J);
    return s;
  }
  // sparse enough to pay: the perturbed probe, whose pattern does not hang on zeros at V
  auto s = std::make_shared<TrimJacobianStructure>(*probe_structure(hb, V, 1, 7, true));
  s->setup_chunks += chunks;
  if (J_at_V) J_at_V->resize(0, 0);
  return s;
}

std::string TrimStructureCache::key(const HarmonicBalance& hb) {
  std::ostringstream k;
  k << static_cast<const void*>(&hb.model()) << '|' << hb.settings().harmonics << '|' << hb.azimuth_points() << '|';
  for (const auto& name : hb.unknown_names()) k << name << ',';
  k << '|';
  for (const auto& name : hb.equation_names()) k << name << ',';
  k << '|';
  // a scheduled surface makes i_TS depend on the controls and the attitude
  for (int x : hb.scheduled_inputs()) k << x << ',';
  k << '|';
  // exact zeros of the base state (hover, no climb, no wind, ...) make derivatives vanish identically
  const Eigen::VectorXd& base = hb.base_state();
  for (int i = 0; i < base.size(); ++i) k << (base(i) == 0.0 ? '0' : '1');
  return k.str();
}

std::shared_ptr<const TrimJacobianStructure> TrimStructureCache::get(const HarmonicBalance& hb,
                                                                     const Eigen::VectorXd& V, bool* probed,
                                                                     Eigen::MatrixXd* J_at_V) {
  const std::string k = key(hb);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(k);
    if (it != entries_.end()) {
      if (probed) *probed = false;
      if (J_at_V) J_at_V->resize(0, 0);
      return it->second;
    }
  }
  // probe outside the lock (it evaluates the model); a concurrent probe of the same key keeps
  // the first structure stored
  Eigen::MatrixXd J;
  auto s = probe_structure_at_start(hb, V, &J);
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto [it, inserted] = entries_.emplace(k, std::move(s));
  if (probed) *probed = inserted;
  // J(V) belongs to the structure this call stored (a concurrent probe's is the same pattern)
  if (J_at_V) {
    if (inserted)
      *J_at_V = std::move(J);
    else
      J_at_V->resize(0, 0);
  }
  return it->second;
}

size_t TrimStructureCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

TrimSparseJacobian::TrimSparseJacobian(const HarmonicBalance& hb, const Eigen::VectorXd& V, int probes, unsigned seed)
    : TrimSparseJacobian(hb, probe_structure(hb, V, probes, seed), true) {}

TrimSparseJacobian::TrimSparseJacobian(const HarmonicBalance& hb,
                                       std::shared_ptr<const TrimJacobianStructure> structure, bool count_setup)
    : hb_(&hb), s_(std::move(structure)), setup_chunks_(count_setup ? s_->setup_chunks : 0) {}

namespace {

// Colour groups [begin, end) of the sparse Jacobian in passes of N directions.
template <int N>
void sparse_jacobian_colours(const HarmonicBalance& hb, const TrimJacobianStructure& s, const Eigen::VectorXd& V,
                             int begin, int end, std::vector<double>& values, Eigen::VectorXd* F) {
  using Scalar = AutoDiffN<N>;
  const int n = s.pattern.cols;
  VectorX<Scalar> Va(n), Fa;
  for (int first = begin; first < end; first += N) {
    for (int j = 0; j < n; ++j) {
      Va(j).value() = V(j);
      Va(j).derivatives().setZero();
      const int d = s.colours[j] - first;
      if (d >= 0 && d < N && s.colours[j] < end) Va(j).derivatives()(d) = 1.0;
    }
    hb.residual<Scalar>(Va, Fa);
    if (F && first == 0) {
      F->resize(Fa.size());
      for (int i = 0; i < Fa.size(); ++i) (*F)(i) = Fa(i).value();
    }
    for (size_t k = 0; k < s.row.size(); ++k) {
      const int d = s.colours[s.col[k]] - first;
      if (d >= 0 && d < N && s.colours[s.col[k]] < end) values[k] = Fa(s.row[k]).derivatives()(d);
    }
  }
}

}  // namespace

void TrimSparseJacobian::evaluate(const Eigen::VectorXd& V, std::vector<double>& values, Eigen::VectorXd* F) const {
  values.assign(s_->row.size(), 0.0);
  // ad::chunk_split: the last few colour groups in an 8-wide pass where a 16-wide one would be mostly empty.
  const int wide = ad::chunk_split(s_->colour_count);
  sparse_jacobian_colours<kChunk>(*hb_, *s_, V, 0, wide, values, F);
  if (wide < s_->colour_count) sparse_jacobian_colours<8>(*hb_, *s_, V, wide, s_->colour_count, values, F);
}

}  // namespace rotorad::trim
