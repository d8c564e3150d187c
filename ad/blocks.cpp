#include "ad/blocks.h"

#include <stdexcept>

namespace rotorad::ad {

const std::vector<Block>& all_blocks() {
  static const std::vector<Block> b{
      Block::kRotorDof,   Block::kRotorRate, Block::kRotorAccel,    Block::kFixedDof,     Block::kFixedRate,
      Block::kFixedAccel, Block::kAugmented, Block::kAugmentedRate, Block::kBladeControl, Block::kFixedControl};
  return b;
}

const char* block_name(Block b) {
  switch (b) {
    case Block::kRotorDof: return "r";
    case Block::kRotorRate: return "r_dot";
    case Block::kRotorAccel: return "r_ddot";
    case Block::kFixedDof: return "f";
    case Block::kFixedRate: return "f_dot";
    case Block::kFixedAccel: return "f_ddot";
    case Block::kAugmented: return "x";
    case Block::kAugmentedRate: return "x_dot";
    case Block::kBladeControl: return "theta";
    case Block::kFixedControl: return "u";
  }
  return "?";
}

Block parse_block(const std::string& name) {
  for (Block b : all_blocks())
    if (name == block_name(b)) return b;
  throw std::invalid_argument("unknown block '" + name + "' (r, r_dot, r_ddot, f, f_dot, f_ddot, x, x_dot, theta, u)");
}

std::vector<int> block_columns(const Layout& L, Block b) {
  int start = 0, size = 0;
  switch (b) {
    case Block::kRotorDof: start = L.r(), size = L.nr; break;
    case Block::kRotorRate: start = L.rd(), size = L.nr; break;
    case Block::kRotorAccel: start = L.rdd(), size = L.nr; break;
    case Block::kFixedDof: start = L.f(), size = L.nf; break;
    case Block::kFixedRate: start = L.fd(), size = L.nf; break;
    case Block::kFixedAccel: start = L.fdd(), size = L.nf; break;
    case Block::kAugmented: start = L.x(), size = L.nx; break;
    case Block::kAugmentedRate: start = L.xd(), size = L.nx; break;
    case Block::kBladeControl: start = L.theta(), size = L.ntheta; break;
    case Block::kFixedControl: start = L.u(), size = L.nu; break;
  }
  std::vector<int> c(size);
  for (int i = 0; i < size; ++i) c[i] = start + i;
  return c;
}

std::vector<int> block_columns(const Layout& L, const std::vector<Block>& blocks) {
  std::vector<int> c;
  for (Block b : blocks) {
    const auto part = block_columns(L, b);
    c.insert(c.end(), part.begin(), part.end());
  }
  return c;
}

}  // namespace rotorad::ad
