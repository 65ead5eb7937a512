#pragma once
// Milliseconds elapsed since a steady-clock time point: the timings the reports print.
#include <chrono>

namespace bcs {

inline double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace bcs
