// librotorad_colpack.so: ColPack behind the C interface of ad/colpack_plugin.h.
#include "ad/colpack_plugin.h"
#include "core/plugin_loader.h"

#include <ColPack/ColPackHeaders.h>

#include <cstdio>
#include <exception>
#include <vector>

extern "C" {

__attribute__((visibility("default"))) int rotorad_colpack_colour_columns(int rows, int cols,
                                                                          unsigned int** compressed_rows, int* colours,
                                                                          char* error, std::size_t error_size) {
  try {
    ColPack::BipartiteGraphPartialColoringInterface g(SRC_MEM_ADOLC, compressed_rows, rows, cols);
    // The serial colouring, not PartialDistanceTwoColoring's OpenMP one: these graphs have tens of
    // columns, and the OpenMP version's thread pool then spun on the other core after every
    // colouring (38 % of a trim benchmark's samples), taking the CPU of a parallel sweep's other
    // worker; the serial result is also the same on every machine.
    g.OrderVertices("LARGEST_FIRST", "COLUMN_PARTIAL_DISTANCE_TWO");
    g.PartialDistanceTwoColumnColoring_serial();
    std::vector<int> raw;
    g.GetRightVertexColors(raw);
    if (static_cast<int>(raw.size()) != cols) {
      std::snprintf(error, error_size, "ColPack returned %zu colours for %d columns", raw.size(), cols);
      return 1;
    }
    for (int j = 0; j < cols; ++j) colours[j] = raw[static_cast<std::size_t>(j)];
    return 0;
  } catch (const std::exception& e) {
    std::snprintf(error, error_size, "ColPack failed: %s", e.what());
  } catch (...) {
    std::snprintf(error, error_size, "ColPack failed");
  }
  return 1;
}

__attribute__((visibility("default"))) const char* rotorad_plugin_abi(void) { return rotorad::kPluginAbi; }

}  // extern "C"
