#include "io/matrix_export.h"

#include "io/atomic_file.h"

#include <matio.h>

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace rotorad {

namespace {

// ---------------------------------------------------------------------------------------------
// Names and text.

// MATLAB's iskeyword list: not valid variable names although they are identifiers.
constexpr std::array<const char*, 20> kMatlabKeywords = {
    "break", "case", "catch", "classdef", "continue", "else", "elseif", "end", "for", "function",
    "global", "if", "otherwise", "parfor", "persistent", "return", "spmd", "switch", "try", "while"};

bool is_ascii_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_ascii_digit(char c) { return c >= '0' && c <= '9'; }

void check_variable_name(const char* who, const std::string& name) {
  const char* rule =
      "a MATLAB variable name starts with a letter, has only letters, digits and underscores, "
      "at most 63 characters, and is not a keyword";
  bool ok = !name.empty() && name.size() <= 63 && is_ascii_letter(name[0]);
  for (char c : name) ok = ok && (is_ascii_letter(c) || is_ascii_digit(c) || c == '_');
  for (const char* k : kMatlabKeywords) ok = ok && name != k;
  if (!ok) throw std::invalid_argument(fmt::format("{}: invalid variable name '{}' ({})", who, name, rule));
}

// Valid identifiers, unique across the whole set.
void check_names(const char* who, const ExportSet& set) {
  std::set<std::string> seen;
  auto check = [&](const std::string& name) {
    check_variable_name(who, name);
    if (!seen.insert(name).second)
      throw std::invalid_argument(fmt::format("{}: variable name '{}' is used twice", who, name));
  };
  for (const auto& [name, m] : set.matrices) check(name);
  for (const auto& [name, l] : set.name_lists) check(name);
  for (const auto& [name, s] : set.strings) check(name);
  for (const auto& [name, x] : set.scalars) check(name);
}

// Number of code points of valid UTF-8 text (no overlong forms, surrogates or values above
// U+10FFFF); nullopt if the text is not valid UTF-8. libmatio takes the dimensions of a miUTF8
// char array in code points and finds the bytes by walking the text.
std::optional<size_t> utf8_length(const std::string& text) {
  size_t count = 0;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n; ++count) {
    const unsigned char c = s[i];
    int extra = 0;
    uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3;
      cp = c & 0x07;
    } else {
      return std::nullopt;
    }
    if (i + extra >= n) return std::nullopt;
    for (int k = 1; k <= extra; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return std::nullopt;
      cp = (cp << 6) | (s[i + k] & 0x3F);
    }
    static constexpr uint32_t kMin[4] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return std::nullopt;
    i += extra + 1;
  }
  return count;
}

void append_utf8(std::string& out, uint32_t cp) {
  if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) cp = 0xFFFD;
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// ---------------------------------------------------------------------------------------------
// libmatio plumbing.

// libmatio reports through a process-wide log function; messages of the calls made here are
// collected per thread for the exception text (and otherwise go to stderr as by default).
struct MatioLog {
  std::string text;
  bool error = false;  // an error or critical message (libmatio's levels 1 and 2)
};
thread_local MatioLog* t_matio_log = nullptr;

void matio_log(int level, char* message) {
  if (t_matio_log) {
    if (!t_matio_log->text.empty()) t_matio_log->text += "; ";
    t_matio_log->text += message ? message : "";
    if (level <= 2) t_matio_log->error = true;
  } else {
    std::fprintf(stderr, "libmatio: %s\n", message ? message : "");
  }
}

// Collects libmatio's messages while alive.
class MatioMessages {
 public:
  MatioMessages() {
    static std::once_flag once;
    std::call_once(once, [] { Mat_LogInitFunc("rotorad", matio_log); });
    previous_ = t_matio_log;
    t_matio_log = &log_;
  }
  ~MatioMessages() { t_matio_log = previous_; }
  MatioMessages(const MatioMessages&) = delete;
  MatioMessages& operator=(const MatioMessages&) = delete;
  // " (libmatio: ...)" or "".
  std::string suffix() const { return log_.text.empty() ? "" : " (libmatio: " + log_.text + ")"; }
  bool any_error() const { return log_.error; }

