// Named blocks of the model input X (seed eq. 201-202), for choosing what to differentiate.
#pragma once

#include "core/layout.h"

#include <string>
#include <vector>

namespace rotorad::ad {

enum class Block {
  kRotorDof,       // r
  kRotorRate,      // r'
  kRotorAccel,     // r''
  kFixedDof,       // f
  kFixedRate,      // f'
  kFixedAccel,     // f''
  kAugmented,      // x
  kAugmentedRate,  // x'
  kBladeControl,   // theta
  kFixedControl,   // u
};

const std::vector<Block>& all_blocks();
const char* block_name(Block b);  // r, r_dot, r_ddot, f, f_dot, f_ddot, x, x_dot, theta, u
// Parses a block name (as block_name prints it); throws std::invalid_argument.
Block parse_block(const std::string& name);
// Indices of X that make up the block.
std::vector<int> block_columns(const Layout& layout, Block b);
// Concatenated indices of several blocks, in order.
std::vector<int> block_columns(const Layout& layout, const std::vector<Block>& blocks);

}  // namespace rotorad::ad
