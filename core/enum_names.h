// One name table per user-facing choice (solver, integrator, reduction, frame, ...), read by the
// command line's choices, the Python bindings, the case loader and every writer alike, so that
// what one part prints another reads back.
//
// Each such enum specialises EnumNames beside its declaration:
//
//   template <> struct EnumNames<linear::Frame> {
//     static constexpr const char* option = "frame";  // the option (or case key) that chooses it
//     static constexpr std::array<EnumName<linear::Frame>, 2> names{{{linear::Frame::kNonrotating, "nonrotating"},
//                                                                   {linear::Frame::kRotating, "rotating"}}};
//   };
//
// `names` holds each enumerator once with its canonical name (what to_string prints); an optional
// `aliases` array holds further spellings that are read but never written.
#pragma once

#include "core/case_error.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotorad {

template <typename E>
struct EnumName {
  E value;
  const char* name;
};

template <typename E>
struct EnumNames;  // specialised per enum

template <typename E>
concept NamedEnum = requires {
  EnumNames<E>::names;
  EnumNames<E>::option;
};

// The canonical name of e.
template <NamedEnum E>
constexpr const char* to_string(E e) {
  for (const auto& n : EnumNames<E>::names)
    if (n.value == e) return n.name;
  return "?";  // a value outside the enumerators (a cast): not one of the names
}

// The enumerator a canonical name or an alias names, if any.
template <NamedEnum E>
constexpr std::optional<E> parse_name(std::string_view text) {
  for (const auto& n : EnumNames<E>::names)
    if (text == n.name) return n.value;
  if constexpr (requires { EnumNames<E>::aliases; })
    for (const auto& n : EnumNames<E>::aliases)
      if (text == n.name) return n.value;
  return std::nullopt;
}

// The canonical names in table order.
template <NamedEnum E>
std::vector<std::string> canonical_names() {
  std::vector<std::string> r;
  for (const auto& n : EnumNames<E>::names) r.emplace_back(n.name);
  return r;
}

// Every name that parse_name reads (canonical names, then aliases): the command line's choices.
template <NamedEnum E>
std::vector<std::string> accepted_names() {
  std::vector<std::string> r = canonical_names<E>();
  if constexpr (requires { EnumNames<E>::aliases; })
    for (const auto& n : EnumNames<E>::aliases) r.emplace_back(n.name);
  return r;
}

// "a, b, c": the canonical names for a message.
template <NamedEnum E>
std::string names_text() {
  std::string r;
  for (const auto& n : EnumNames<E>::names) r += (r.empty() ? "" : ", ") + std::string(n.name);
  return r;
}

// The reason an unknown name is refused, shared by the loader's and the options' messages.
template <NamedEnum E>
std::string unknown_name_reason(std::string_view text) {
  return "unknown value \"" + std::string(text) + "\"; expected one of " + names_text<E>();
}

// The enumerator a name gives, or OptionError naming the option that chooses E.
template <NamedEnum E>
E from_name(std::string_view text) {
  if (const auto e = parse_name<E>(text)) return *e;
  throw OptionError(EnumNames<E>::option, unknown_name_reason<E>(text));
}

}  // namespace rotorad
