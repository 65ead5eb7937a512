#include "core/scene/memory_budget.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/common/error.h"
#include "core/cover/cover_memory.h"

namespace bcs {

std::string memory_size(std::int64_t bytes) {
  static const char* units[] = {"bytes", "kB", "MB", "GB", "TB"};
  double v = static_cast<double>(std::max<std::int64_t>(bytes, 0));
  int u = 0;
  while (v >= 1024 && u < 4) v /= 1024, ++u;
  char text[32];
  if (u == 0 || v >= 10) std::snprintf(text, sizeof text, "%.0f %s", std::floor(v), units[u]);
  else std::snprintf(text, sizeof text, "%.1f %s", std::floor(v * 10) / 10, units[u]);
  return text;
}

std::int64_t cover_peak_bytes(std::int64_t in_use, int N, int faces) {
  return in_use + static_cast<std::int64_t>(N) * faces * kCoverBytesPerTriangle;
}

int largest_n_within(std::int64_t budget, std::int64_t in_use, int faces, int max_n) {
  if (faces <= 0 || budget <= in_use) return 0;
  const std::int64_t n = (budget - in_use) / (static_cast<std::int64_t>(faces) * kCoverBytesPerTriangle);
  return static_cast<int>(std::min<std::int64_t>(n, max_n));
}

int largest_faces_within(std::int64_t budget, std::int64_t in_use, int N) {
  if (N <= 0 || budget <= in_use) return 0;
  std::int64_t f = (budget - in_use) / (static_cast<std::int64_t>(N) * kCoverBytesPerTriangle);
  f = std::min<std::int64_t>(f, 1'000'000'000);
  std::int64_t unit = 1;  // round down to two significant digits
  while (f / unit >= 100) unit *= 10;
  return static_cast<int>(f / unit * unit);
}

namespace {
// 20000 -> "20k", 1500 -> "1.5k", 1200000 -> "1.2M" (counts of two significant digits).
std::string face_count(int f) {
  const auto in_units = [](int v, int unit, const char* suffix) {
    const int tenth = v / (unit / 10) % 10;
    return std::to_string(v / unit) + (tenth ? "." + std::to_string(tenth) : "") + suffix;
  };
  if (f >= 1'000'000) return in_units(f, 1'000'000, "M");
  if (f >= 1000) return in_units(f, 1000, "k");
  return std::to_string(f);
}
}  // namespace

void check_cover_budget(const MemoryBudget& budget, int N, int faces, int max_n) {
  if (budget.bytes <= 0) return;
  const std::int64_t in_use = budget.in_use ? budget.in_use() : 0;
  const std::int64_t needed = cover_peak_bytes(in_use, N, faces);
  if (needed <= budget.bytes) return;
  const int n = largest_n_within(budget.bytes, in_use, faces, max_n);
  const int f = largest_faces_within(budget.bytes, in_use, N);
  std::string fix;
  if (n >= 1) fix = "try N <= " + std::to_string(n);
  if (f >= 4) {
    const std::string count = face_count(f);
    // "an 8k-face", "an 18k-face", "a 20k-face": the article as the number is spoken.
    const bool vowel = count[0] == '8' || count.rfind("11", 0) == 0 || count.rfind("18", 0) == 0;
    const bool eleven_or_eighteen = count.size() == 2 || !std::isdigit(static_cast<unsigned char>(count[2]));
    const bool an = count[0] == '8' || (vowel && eleven_or_eighteen);
    fix += (fix.empty() ? "try " : " or ") + std::string(an ? "an " : "a ") + count + "-face surface";
  }
  if (fix.empty()) fix = "close other scenes or use a device with more memory";
  throw CoverError(memory_size(needed) + " needed, " + memory_size(budget.bytes) + " available here: " + fix);
}

}  // namespace bcs
