// The linearization settings a case holds (the seed's Table 6: selections, MPTLIN, the
// central-difference step).
#pragma once

#include "core/selection.h"

namespace rotorad {

struct LinearizationSettings {
  Selection selection;
  int azimuth_points = 10;     // MPTLIN
  double perturbation = 1e-5;  // central-difference step (eq. 225), relative to the unit system
};

}  // namespace rotorad
