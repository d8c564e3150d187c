// The override language of --set (io/case_overrides.h).
#include "io/case_overrides.h"

#include "io/toml_reader.h"

#include <algorithm>

namespace rotorad::case_reader {

namespace {

std::string trim_spaces(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

bool is_bare_key_char(char ch) {
  return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
}

}  // namespace
std::optional<std::vector<PathSegment>> split_path(const std::string& path) {
  std::vector<PathSegment> out;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string seg = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    PathSegment p;
    size_t i = 0;
    while (i < seg.size() && is_bare_key_char(seg[i])) ++i;
    if (i == 0) return std::nullopt;
    p.name = seg.substr(0, i);
    if (i < seg.size()) {
      if (seg[i] != '[' || seg.back() != ']' || seg.size() < i + 3) return std::nullopt;
      const std::string digits = seg.substr(i + 1, seg.size() - i - 2);
      if (digits.size() > 9 ||
          !std::all_of(digits.begin(), digits.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
        return std::nullopt;
      p.index = std::stoul(digits);
    }
    out.push_back(std::move(p));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

void apply_override(toml::table& doc, const std::string& text, const std::string& source) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) throw CaseError(source, trim_spaces(text), "override: expected key.path=VALUE");
  const std::string key = trim_spaces(std::string_view(text).substr(0, eq));
  const std::string value_text = trim_spaces(std::string_view(text).substr(eq + 1));
  const auto fail = [&](const std::string& reason) -> void { throw CaseError(source, key, "override: " + reason); };
  const auto path = split_path(key);
  if (!path) fail(fmt::format("invalid key path {}", in_quotes(key)));
  if (value_text.empty()) fail("missing value after '='");

  toml::table snippet;
  try {
    snippet = toml::parse(std::string_view("v = " + value_text), std::string_view("override"));
  } catch (const toml::parse_error& e) {
    fail(fmt::format("invalid TOML value {} ({})", in_quotes(value_text), e.description()));
  }
  const toml::node* value = snippet.get("v");
  if (!value || snippet.size() != 1) fail(fmt::format("invalid TOML value {}", in_quotes(value_text)));

  toml::node* cur = &doc;
  std::string walked;
  for (size_t i = 0; i < path->size(); ++i) {
    const PathSegment& seg = (*path)[i];
    const bool last = i + 1 == path->size();
    toml::table* tbl = cur->as_table();
    if (!tbl) fail(fmt::format("{} is not a table", walked));
    walked += (walked.empty() ? "" : ".") + seg.name;
    if (!seg.index) {
      if (last) {
        tbl->insert_or_assign(seg.name, *value);
        return;
      }
      if (!tbl->get(seg.name)) tbl->insert_or_assign(seg.name, toml::table{});
      cur = tbl->get(seg.name);
      continue;
    }
    toml::array* arr = tbl->get(seg.name) ? tbl->get(seg.name)->as_array() : nullptr;
    if (!arr) fail(fmt::format("{} is not an array", walked));
    if (*seg.index >= arr->size())
      fail(fmt::format("index {} out of range ({} has {} entries)", *seg.index, walked, arr->size()));
    walked = indexed(walked, *seg.index);
    if (last) {
      arr->replace(arr->cbegin() + static_cast<std::ptrdiff_t>(*seg.index), *value);
      return;
    }
    cur = arr->get(*seg.index);
  }
}

}  // namespace rotorad::case_reader
