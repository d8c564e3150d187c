// Building, caching and attaching the main-rotor downwash tables (seed eq. 161-165).
//
// For each tail surface and the tail rotor, the flat-wake downwash per unit C_T along the
// element's normal is tabulated over the wake angles and speed, on the seed's grid: angle
// offsets from the direction that points the wake at the element, with n_end divisions in
// the end regions, n_mid in the middle ones and a gap +-Delta_DW around the wake layer in
// alpha. The tables are stored in a JSON file next to the case (or where the case says)
// together with a hash of every input they depend on; a file whose hash does not match is
// rebuilt. Files are written to a temporary name and renamed, so none is ever half-written.
#pragma once

#include "io/atomic_file.h"

#include "core/model.h"
#include "io/case_file.h"

#include <optional>
#include <string>
#include <vector>

namespace rotorad {

struct DownwashTableSet {
  std::vector<DownwashTable> surfaces;  // one per tail surface
  DownwashTable tail_rotor;             // empty without a tail rotor
};

// Grid of angle offsets: [lo_bound, lo] in n_end divisions, [lo, -gap] and [gap, up] (or
// [lo, 0] and [0, up] when gap <= 0) in n_mid divisions, [up, up_bound] in n_end.
std::vector<double> downwash_angle_grid(const std::array<double, 4>& bounds, int n_end, int n_mid, double gap);

// Hash (hex) of the inputs of the tables of this model; without_rotor_speed: of all but the rotor
// speed, which enters a node's values only through the advance ratio (below).
std::string downwash_inputs_hash(const Model& model, bool without_rotor_speed = false);

// The tables of a model that differs from base's only in its rotor speed (equal hashes without
// it; std::nullopt otherwise, or for a speed grid of fewer than two distinct speeds). A node's
// value at speed V is a + b Omega R / V (the flat wake's rotational part, and its convected part
// over mu = V / (Omega R)), so the new values are f + (Omega'/Omega - 1) b Omega R / V with b Omega R
// solved from the node's two extreme speeds: the tables a build would give, to rounding, without
// integrating the wake again (a sensitivity to rotor.omega rebuilds four such models). Lazy:
// each node is derived on first use from base's (which may be lazy too).
std::optional<DownwashTableSet> downwash_tables_at_rotor_speed(const Model& base, const Model& model);
// kEager tabulates every node now; kLazy gives tables whose nodes are computed on first use
// (core/downwash_table.h, LazyDownwashNodes: the same values, bit for bit), for models that
// use a few nodes and write no cache (rebuilt models of sensitivities, DownwashCache kReadOnly
// and kOff).
enum class DownwashBuild { kEager, kLazy };
DownwashTableSet build_downwash_tables(const Model& model, DownwashBuild how = DownwashBuild::kEager);

// The tables as JSON, or as the same document in CBOR (RFC 8949, nlohmann::json::to_cbor) when
// the path ends in .cbor: the caches are CBOR, since parsing the UH-60A's 250 kB of JSON numbers
// took about 4 ms of every command's start; `rotorad downwash --out x.json` writes JSON.
// parents: kCreate for the case's cache, kMustExist for a file the user names (`downwash --out`).
void write_downwash_file(const std::string& path, const Model& model, const DownwashTableSet& tables,
                         ParentDirectories parents = ParentDirectories::kCreate);
// The tables in the file if it exists, parses and its hash matches the model; nullopt if not.
std::optional<DownwashTableSet> read_downwash_file(const std::string& path, const Model& model);
bool is_binary_downwash_path(const std::string& path);  // ends in .cbor

// Where a case keeps its tables: tail.wake.table_file (relative to the case file), else
// "<case file stem>.downwash.cbor" beside it; built-in cases use $XDG_CACHE_HOME/rotorad (or
// ~/.cache/rotorad, or the temporary directory).
std::string default_downwash_path(const Case& c);

// What the library may do with the table cache: the caller chooses, the library
// never prints.
enum class DownwashCache {
  kReadWrite,  // read a matching cache file, else build and write it (default_downwash_path, then
               // a file in the temporary directory for read-only places)
  kReadOnly,   // read a matching cache file, else build in memory (lazily); never write
  kOff,        // always build in memory (lazily); touch no file
};

// What attach_downwash did: warnings are for the caller to show (the CLI prints them).
struct DownwashAttach {
  bool built = false;                 // tabulated in this call (no usable cache; lazily unless written)
  std::string read_from;              // the cache file read, if any
  std::string written_to;             // the cache file written, if any
  std::vector<std::string> warnings;  // e.g. a failed write, with the reason
};

// If the case enables the wake: read the tables (or build them, and cache them per `cache`) and
// attach them. A failed cache write is a warning in the result, not an error.
DownwashAttach attach_downwash(const Case& c, Model& model, DownwashCache cache = DownwashCache::kReadWrite);

}  // namespace rotorad
