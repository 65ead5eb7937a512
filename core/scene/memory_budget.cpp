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

namespace {
// in_use + fixed + per x N x faces: the peak estimate of a stage that costs `c`.
std::int64_t peak_bytes(std::int64_t in_use, StageCost c, int N, int faces) {
  return in_use + c.fixed + static_cast<std::int64_t>(N) * faces * c.per_unit;
}

int largest_n(std::int64_t budget, std::int64_t in_use, StageCost c, int faces, int max_n) {
  const std::int64_t left = budget - in_use - c.fixed;
  if (faces <= 0 || left <= 0) return 0;
  const std::int64_t n = left / (static_cast<std::int64_t>(faces) * c.per_unit);
  return static_cast<int>(std::min<std::int64_t>(n, max_n));
}

int largest_faces(std::int64_t budget, std::int64_t in_use, StageCost c, int N) {
  const std::int64_t left = budget - in_use - c.fixed;
  if (N <= 0 || left <= 0) return 0;
  std::int64_t f = left / (static_cast<std::int64_t>(N) * c.per_unit);
  f = std::min<std::int64_t>(f, 1'000'000'000);
  std::int64_t unit = 1;  // round down to two significant digits
  while (f / unit >= 100) unit *= 10;
  return static_cast<int>(f / unit * unit);
}

// 20000 -> "20k", 1500 -> "1.5k", 1200000 -> "1.2M" (counts of two significant digits).
std::string face_count(int f) {
  const auto in_units = [](int v, int unit, const char* suffix) {
    const int tenth = v / (unit / 10) % 10;
    std::string out = std::to_string(v / unit);  // appended: g++ 12 warns falsely on "." + string&&
    if (tenth) out += '.' + std::to_string(tenth);
    return out + suffix;
  };
  if (f >= 1'000'000) return in_units(f, 1'000'000, "M");
  if (f >= 1000) return in_units(f, 1000, "k");
  return std::to_string(f);
}

// "try N <= n or a F-face surface" (n when offer_n and at least 1), or what else to do.
std::string what_fits(int n, int f, bool offer_n) {
  std::string fix;
  if (offer_n && n >= 1) fix = "try N <= " + std::to_string(n);
  if (f >= 4) {
    const std::string count = face_count(f);
    // "an 8k-face", "an 18k-face", "a 20k-face": the article as the number is spoken.
    const bool vowel = count[0] == '8' || count.rfind("11", 0) == 0 || count.rfind("18", 0) == 0;
    const bool eleven_or_eighteen = count.size() == 2 || !std::isdigit(static_cast<unsigned char>(count[2]));
    const bool an = count[0] == '8' || (vowel && eleven_or_eighteen);
    fix += (fix.empty() ? "try " : " or ") + std::string(an ? "an " : "a ") + count + "-face surface";
  }
  if (fix.empty()) fix = "close other scenes or use a device with more memory";
  return fix;
}
}  // namespace

namespace {
constexpr StageCost kCover{kCoverBytesPerTriangle, 0};
}  // namespace

std::int64_t cover_peak_bytes(std::int64_t in_use, int N, int faces) { return peak_bytes(in_use, kCover, N, faces); }

int largest_n_within(std::int64_t budget, std::int64_t in_use, int faces, int max_n) {
  return largest_n(budget, in_use, kCover, faces, max_n);
}

int largest_faces_within(std::int64_t budget, std::int64_t in_use, int N) {
  return largest_faces(budget, in_use, kCover, N);
}

void check_cover_budget(const MemoryBudget& budget, int N, int faces, int max_n) {
  if (budget.bytes <= 0) return;
  const std::int64_t in_use = budget.in_use ? budget.in_use() : 0;
  const std::int64_t needed = cover_peak_bytes(in_use, N, faces);
  if (needed <= budget.bytes) return;
  const std::string fix = what_fits(largest_n_within(budget.bytes, in_use, faces, max_n),
                                    largest_faces_within(budget.bytes, in_use, N), true);
  throw CoverError(memory_size(needed) + " needed, " + memory_size(budget.bytes) + " available here: " + fix);
}

StageCost stage_cost(HeavyStage stage) {
  // Measured in wasm (2026-12-22) with `node --no-experimental-fetch
  // build/wasm/bench/timings/memory_figures.js STAGE FACES N`; the largest figure, rounded up.
  constexpr std::int64_t MiB = 1 << 20;
  switch (stage) {
    case HeavyStage::factorisation: return {640, 0};  // torus, 20k / 80k faces: 577 / 630 per face
    case HeavyStage::smoothest: return {1150, 0};     // torus, 20k / 80k faces: 1022 / 1142 per face
    case HeavyStage::laplacian: return {290, 0};      // torus 10k / 40k at N = 4 (40k / 160k cover triangles): 284 / 284
    // The tubes, stations and crossing index are a fixed cost; the refined layers grow with
    // the cover. sphere-10 on 1280 (the preset) / 5k / 20k / 80k faces, 2560 / 10240 / 40960 /
    // 163840 cover triangles: 15.9 / 16.7 / 34.1 / 72.5 MiB (torus-cut-a, 4080: 14.1 MiB); all
    // below 17 MiB + 480 per triangle (18.2 / 21.7 / 35.8 / 92.0 MiB).
    case HeavyStage::tubes: return {480, 17 * MiB};
    case HeavyStage::deformation: return {600, 0};    // default handles on the laplacian, as laplacian: 514 / 594
  }
  return {0, 0};
}

const char* stage_name(HeavyStage stage) {
  switch (stage) {
    case HeavyStage::factorisation: return "the surface's factorisation";
    case HeavyStage::smoothest: return "the smoothest field";
    case HeavyStage::laplacian: return "the Laplacian layer connection";
    case HeavyStage::tubes: return "the tube realization";
    case HeavyStage::deformation: return "the deformation";
  }
  return "";
}

void check_stage_budget(const MemoryBudget& budget, HeavyStage stage, int N, int faces, int max_n) {
  if (budget.bytes <= 0) return;
  const StageCost cost = stage_cost(stage);
  const std::int64_t in_use = budget.in_use ? budget.in_use() : 0;
  const std::int64_t needed = peak_bytes(in_use, cost, N, faces);
  if (needed <= budget.bytes) return;
  const bool realization = stage != HeavyStage::factorisation && stage != HeavyStage::smoothest;
  const std::string fix = what_fits(largest_n(budget.bytes, in_use, cost, faces, max_n),
                                    largest_faces(budget.bytes, in_use, cost, N), realization);
  throw CoverError(memory_size(needed) + " needed for " + stage_name(stage) + ", " + memory_size(budget.bytes) +
                   " available here: " + fix);
}

}  // namespace bcs
