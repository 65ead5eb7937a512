#pragma once
// One name table per enum: the spelling that scene JSON, the CLI and the JS bridge use for
// each value. Declare the table next to the enum as
//   inline constexpr EnumName<FieldMode> kFieldModeNames[] = {
//       {FieldMode::prescribed, "prescribed"}, ...};
// and convert with enum_name(kFieldModeNames, m) and
// parse_enum(kFieldModeNames, text, "field mode").
// parse_enum throws Error (one line, listing the accepted names) for anything else.
#include <string>
#include <string_view>

#include "core/common/error.h"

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

template <class E, std::size_t n>
E parse_enum(const EnumName<E> (&table)[n], std::string_view text, std::string_view what) {
  for (const auto& entry : table)
    if (text == entry.name) return entry.value;
  std::string accepted;
  for (std::size_t i = 0; i < n; ++i) {
    accepted += i == 0 ? "" : (i + 1 == n ? " or " : ", ");
    accepted += table[i].name;
  }
  throw Error(std::string(what) + " must be " + accepted + ", got '" + std::string(text) + "'");
}

}  // namespace bcs
