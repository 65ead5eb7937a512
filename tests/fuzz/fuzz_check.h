#pragma once
// What the fuzz targets share: the input as text, and checks that turn a broken invariant
// into an abort, which libFuzzer reports as a crash and saves the input of.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string_view>

namespace bcs::fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Aborts, printing `what` and `detail`, unless `ok`.
inline void require(bool ok, const char* what, std::string_view detail = {}) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant broken: %s %.*s\n", what, static_cast<int>(detail.size()), detail.data());
  std::abort();
}

// A refusal is one non-empty line for a person, starting with `prefix` (the source's name).
inline void require_one_line(const std::exception& e, std::string_view prefix) {
  const std::string_view m = e.what();
  require(!m.empty() && m.find_first_of("\n\r") == std::string_view::npos, "error message is not one line:", m);
  require(m.starts_with(prefix), "error message does not start with", prefix);
}

// The same double, NaN included (any NaN matches any NaN of the same sign; text keeps no payload).
inline bool same_double(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) && std::signbit(a) == std::signbit(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace bcs::fuzz
