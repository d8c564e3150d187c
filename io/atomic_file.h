// Writing a result file so that it is never half-written: write a temporary file beside the
// target, then rename it over the target. On any failure the temporary file is removed and the
// target is left as it was.
//
// The one rule of every --out: a symbolic link is followed to the file it names (the link stays a
// link and the file behind it gets the result); a character or block device or a FIFO (/dev/null,
// /dev/stdout, a named pipe) is written into directly, with no temporary file, since renaming a
// file over it would replace it; a regular file, or a new one, gets the atomic rename. A missing
// directory is an error for results a user asked for.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>

namespace rotorad {

enum class ParentDirectories {
  kMustExist,  // results a user asked for: a missing directory is an error, not created silently
  kCreate,     // caches: missing parent directories are created
};

// Where a result for `path` goes under the rule above.
struct OutputTarget {
  std::filesystem::path path;  // the file itself: a symbolic link's final target
  bool write_through = false;  // a device or FIFO: written in place
};

// Throws std::runtime_error with the reason (missing directory, the target is a directory, a
// link that loops).
OutputTarget output_target(const std::string& path, ParentDirectories parents = ParentDirectories::kMustExist);

// The format of a result file by its extension, the same rule for every command: one of
// `allowed` (".json", ".mat", ...), as std::filesystem reads it, so a name that is only an
// extension (".mat") has none. CaseError(path, "--out", ...) otherwise.
std::string result_extension(const std::string& path, std::initializer_list<const char*> allowed);

// Writes `bytes` into a device or FIFO (OutputTarget::write_through); std::runtime_error on failure.
void write_through(const std::filesystem::path& path, const std::string& bytes);

// Throws std::runtime_error with the reason (missing directory, the target is a directory, no
// permission, disk full).
void write_file_atomically(const std::string& path, const std::string& text,
                           ParentDirectories parents = ParentDirectories::kMustExist);

}  // namespace rotorad
