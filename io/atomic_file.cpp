#include "io/atomic_file.h"

#include "core/case_error.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace rotorad {

namespace fs = std::filesystem;

namespace {

// A symbolic link's final target, also for a link to a file that does not exist yet (which
// fs::weakly_canonical would leave as the link).
fs::path follow_links(const fs::path& path) {
  fs::path p = path;
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p;
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) throw std::runtime_error("cannot read the link " + p.string() + ": " + ec.message());
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  throw std::runtime_error(path.string() + ": too many levels of symbolic links");
}

}  // namespace

OutputTarget output_target(const std::string& path, ParentDirectories parents) {
  OutputTarget t;
  t.path = follow_links(fs::path(path));
  std::error_code ec;
  const fs::file_status status = fs::status(t.path, ec);
  if (fs::is_directory(status)) throw std::runtime_error(path + " is a directory");
  if (fs::exists(status) && !fs::is_regular_file(status)) {  // a device, FIFO or socket: no rename
    t.write_through = true;
    return t;
  }
  const fs::path parent = t.path.has_parent_path() ? t.path.parent_path() : fs::path(".");
  if (parents == ParentDirectories::kCreate) {
    fs::create_directories(parent, ec);
    if (ec) throw std::runtime_error("cannot create the directory " + parent.string() + ": " + ec.message());
  } else if (!fs::is_directory(parent, ec)) {
    throw std::runtime_error("the directory " + parent.string() + " does not exist");
  }
  return t;
}

std::string result_extension(const std::string& path, std::initializer_list<const char*> allowed) {
  const std::string ext = fs::path(path).extension().string();
  std::string names;
  for (const char* a : allowed) {
    if (ext == a) return ext;
    names += (names.empty() ? "" : ", ") + std::string(a);
  }
  const size_t comma = names.rfind(", ");
  if (comma != std::string::npos) names.replace(comma, 2, " or ");
  throw CaseError(path, "--out", "the output file must end in " + names);
}

void write_through(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  out << bytes;
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + path.string() + " (device full?)");
}

void write_file_atomically(const std::string& path, const std::string& text, ParentDirectories parents) {
  const OutputTarget target = output_target(path, parents);
  if (target.write_through) return write_through(target.path, text);
  const fs::path tmp = target.path.string() + ".tmp" + std::to_string(getpid());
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
  std::error_code ec;
  fs::rename(tmp, target.path, ec);
  if (ec) throw fail("cannot replace " + path + ": " + ec.message());
}

}  // namespace rotorad
