// Exact Jacobians of the model outputs (E, Y) with respect to chosen entries of X, by
// forward-mode automatic differentiation in fixed-size chunks (AutoDiffN<kChunk>): each evaluation
// carries kChunk directional derivatives, so n columns cost ceil(n / kChunk) evaluations. A central-
// difference reference (seed eq. 225) is here too, for tests and comparisons.
#pragma once

#include "core/helicopter.h"

#include <Eigen/Core>
#include <vector>

namespace rotorad::ad {

// 16 directions per pass: with the evaluation's stages inlined whole (flatten: core/helicopter.cpp) a pass
// of 16 costs about 1.4 passes of 8, so the UH-60A's full Jacobian takes 0.10-0.13 of central
// differences against 0.17 with 8 (benchmarks/RESULTS.md). A ROTORAD_FEW_SCALARS build (sanitizers)
// has no 16-wide type and keeps 8.
#ifdef ROTORAD_FEW_SCALARS
inline constexpr int kChunk = 8;
#else
inline constexpr int kChunk = 16;
#endif

// d(E, Y)/dX(columns) at X. dE is size_e x columns.size(), dY size_y x columns.size().
// E and Y (optional) receive the values at X.
void jacobian(const Model& model, const Representation& rep, const Eigen::VectorXd& X, const std::vector<int>& columns,
              Eigen::MatrixXd& dE, Eigen::MatrixXd& dY, Eigen::VectorXd* E = nullptr, Eigen::VectorXd* Y = nullptr);

// The same with a chosen chunk width (8 or 16; 0 selects the heap-allocating dynamic-size
// AutoDiffScalar<VectorXd>, which carries all columns at once), for benchmarks and for callers
// whose column count suits 16 (the simulator's mass matrix).
void jacobian_with_chunk(int chunk, const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                         const std::vector<int>& columns, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY,
                         Eigen::VectorXd* E = nullptr, Eigen::VectorXd* Y = nullptr);
// Compressed derivatives: column g of dE (and dY) is the derivative along the direction that is 1
// in every index of groups[g] (sum of those columns of the full Jacobian), in passes of `chunk`
// (8 or 16) directions. A group of one index is an ordinary column; groups of structurally
// orthogonal columns (a colouring) give several columns per direction.
void jacobian_of_groups(int chunk, const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                        const std::vector<std::vector<int>>& groups, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY,
                        Eigen::VectorXd* E = nullptr, Eigen::VectorXd* Y = nullptr);
// The rows of X that any column of `directions` moves (nonzero entries): the only inputs a
// directional pass needs to seed.
std::vector<int> moved_inputs(const Eigen::MatrixXd& directions);

// Directional derivatives: column j of dE (and dY) is d(E, Y)/dX directions.col(j) (directions:
// size_x rows), in passes of the widest chunk (a remainder of at most 8 in one 8-wide pass).
void directional_jacobian(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                          const Eigen::MatrixXd& directions, Eigen::MatrixXd& dE, Eigen::MatrixXd& dY);

// The widest chunk this build has (16; 8 in a ROTORAD_FEW_SCALARS build).
int widest_chunk();
// How many of `columns` directions jacobian() carries in kChunk-wide passes; the rest (at most 8)
// go in one 8-wide pass, which is cheaper than a mostly empty 16-wide one. Every chunked AD
// Jacobian of the library (the trim's too) splits its columns this way.
int chunk_split(int columns);
// The AD passes that split takes (each counts as one model evaluation in the reports).
int chunk_passes(int columns);

// Two-point central differences with one step per column (eq. 225).
void central_difference(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                        const std::vector<int>& columns, const std::vector<double>& steps, Eigen::MatrixXd& dE,
                        Eigen::MatrixXd& dY);

// One-sided (forward) differences, one evaluation per column plus one at X.
void forward_difference(const Model& model, const Representation& rep, const Eigen::VectorXd& X,
                        const std::vector<int>& columns, const std::vector<double>& steps, Eigen::MatrixXd& dE,
                        Eigen::MatrixXd& dY);

// Perturbation sizes per block of X (the seed's Delta tables, e.g. Table 9: 1e-5 to 1e-6),
// scaled by (1 + |x|) so that large inputs (positions, speeds) get proportionate steps.
struct FiniteDifferenceSteps {
  double rotor = 1e-6, rotor_rate = 1e-5, rotor_accel = 1e-5;
  double fixed = 1e-6, fixed_rate = 1e-5, fixed_accel = 1e-5;
  double augmented = 1e-6, augmented_rate = 1e-6;
  double blade_control = 1e-6, fixed_control = 1e-5;
};
std::vector<double> finite_difference_steps(const Layout& layout, const std::vector<int>& columns,
                                            const Eigen::VectorXd& X, const FiniteDifferenceSteps& steps = {});

// Indices of X holding the accelerations: r'', f'' and the augmented rates x'.
std::vector<int> acceleration_columns(const Layout& layout);

// The mass matrix M = -dE/d(r'', f'', x') (eq. 186-188), exact, including apparent-mass and
// any other acceleration-dependent loads.
Eigen::MatrixXd mass_matrix(const Model& model, const Representation& rep, const Eigen::VectorXd& X);

// Evaluate in double: convenience wrapper that sizes E and Y.
void evaluate_double(const Model& model, const Representation& rep, const Eigen::VectorXd& X, Eigen::VectorXd& E,
                     Eigen::VectorXd& Y, RotorSummary<double>* summary = nullptr);

}  // namespace rotorad::ad
