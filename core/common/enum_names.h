#pragma once
// One name table per enum: the spelling that scene JSON, the CLI and the JS bridge use for
// each value. Declare the table next to the enum as
//   inline constexpr EnumName<FieldMode> kFieldModeNames[] = {
//       {FieldMode::prescribed, "prescribed"}, ...};
// and convert with enum_name(kFieldModeNames, m) and
// parse_enum(kFieldModeNames, text, "field mode").
// parse_enum throws Error (one line, listing the accepted names) for anything else; find_enum
// and enum_choices serve callers that word their own message.
#include <optional>
#include <string>
#include <string_view>

#include "core/common/error.h"
#include "core/common/quoted.h"

namespace bcs {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

template <class E, std::size_t n>
constexpr const char* enum_name(const EnumName<E> (&table)[n], E value) {
  for (const auto& entry : table)
    if (entry.value == value) return entry.name;
  return "?";
}

// The value named `text`, or nullopt.
template <class E, std::size_t n>
constexpr std::optional<E> find_enum(const EnumName<E> (&table)[n], std::string_view text) {
  for (const auto& entry : table)
    if (text == entry.name) return entry.value;
  return std::nullopt;
}

// The names as a list for a message: "a, b or c", each between `quote`s.
template <class E, std::size_t n>
std::string enum_choices(const EnumName<E> (&table)[n], std::string_view quote = "") {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    out += i == 0 ? "" : (i + 1 == n ? " or " : ", ");
    out += std::string(quote) + table[i].name + std::string(quote);
  }
  return out;
}

template <class E, std::size_t n>
E parse_enum(const EnumName<E> (&table)[n], std::string_view text, std::string_view what) {
  if (const std::optional<E> value = find_enum(table, text)) return *value;
  throw Error(std::string(what) + " must be " + enum_choices(table) + ", got " + quoted(text));
}

}  // namespace bcs
