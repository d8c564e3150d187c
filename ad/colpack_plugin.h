// The C interface of librotorad_colpack.so, the plugin that holds every call into ColPack (and so
// libgomp, which ColPack links), opened by ad/sparse_jacobian.cpp on the first column colouring of
// the process (core/plugin_loader.h): a sparse Jacobian's structure (the Ipopt trim's, ad's
// SparseJacobian). A process that never colours (`rotorad --help`, `info`, a Powell-hybrid trim)
// does not map those libraries at start, which cost about 0.9 ms of each start-up
// (benchmarks/RESULTS.md "Start-up"). Plain C types only, and no exception crosses it.
#pragma once

#include <cstddef>

extern "C" {

// The serial partial distance-2 column colouring of a rows x cols pattern in ColPack's compressed
// rows (row i: its count of columns, then their 0-based indices), largest-first ordering.
// colours: cols entries, ColPack's colour of each column (not renumbered). 0 on success; nonzero
// with a message in `error` (error_size bytes, NUL-terminated) when ColPack failed.
typedef int (*rotorad_colpack_colour_fn)(int rows, int cols, unsigned int** compressed_rows, int* colours, char* error,
                                         std::size_t error_size);
int rotorad_colpack_colour_columns(int rows, int cols, unsigned int** compressed_rows, int* colours, char* error,
                                   std::size_t error_size);

}  // extern "C"
