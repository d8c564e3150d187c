// The first-order blocks around the helicopter in the seed's integration structure (figure 22):
// P (precompensation), A (actuator/mixer), S (sensor) and C (feedback), each
//   x' = f(x, u),   y = h(x, u),
// with S restricted to y = h(x) (its output may not depend on its input, which is what lets the
// loop G -> S -> C -> A -> G be evaluated without an algebraic loop, figure 24).
//
// A block is either linear (x' = A x + B u, y = C x + D u, from a case file's [[blocks]]) or a
// user block written in C++ once, as a template on the scalar type, and wrapped in BlockAdapter:
// the same code then runs in double for the simulation and in AutoDiffScalar for the exact
// Jacobians of the initial-condition Newton solve (figure 23) and of the closed-loop linear model.
#pragma once

#include "core/enum_names.h"
#include "core/scalar.h"

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace rotorad::sim {

enum class BlockRole { kPrecompensator, kActuator, kSensor, kFeedback };

// The scalar types a block is evaluated in: double, and dynamic-size forward AD (the block
// Jacobians are small, so one pass with all columns is the cheapest).
#define ROTORAD_FOR_EACH_BLOCK_SCALAR(X) \
  X(double)                              \
  X(::rotorad::AutoDiffDynamic)

class Block {
 public:
  virtual ~Block() = default;
  virtual std::string name() const = 0;
  virtual int states() const = 0;
  virtual int inputs() const = 0;
  virtual int outputs() const = 0;
  // false when y does not depend on u (required of a sensor block).
  virtual bool has_feedthrough() const = 0;
#define ROTORAD_DECLARE_BLOCK_EVALUATE(T) \
  virtual void evaluate(const VectorX<T>& x, const VectorX<T>& u, VectorX<T>& x_dot, VectorX<T>& y) const = 0;
  ROTORAD_FOR_EACH_BLOCK_SCALAR(ROTORAD_DECLARE_BLOCK_EVALUATE)
#undef ROTORAD_DECLARE_BLOCK_EVALUATE
};

// User blocks evaluated in AutoDiffScalar receive x and u with full-size derivative vectors
// (zeros for constants). Prefer scalar expressions to Eigen matrix products of AutoDiffScalar
// values, which can lose derivatives when empty and full ones mix (sim/blocks.cpp).
//
// Wraps a class with
//   template <class T> void operator()(const VectorX<T>& x, const VectorX<T>& u,
//                                      VectorX<T>& x_dot, VectorX<T>& y) const;
// into a Block (the same pattern as core/model.h's SpringModelAdapter).
template <class Impl>
class BlockAdapter final : public Block {
 public:
  BlockAdapter(Impl impl, std::string name, int states, int inputs, int outputs, bool feedthrough)
      : impl_(std::move(impl)),
        name_(std::move(name)),
        nx_(states),
        nu_(inputs),
        ny_(outputs),
        feedthrough_(feedthrough) {}
  std::string name() const override { return name_; }
  int states() const override { return nx_; }
  int inputs() const override { return nu_; }
  int outputs() const override { return ny_; }
  bool has_feedthrough() const override { return feedthrough_; }
#define ROTORAD_DEFINE_BLOCK_EVALUATE(T)                                                                     \
  void evaluate(const VectorX<T>& x, const VectorX<T>& u, VectorX<T>& x_dot, VectorX<T>& y) const override { \
    impl_(x, u, x_dot, y);                                                                                   \
  }
  ROTORAD_FOR_EACH_BLOCK_SCALAR(ROTORAD_DEFINE_BLOCK_EVALUATE)
#undef ROTORAD_DEFINE_BLOCK_EVALUATE
 private:
  Impl impl_;
  std::string name_;
  int nx_, nu_, ny_;
  bool feedthrough_;
};

// x' = A x + B u, y = C x + D u. Throws InvalidInput when the sizes do not agree or an
// entry is not finite.
std::shared_ptr<const Block> linear_block(std::string name, Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C,
                                          Eigen::MatrixXd D);
// y = u (the default P and A: identity feed-through, no states).
std::shared_ptr<const Block> identity_block(std::string name, int size);
// y = 0 (the default S and C: open loop).
std::shared_ptr<const Block> zero_block(std::string name, int inputs, int outputs);

// The linearization of a block at (x, u): x' = A dx + B du, y = C dx + D du, exact by AD.
struct BlockLinearization {
  Eigen::MatrixXd A, B, C, D;
  Eigen::VectorXd x_dot, y;  // the values at (x, u)
};
BlockLinearization linearize_block(const Block& b, const Eigen::VectorXd& x, const Eigen::VectorXd& u);

// Evaluates in double, checking the sizes the block returns (throws std::runtime_error naming it).
void evaluate_block(const Block& b, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& x_dot,
                    Eigen::VectorXd& y);

}  // namespace rotorad::sim

namespace rotorad {

template <>
struct EnumNames<sim::BlockRole> {
  static constexpr const char* option = "blocks.role";
  static constexpr std::array<EnumName<sim::BlockRole>, 4> names{{{sim::BlockRole::kPrecompensator, "P"},
                                                                  {sim::BlockRole::kActuator, "A"},
                                                                  {sim::BlockRole::kSensor, "S"},
                                                                  {sim::BlockRole::kFeedback, "C"}}};
};

}  // namespace rotorad
