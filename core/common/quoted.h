#pragma once
// Values from the user's input in a one-line message. Scene JSON strings, file names and file
// words reach messages through these (fuzzing found a CR, a line break and thousands of
// characters in such values).
#include <cstddef>
#include <string>
#include <string_view>

namespace bcs {

// `text` with control characters (a line break, a CR) as spaces, cut to `max` characters
// (then "...").
inline std::string one_line(std::string_view text, std::size_t max = std::string_view::npos) {
  std::string out(text.substr(0, max));
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return text.size() > max ? out + "..." : out;
}

// one_line(text, max) in single quotes.
inline std::string quoted(std::string_view text, std::size_t max = 40) {
  std::string out = "'";  // appended, not "'" + string&&: g++ 12 warns falsely on that (-Wrestrict)
  out += one_line(text, max);
  out += '\'';
  return out;
}

}  // namespace bcs
