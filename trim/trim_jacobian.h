// The exact sparse Jacobian dF/dV of the harmonic-balance residual, with a structure fixed once
// (what Ipopt's eval_jac_g asks for: the structure on the first call, values in that order on
// every later one, 0-based indices).
//
// The structure is the set of nonzeros of dense AD Jacobians at random perturbations of V (an
// exact zero of an AD derivative is structural; perturbing first avoids entries that vanish only
// at symmetric points such as hover, and further probes make a coincidental zero less likely
// still). The detection costs `probes` dense AD Jacobians, reported by setup_chunks(). Columns
// with no common row are grouped by colouring (ColPack, as in ad/sparse_jacobian.h) and each AD
// chunk carries kChunk (= ad::kChunk) colour groups, so one Jacobian costs ceil(colours / kChunk)
// residual evaluations in AD.
//
// The structure depends on the model and the selection (unknowns, equations, harmonics, azimuth
// points, scheduled surfaces), and through exact zeros of the base state on the flight condition
// (in hover the forward speed is exactly zero and some derivatives vanish identically, so a
// structure probed in hover misses entries at forward speed). A TrimStructureCache keeps it per
// selection and base-state zero pattern, so that repeated trims of one model (sweep points,
// continuation, re-trims, repeated benchmark solves) probe once per pattern. When the
// colouring saves no AD chunk (the UH-60A and flt-rotor trims are dense), the cache keeps the full
// dense pattern instead: exact at every point, whatever branch (a limited schedule, a table
// segment) the probe happened to sit on.
#pragma once

#include "ad/sparse_jacobian.h"
#include "trim/harmonic_balance.h"

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rotorad::trim {

// What the probe finds: the pattern, its column colouring and the column-major entry order.
struct TrimJacobianStructure {
  ad::SparsityPattern pattern;
  std::vector<int> colours;
  int colour_count = 0;
  int setup_chunks = 0;       // AD residual evaluations the detection took
  std::vector<int> row, col;  // column-major order
};

// Probes hb's Jacobian structure about V (see above); `dense_without_saving`: the full pattern
// when the colouring needs as many AD chunks as the dense Jacobian.
std::shared_ptr<const TrimJacobianStructure> probe_structure(const HarmonicBalance& hb, const Eigen::VectorXd& V,
                                                             int probes = 1, unsigned seed = 7,
                                                             bool dense_without_saving = false);

// The structure probed at V itself when the colouring of J(V)'s nonzeros saves no AD chunk: then
// the full dense pattern is exact at every point (zeros at V only make J(V) look sparser), and
// J(V) is returned in *J_at_V, the first Jacobian a solver starting at V needs, so the probe costs
// nothing extra. Otherwise the perturbed probe above (sparse pattern) and J_at_V is emptied.
std::shared_ptr<const TrimJacobianStructure> probe_structure_at_start(const HarmonicBalance& hb,
                                                                      const Eigen::VectorXd& V,
                                                                      Eigen::MatrixXd* J_at_V);

// Structures by selection, for one model at a time or several (the key holds the model's address,
// so the owner of the cache must keep the models it trims alive while the cache is in use, as a
// sweep or a sensitivity study does). Thread-safe.
class TrimStructureCache {
 public:
  // The structure for hb's selection, probed about V on the first request (dense when the
  // colouring saves nothing); *probed tells whether this call probed.
  // With J_at_V, a probe at V that yields the dense pattern gives J(V) there (see
  // probe_structure_at_start); it is emptied otherwise.
  std::shared_ptr<const TrimJacobianStructure> get(const HarmonicBalance& hb, const Eigen::VectorXd& V,
                                                   bool* probed = nullptr, Eigen::MatrixXd* J_at_V = nullptr);
  size_t size() const;
  // The key: the model's address, everything of the selection the structure depends on and the
  // base state's exact zeros.
  static std::string key(const HarmonicBalance& hb);

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const TrimJacobianStructure>> entries_;
};

class TrimSparseJacobian {
 public:
  TrimSparseJacobian(const HarmonicBalance& hb, const Eigen::VectorXd& V, int probes = 1, unsigned seed = 7);
  // From a structure probed before (setup_chunks() is then 0 unless `count_setup`).
  TrimSparseJacobian(const HarmonicBalance& hb, std::shared_ptr<const TrimJacobianStructure> structure,
                     bool count_setup = false);

  int rows() const { return s_->pattern.rows; }
  int cols() const { return s_->pattern.cols; }
  int nonzeros() const { return static_cast<int>(s_->row.size()); }
  int colour_count() const { return s_->colour_count; }
  // AD residual evaluations per Jacobian.
  int chunks() const { return ad::chunk_passes(s_->colour_count); }
  // AD residual evaluations the structure detection took for this Jacobian (0 from a cache).
  int setup_chunks() const { return setup_chunks_; }
  const std::vector<int>& row_index() const { return s_->row; }  // column-major order
  const std::vector<int>& col_index() const { return s_->col; }
  const TrimJacobianStructure& structure() const { return *s_; }

  // Values in the fixed order; F (scaled residual) as a by-product when asked.
  void evaluate(const Eigen::VectorXd& V, std::vector<double>& values, Eigen::VectorXd* F = nullptr) const;

  static constexpr int kChunk = ad::kChunk;

 private:
  const HarmonicBalance* hb_;
  std::shared_ptr<const TrimJacobianStructure> s_;
  int setup_chunks_ = 0;
};

}  // namespace rotorad::trim
