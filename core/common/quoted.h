#pragma once
// A value from the user's input, quoted in a one-line message: in single quotes, at most
// `max` characters (then "..."), control characters (a line break, a CR) as spaces. Scene
// JSON strings and file words reach messages through it (fuzzing found both a CR and
// thousands of characters in such values).
#include <cstddef>
#include <string>
#include <string_view>

namespace bcs {

inline std::string quoted(std::string_view text, std::size_t max = 40) {
  std::string out(text.substr(0, max));
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return "'" + out + (text.size() > max ? "...'" : "'");
}

}  // namespace bcs
