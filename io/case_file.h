// TOML case files: load, validate and override (docs/case-format.md describes every key).
//
// A case is named either by a built-in name (uh60a, bousman, flt-rotor) or by a path. Every
// key is validated once, here: a missing key, a wrong type, a value out of physical range or an
// unknown key raises CaseError naming the file, the key and the reason.
#pragma once

#include "core/parameters.h"
#include "core/selection.h"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorad {

class CaseError : public std::runtime_error {
 public:
  CaseError(const std::string& file, const std::string& key, const std::string& reason);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, key_, reason_;
};

// Operation settings that the seed's Tables 5-7 hold for each case.
struct TrimSettings {
  Selection selection;
  int harmonics = 2;         // nhTRM
  int azimuth_points = 30;   // MPTTRM
};

struct LinearizationSettings {
  Selection selection;
  int azimuth_points = 10;    // MPTLIN
  double perturbation = 1e-5; // central-difference step (eq. 225), relative to the unit system
};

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

struct Case {
  std::string source;   // the file path, or "builtin:<name>"
  HelicopterParameters helicopter;
  TrimSettings trim;
  LinearizationSettings linearization;
  IntegrationSettings integration;
  std::vector<BlockParameters> blocks;  // at most one per role; none: the open loop
};

// Names of the built-in cases.
std::vector<std::string> builtin_case_names();
// TOML text of a built-in case (throws CaseError if unknown).
const std::string& builtin_case_text(const std::string& name);

// Load a case by built-in name or path, then apply "key.path=value" overrides (the CLI's
// --set), each parsed as a TOML value. Throws CaseError.
Case load_case(const std::string& name_or_path, const std::vector<std::string>& overrides = {});
// The [[blocks]] of a separate TOML file that holds only them (a control system kept apart from
// the helicopter; the CLI's --blocks). Throws CaseError naming the file.
std::vector<BlockParameters> load_blocks_file(const std::string& path);
// Parse TOML text (source is used in messages).
Case parse_case(const std::string& toml_text, const std::string& source,
                const std::vector<std::string>& overrides = {});

}  // namespace rotorad
