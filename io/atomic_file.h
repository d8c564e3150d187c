// Writing a result file so that it is never half-written: write a temporary file beside the
// target, then rename it over the target. On any failure the temporary file is removed and the
// target is left as it was.
#pragma once

#include <string>

namespace rotorad {

enum class ParentDirectories {
  kMustExist,  // results a user asked for: a missing directory is an error, not created silently
  kCreate,     // caches: missing parent directories are created
};

// Throws std::runtime_error with the reason (missing directory, the target is a directory, no
// permission, disk full).
void write_file_atomically(const std::string& path, const std::string& text,
                           ParentDirectories parents = ParentDirectories::kMustExist);

}  // namespace rotorad
