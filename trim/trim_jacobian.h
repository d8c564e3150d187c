// The exact sparse Jacobian dF/dV of the harmonic-balance residual, with a structure fixed once
// (what Ipopt's eval_jac_g asks for: the structure on the first call, values in that order on
// every later one, 0-based indices).
//
// The structure is the set of nonzeros of dense AD Jacobians at random perturbations of V (an
// exact zero of an AD derivative is structural; perturbing first avoids entries that vanish only
// at symmetric points such as hover, and further probes make a coincidental zero less likely
// still). The detection costs `probes` dense AD Jacobians, reported by setup_chunks(). Columns with no common row are
// grouped by colouring (ColPack, as in ad/sparse_jacobian.h) and each AD chunk of 8 directions
// carries 8 colour groups, so one Jacobian costs ceil(colours / 8) residual evaluations in AD.
#pragma once

#include "ad/sparse_jacobian.h"
#include "trim/harmonic_balance.h"

#include <vector>

namespace rotorad::trim {

class TrimSparseJacobian {
 public:
  TrimSparseJacobian(const HarmonicBalance& hb, const Eigen::VectorXd& V, int probes = 1, unsigned seed = 7);

  int rows() const { return pattern_.rows; }
  int cols() const { return pattern_.cols; }
  int nonzeros() const { return static_cast<int>(row_.size()); }
  int colour_count() const { return colour_count_; }
  // AD residual evaluations per Jacobian.
  int chunks() const { return (colour_count_ + kChunk - 1) / kChunk; }
  // AD residual evaluations the structure detection took.
  int setup_chunks() const { return setup_chunks_; }
  const std::vector<int>& row_index() const { return row_; }  // column-major order
  const std::vector<int>& col_index() const { return col_; }

  // Values in the fixed order; F (scaled residual) as a by-product when asked.
  void evaluate(const Eigen::VectorXd& V, std::vector<double>& values, Eigen::VectorXd* F = nullptr) const;

  static constexpr int kChunk = 8;

 private:
  const HarmonicBalance* hb_;
  ad::SparsityPattern pattern_;
  std::vector<int> colours_;
  int colour_count_ = 0;
  int setup_chunks_ = 0;
  std::vector<int> row_, col_;
};

}  // namespace rotorad::trim