 private:
  MatioLog log_;
  MatioLog* previous_ = nullptr;
};

struct VarDeleter {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using VarPtr = std::unique_ptr<matvar_t, VarDeleter>;

struct MatDeleter {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
using MatPtr = std::unique_ptr<mat_t, MatDeleter>;

// A char row vector (name may be null for a cell element); text already checked as UTF-8.
VarPtr char_row(const char* name, const std::string& text) {
  size_t dims[2] = {1, *utf8_length(text)};
  return VarPtr(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims,
                              text.empty() ? nullptr : const_cast<char*>(text.data()), 0));
}

// The descriptive text of a level-5 header has 116 bytes; libmatio keeps at most 115 of them
// and a terminating NUL.
constexpr size_t kHeaderLength = 115;
constexpr const char* kLayoutTag = "rotorad layout";

// Descriptive header text: "MATLAB 5.0 MAT-file" first, as MATLAB writes it, then the counts
// of each kind of variable, padded with blanks.
std::string header_text(const ExportSet& set) {
  const std::string layout = fmt::format("{} m={} l={} s={} x={}", kLayoutTag, set.matrices.size(),
                                         set.name_lists.size(), set.strings.size(), set.scalars.size());
  std::string text = fmt::format("MATLAB 5.0 MAT-file, Created by: rotorad with libmatio {}, {}",
                                 MATIO_VERSION_STR, layout);
  if (text.size() > kHeaderLength) text = "MATLAB 5.0 MAT-file, " + layout;
  if (text.size() > kHeaderLength) throw std::invalid_argument("write_mat: too many variables");
  text.resize(kHeaderLength, ' ');
  return text;
}

struct Layout {
  size_t matrices = 0, name_lists = 0, strings = 0, scalars = 0;
};

std::optional<Layout> parse_layout(const char* header) {
  if (!header) return std::nullopt;
  const char* p = std::strstr(header, kLayoutTag);
  if (!p) return std::nullopt;
  Layout l;
  if (std::sscanf(p + std::strlen(kLayoutTag), " m=%zu l=%zu s=%zu x=%zu", &l.matrices, &l.name_lists,
                  &l.strings, &l.scalars) != 4)
    return std::nullopt;
  return l;
}

// Removes the temporary file unless released.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::filesystem::path p) : path_(std::move(p)) {}
  ~TemporaryFile() {
    if (!released_) {
      std::error_code ec;
      std::filesystem::remove(path_, ec);
    }
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void release() { released_ = true; }

 private:
  std::filesystem::path path_;
  bool released_ = false;
};

// ---------------------------------------------------------------------------------------------
// Reading.

[[noreturn]] void read_error(const std::string& path, const std::string& reason) {
  throw std::runtime_error("read_mat: " + path + ": " + reason);
}

const char* class_name(matio_classes c) {
  switch (c) {
    case MAT_C_EMPTY: return "empty";
    case MAT_C_CELL: return "cell";
    case MAT_C_STRUCT: return "struct";
    case MAT_C_OBJECT: return "object";
    case MAT_C_CHAR: return "char";
    case MAT_C_SPARSE: return "sparse";
    case MAT_C_DOUBLE: return "double";
    case MAT_C_SINGLE: return "single";
    case MAT_C_INT8: return "int8";
    case MAT_C_UINT8: return "uint8";
    case MAT_C_INT16: return "int16";
    case MAT_C_UINT16: return "uint16";
    case MAT_C_INT32: return "int32";
    case MAT_C_UINT32: return "uint32";
    case MAT_C_INT64: return "int64";
    case MAT_C_UINT64: return "uint64";
    case MAT_C_FUNCTION: return "function";
    case MAT_C_OPAQUE: return "opaque";
  }
  return "unknown";
}

size_t element_count(const matvar_t* v) {
  size_t n = 1;
  for (int k = 0; k < v->rank; ++k) n *= v->dims[k];
  return n;
}

// Text of a char row vector (1xN, or 0x0 as MATLAB writes ''), as UTF-8.
std::optional<std::string> read_char_row(const matvar_t* v) {
  if (v->class_type != MAT_C_CHAR || v->rank != 2) return std::nullopt;
  const size_t n = element_count(v);
  if (n > 0 && v->dims[0] != 1) return std::nullopt;
  if (n == 0 || v->nbytes == 0 || !v->data) return std::string();
  const auto* bytes = static_cast<const unsigned char*>(v->data);
  std::string out;
  switch (v->data_type) {
    case MAT_T_UTF8:
      out.assign(reinterpret_cast<const char*>(bytes), v->nbytes);
      return out;
    case MAT_T_UINT8:
    case MAT_T_INT8:  // character codes 0-255
      for (size_t i = 0; i < v->nbytes; ++i) append_utf8(out, bytes[i]);
      return out;
    case MAT_T_UINT16:
    case MAT_T_INT16:
    case MAT_T_UTF16: {  // UTF-16 code units, as MATLAB keeps char
      const size_t units = v->nbytes / 2;
      for (size_t i = 0; i < units; ++i) {
        uint16_t u = 0;
        std::memcpy(&u, bytes + 2 * i, 2);
        uint32_t cp = u;
        if (u >= 0xD800 && u <= 0xDBFF && i + 1 < units) {
          uint16_t lo = 0;
          std::memcpy(&lo, bytes + 2 * (i + 1), 2);
          if (lo >= 0xDC00 && lo <= 0xDFFF) {
            cp = 0x10000 + ((uint32_t(u) - 0xD800) << 10) + (lo - 0xDC00);
            ++i;
          }
        }
        append_utf8(out, cp);
      }
      return out;
    }
    case MAT_T_UINT32:
    case MAT_T_INT32:
    case MAT_T_UTF32:
      for (size_t i = 0; i + 4 <= v->nbytes; i += 4) {
        uint32_t cp = 0;
        std::memcpy(&cp, bytes + i, 4);
        append_utf8(out, cp);
      }
      return out;
    default:
      return std::nullopt;
  }
}

// ---------------------------------------------------------------------------------------------
// CSV.

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_line(const std::string& block, const std::string& row, const std::string& column,
                     const std::string& row_name, const std::string& column_name,
                     const std::string& value) {
  return fmt::format("{},{},{},{},{},{}\n", csv_field(block), row, column, csv_field(row_name),
                     csv_field(column_name), value);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

void write_mat(const std::string& path, const ExportSet& set) {
  namespace fs = std::filesystem;
  check_names("write_mat", set);
  for (const auto& [name, list] : set.name_lists)
    for (size_t i = 0; i < list.size(); ++i)
      if (!utf8_length(list[i]))
        throw std::invalid_argument(
            fmt::format("write_mat: name list '{}': entry {} is not valid UTF-8", name, i + 1));
  for (const auto& [name, text] : set.strings)
    if (!utf8_length(text))
      throw std::invalid_argument(fmt::format("write_mat: string '{}' is not valid UTF-8", name));
  const std::string header = header_text(set);

  auto fail = [&](const std::string& reason) -> std::runtime_error {
    return std::runtime_error("write_mat: cannot write " + path + ": " + reason);
  };

  const fs::path target(path);
  if (target.has_parent_path()) {  // a missing directory is the user's to create, not ours
    std::error_code ec;
    if (!fs::is_directory(target.parent_path(), ec))
      throw fail("the directory " + target.parent_path().string() + " does not exist");
  }
  TemporaryFile tmp(target.string() + ".tmp" + std::to_string(getpid()));

  MatioMessages messages;
  {
    errno = 0;
    MatPtr mat(Mat_CreateVer(tmp.path().c_str(), header.c_str(), MAT_FT_MAT5));
    if (!mat) {
      const int err = errno;
      throw fail(fmt::format("cannot create {}{}{}", tmp.path().string(),
                             err ? ": " + std::string(std::strerror(err)) : "", messages.suffix()));
    }
    auto write = [&](VarPtr var, const std::string& name) {
      if (!var) throw fail(fmt::format("cannot create variable '{}'{}", name, messages.suffix()));
      if (Mat_VarWrite(mat.get(), var.get(), MAT_COMPRESSION_NONE) != 0)
        throw fail(fmt::format("cannot write variable '{}'{}", name, messages.suffix()));
    };

    for (const auto& [name, m] : set.matrices) {
      size_t dims[2] = {static_cast<size_t>(m.rows()), static_cast<size_t>(m.cols())};
      // Eigen's MatrixXd is column-major like MATLAB; the data is written, not kept or changed.
      write(VarPtr(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                 m.size() ? const_cast<double*>(m.data()) : nullptr, MAT_F_DONT_COPY_DATA)),
            name);
    }
    for (const auto& [name, list] : set.name_lists) {
      size_t dims[2] = {1, list.size()};
      VarPtr cell(Mat_VarCreate(name.c_str(), MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
      if (!cell) throw fail(fmt::format("cannot create variable '{}'{}", name, messages.suffix()));
      for (size_t i = 0; i < list.size(); ++i) {
        VarPtr element = char_row(nullptr, list[i]);
        if (!element) throw fail(fmt::format("cannot create entry {} of '{}'{}", i + 1, name, messages.suffix()));
        // The cell owns the element from here; the return value is the previous element (none).
        Mat_VarSetCell(cell.get(), static_cast<int>(i), element.release());
      }
      write(std::move(cell), name);
    }
    for (const auto& [name, text] : set.strings) write(char_row(name.c_str(), text), name);
    for (const auto& [name, value] : set.scalars) {
      size_t dims[2] = {1, 1};
      double x = value;
      write(VarPtr(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &x, 0)), name);
    }
    if (Mat_Close(mat.release()) != 0) throw fail("error on closing " + tmp.path().string() + messages.suffix());
  }

  std::error_code ec;
  fs::rename(tmp.path(), target, ec);
  if (ec) throw fail("cannot rename " + tmp.path().string() + " to it: " + ec.message());
  tmp.release();
}

ExportSet read_mat(const std::string& path) {
  MatioMessages messages;
  if (!std::filesystem::exists(path)) read_error(path, "no such file");
  MatPtr mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat) read_error(path, "cannot open as a MAT file" + messages.suffix());
  const std::optional<Layout> layout = parse_layout(Mat_GetHeader(mat.get()));

  ExportSet set;
  size_t doubles = 0;
  while (true) {
    VarPtr v(Mat_VarReadNext(mat.get()));
    if (!v) break;
    const std::string name = v->name ? v->name : "";
    auto unsupported = [&](const std::string& what) {
      read_error(path, fmt::format("variable '{}' ({} array of rank {}) is {}", name,
                                   class_name(v->class_type), v->rank, what));
    };
    if (v->class_type == MAT_C_DOUBLE) {
      if (v->isComplex) unsupported("complex");
      if (v->rank != 2) unsupported("not two-dimensional");
      const auto rows = static_cast<Eigen::Index>(v->dims[0]);
      const auto cols = static_cast<Eigen::Index>(v->dims[1]);
      Eigen::MatrixXd m(rows, cols);
      if (m.size() > 0) {
        if (!v->data || v->nbytes < sizeof(double) * static_cast<size_t>(m.size()))
          unsupported("without its data");
        std::memcpy(m.data(), v->data, sizeof(double) * static_cast<size_t>(m.size()));
      }
      ++doubles;
      const bool is_matrix = layout ? doubles <= layout->matrices : !(rows == 1 && cols == 1);
      if (is_matrix) {
        set.matrices.emplace_back(name, std::move(m));
      } else {
        if (m.size() != 1) unsupported("listed as a scalar but not 1x1");
        set.scalars.emplace_back(name, m(0, 0));
      }
    } else if (v->class_type == MAT_C_CHAR) {
      auto text = read_char_row(v.get());
      if (!text) unsupported("not a char row vector");
      set.strings.emplace_back(name, std::move(*text));
    } else if (v->class_type == MAT_C_CELL) {
      const size_t n = element_count(v.get());
      if (v->rank != 2 || (n > 0 && v->dims[0] != 1 && v->dims[1] != 1)) unsupported("not a cell vector");
      std::vector<std::string> list;
      for (size_t i = 0; i < n; ++i) {
        const matvar_t* e = Mat_VarGetCell(v.get(), static_cast<int>(i));
        auto text = e ? read_char_row(e) : std::nullopt;
        if (!text) unsupported(fmt::format("a cell whose entry {} is not a char row vector", i + 1));
        list.push_back(std::move(*text));
      }
      set.name_lists.emplace_back(name, std::move(list));
    } else {
      unsupported("not supported (only double, char and cell arrays of char)");
    }
  }
  if (messages.any_error()) read_error(path, "cannot read" + messages.suffix());
  if (layout && (set.matrices.size() != layout->matrices || set.name_lists.size() != layout->name_lists ||
                 set.strings.size() != layout->strings || set.scalars.size() != layout->scalars))
    read_error(path, fmt::format("the variables (m={} l={} s={} x={}) do not match the header's {} "
                                 "m={} l={} s={} x={}",
                                 set.matrices.size(), set.name_lists.size(), set.strings.size(),
                                 set.scalars.size(), kLayoutTag, layout->matrices, layout->name_lists,
                                 layout->strings, layout->scalars));
  return set;
}

void write_csv(const std::string& path, const ExportSet& set,
               const std::map<std::string, std::string>& row_names_for,
               const std::map<std::string, std::string>& col_names_for) {
  check_names("write_csv", set);
  auto names_for = [&](const std::map<std::string, std::string>& map, const std::string& matrix,
                       Eigen::Index size, const char* dimension) -> const std::vector<std::string>* {
    const auto it = map.find(matrix);
    if (it == map.end()) return nullptr;
    for (const auto& [list_name, list] : set.name_lists) {
      if (list_name != it->second) continue;
      if (static_cast<Eigen::Index>(list.size()) != size)
        throw std::invalid_argument(fmt::format("write_csv: {} names of '{}': name list '{}' has {} names, "
                                                "the matrix {} {}",
                                                dimension, matrix, list_name, list.size(), size,
                                                dimension == std::string("row") ? "rows" : "columns"));
      return &list;
    }
    throw std::invalid_argument(
        fmt::format("write_csv: {} names of '{}': no name list '{}'", dimension, matrix, it->second));
  };

  std::string text = "block,row,column,row_name,column_name,value\n";
  for (const auto& [name, m] : set.matrices) {
    const auto* rows = names_for(row_names_for, name, m.rows(), "row");
    const auto* cols = names_for(col_names_for, name, m.cols(), "column");
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c)
        text += csv_line(name, std::to_string(r + 1), std::to_string(c + 1), rows ? (*rows)[r] : "",
                         cols ? (*cols)[c] : "", fmt::format("{:.17g}", m(r, c)));
  }
  for (const auto& [name, list] : set.name_lists)
    for (size_t i = 0; i < list.size(); ++i) text += csv_line(name, std::to_string(i + 1), "", list[i], "", "");
  for (const auto& [name, s] : set.strings) text += csv_line(name, "1", "", s, "", "");
  for (const auto& [name, x] : set.scalars) text += csv_line(name, "1", "1", "", "", fmt::format("{:.17g}", x));

  try {
    write_file_atomically(path, text);
  } catch (const std::exception& e) {
    throw std::runtime_error("write_csv: cannot write " + path + ": " + e.what());
  }
}

}  // namespace rotorad
