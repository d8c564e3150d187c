// The trim settings a case holds (the seed's Table 5: IADTRM selections, nhTRM, MPTTRM).
#pragma once

#include "core/selection.h"

namespace rotorad {

struct TrimSettings {
  Selection selection;
  int harmonics = 2;        // nhTRM
  int azimuth_points = 30;  // MPTTRM
};

}  // namespace rotorad
