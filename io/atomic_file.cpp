#include "io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace rotorad {

void write_file_atomically(const std::string& path, const std::string& text, ParentDirectories parents) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (parents == ParentDirectories::kCreate) {
    fs::create_directories(parent, ec);
    if (ec) throw std::runtime_error("cannot create the directory " + parent.string() + ": " + ec.message());
  } else if (!fs::is_directory(parent, ec)) {
    throw std::runtime_error("the directory " + parent.string() + " does not exist");
  }
  if (fs::is_directory(target, ec)) throw std::runtime_error(path + " is a directory");
  const fs::path tmp = target.string() + ".tmp" + std::to_string(getpid());
  const auto fail = [&](const std::string& reason) {
    std::error_code ignored;
    fs::remove(tmp, ignored);  // never leave the temporary file behind
    return std::runtime_error(reason);
  };
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw fail("cannot write " + tmp.string() + ": " + std::strerror(errno));
    out << text;
    out.flush();
    if (!out) throw fail("cannot write " + tmp.string() + " (disk full?)");
  }
  fs::rename(tmp, target, ec);
  if (ec) throw fail("cannot replace " + path + ": " + ec.message());
}

}  // namespace rotorad
