// The integration settings a case holds (the seed's Table 7: selections, tfINT, TOLINT, NPTINT)
// and the linear blocks of its integration structure (figure 22).
#pragma once

#include "core/selection.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rotorad {

struct IntegrationSettings {
  Selection selection;
  double final_time = 8.0;   // tfINT
  double tolerance = 1e-3;   // TOLINT
  int output_points = 401;   // NPTINT
};

// One linear block of the integration structure (seed figure 22; sim/closed_loop.h):
// x' = A x + B u, y = C x + D u, with the names of the signals it connects (empty: the role's
// default). Zero matrices may be omitted in the file; they are stored here at full size.
struct BlockParameters {
  std::string role;  // "P" (precompensation), "A" (actuator/mixer), "S" (sensor), "C" (feedback)
  std::string name;
  std::string key;   // "blocks[k]", for messages
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> inputs, outputs;
};

}  // namespace rotorad
