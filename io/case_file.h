// TOML case files: load, validate and override (docs/case-format.md describes every key).
//
// A case is named either by a built-in name (uh60a, bousman, flt-rotor) or by a path. Every
// key is validated once, here: a missing key, a wrong type, a value out of physical range or an
// unknown key raises CaseError naming the file, the key and the reason.
#pragma once

#include "core/case.h"
#include "core/case_error.h"

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorad {

// Names of the built-in cases.
std::vector<std::string> builtin_case_names();
// TOML text of a built-in case (throws CaseError if unknown).
const std::string& builtin_case_text(const std::string& name);

// Load a case by built-in name or path, then apply "key.path=value" overrides (the CLI's
// --set), each parsed as a TOML value. Throws CaseError.
Case load_case(const std::string& name_or_path, const std::vector<std::string>& overrides = {});
// The numeric value of a key ("rotor.blade.mass", "tail.surfaces[0].area", "rotor.aero.drag[2]")
// in a case after the overrides, in the case's units, as --set names it; the case must load.
// CaseError naming the key: not in the file, not a number (a string, boolean, table or array).
double case_number(const std::string& name_or_path, const std::vector<std::string>& overrides, const std::string& key);
// A case's TOML document, read, parsed and overridden once and validated (the whole case must
// load), from which cases that differ in further overrides are built without parsing the file
// again: a sensitivity's rebuilt cases at perturbed parameter values (io/case_parameter.h).
// Copies share the document, which never changes. Throws CaseError as load_case does.
class CaseDocument {
 public:
  CaseDocument(const std::string& name_or_path, const std::vector<std::string>& overrides = {});
  // The case with `more_overrides` applied after the document's own.
  Case build(const std::vector<std::string>& more_overrides = {}) const;
  // As case_number.
  double number(const std::string& key) const;
  const std::string& source() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};
// The [[blocks]] of a separate TOML file that holds only them (a control system kept apart from
// the helicopter; the CLI's --blocks). Throws CaseError naming the file.
std::vector<BlockParameters> load_blocks_file(const std::string& path);
// Parse TOML text (source is used in messages).
Case parse_case(const std::string& toml_text, const std::string& source,
                const std::vector<std::string>& overrides = {});

}  // namespace rotorad
