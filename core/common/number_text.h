#pragma once
// Numbers in messages for people: three significant digits ("0.3", "0.125", "1.2e+03").
#include <cstdio>
#include <string>

namespace bcs {

inline std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace bcs
