#pragma once
// "1 boundary loop", "3 boundary loops": counts in messages for people.
#include <string>

namespace bcs {

inline std::string count_noun(long long n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace bcs
