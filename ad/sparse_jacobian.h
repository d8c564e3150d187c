// Sparse exact Jacobians with a fixed structure: the sparsity pattern of d(E, Y)/dX(columns)
// is detected once by AD probes, structurally orthogonal columns are grouped by a partial
// distance-2 colouring of the column graph (ColPack), and each AD chunk of kChunk directions
// then carries up to kChunk colour groups, so a Jacobian costs ceil(colours / kChunk) model
// evaluations instead of ceil(columns / kChunk).
//
// Rows are [E; Y] (size_e + size_y), columns the given X indices in the given order.
#pragma once

#include "ad/jacobian.h"

#include <Eigen/SparseCore>

#include <vector>

namespace rotorad::ad {

struct SparsityPattern {
  int rows = 0;
  int cols = 0;
  std::vector<std::vector<int>> columns_of_row;  // sorted local column indices per row
  int nonzeros() const;
};

// Union of the nonzero entries of the AD Jacobian at X and at `probes` random perturbations of
// it (exact zeros of AD derivatives are structural; the probes catch entries that vanish only
// at symmetric points such as hover).
SparsityPattern detect_sparsity(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                                const std::vector<int>& columns, int probes = 3, unsigned seed = 1);

// Colour per column (0-based, contiguous): no two columns of one colour share a row. ColPack's
// colouring, through librotorad_colpack.so (ad/colpack_plugin.h), opened on the first call:
// PluginUnavailable (core/plugin_loader.h) naming it and every place tried when it cannot be opened.
std::vector<int> colour_columns(const SparsityPattern& pattern);
// Opens that plugin now (e.g. before a sweep forks its workers).
void load_colouring();
bool colouring_is_valid(const SparsityPattern& pattern, const std::vector<int>& colours);

class SparseJacobian {
 public:
  SparseJacobian(const Model& model, const Representation& rep, std::vector<int> columns, SparsityPattern pattern);
  // Convenience: detect the pattern around X.
  SparseJacobian(const Model& model, const Representation& rep, std::vector<int> columns, const Eigen::VectorXd& X);

  int rows() const { return pattern_.rows; }
  int cols() const { return pattern_.cols; }
  int nonzeros() const { return static_cast<int>(row_.size()); }
  int colour_count() const { return colour_count_; }
  int evaluations() const { return static_cast<int>(chunks_.size()); }
  const SparsityPattern& pattern() const { return pattern_; }
  const std::vector<int>& colours() const { return colours_; }
  // The fixed structure, in column-major (CSC) order: entry k is (row_index()[k], col_index()[k]).
  const std::vector<int>& row_index() const { return row_; }
  const std::vector<int>& col_index() const { return col_; }

  // Values in the fixed order; optional values of E and Y at X.
  void evaluate(const Eigen::VectorXd& X, std::vector<double>& values, Eigen::VectorXd* E = nullptr,
                Eigen::VectorXd* Y = nullptr) const;
  // As an Eigen sparse matrix (structure built on the first call, values refreshed after).
  void evaluate(const Eigen::VectorXd& X, Eigen::SparseMatrix<double>& J) const;

 private:
  void build();
  const Model* model_;
  Representation rep_;
  std::vector<int> columns_;
  SparsityPattern pattern_;
  std::vector<int> colours_;
  int colour_count_ = 0;
  std::vector<int> row_, col_;
  struct Chunk {
    int first_colour = 0;
    int width = 0;
    std::vector<int> seeded_columns;     // local columns seeded in this chunk
    std::vector<int> seeded_directions;  // their derivative direction
    std::vector<int> entries;            // structure entries filled by this chunk
    std::vector<int> entry_directions;
  };
  std::vector<Chunk> chunks_;
};

}  // namespace rotorad::ad
