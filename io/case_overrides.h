// Overrides of a case document, as --set gives them: "a.b.c=VALUE", VALUE a TOML value; a path
// segment may index an existing array ("fuselage.accelerometers[1].direction=[0,1,0]"). Internal
// to io/ (io/case_file.cpp applies them before it builds a case).
#pragma once

#include <toml++/toml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rotorad::case_reader {

struct PathSegment {
  std::string name;
  std::optional<size_t> index;
};

// The segments of a dotted key path, or none when it is not one.
std::optional<std::vector<PathSegment>> split_path(const std::string& path);

// Sets the key of `text` ("key.path=VALUE") in the document; CaseError(source, key, reason).
void apply_override(toml::table& doc, const std::string& text, const std::string& source);

}  // namespace rotorad::case_reader
