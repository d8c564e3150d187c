// The integration settings a case holds (the seed's Table 7: selections, tfINT, TOLINT, NPTINT)
// and the linear blocks of its integration structure (figure 22).
#pragma once

#include "core/selection.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rotorad {

struct IntegrationSettings {
  // Bounds that keep a run finite in time and memory, for the case file and the simulate options
  // alike: at most kMaxRevolutions rotor revolutions (a UH-60A: 40 minutes), a relative tolerance
  // a double can resolve (1e-300 made CVODE fail with too much accuracy requested), at most
  // kMaxOutputPoints rows (a CSV of about 300 MB).
  static constexpr double kMaxRevolutions = 1e4;
  static constexpr double kMinTolerance = 1e-12;
  static constexpr int kMaxOutputPoints = 100000;

  Selection selection;
  double final_time = 8.0;  // tfINT
  double tolerance = 1e-3;  // TOLINT
  int output_points = 401;  // NPTINT
};

// One linear block of the integration structure (seed figure 22; sim/closed_loop.h):
// x' = A x + B u, y = C x + D u, with the names of the signals it connects (empty: the role's
// default). Zero matrices may be omitted in the file; they are stored here at full size.
struct BlockParameters {
  std::string role;  // "P" (precompensation), "A" (actuator/mixer), "S" (sensor), "C" (feedback)
  std::string name;
  std::string key;  // "blocks[k]", for messages
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> inputs, outputs;
};

}  // namespace rotorad
