#pragma once
// Up-front memory estimate for a cover, so a request that cannot fit is refused before any
// allocation. The figure per cover triangle is the measured peak of build + verify
// (bench/cover_build_bench.cpp prints it: ~70 bytes building, ~95 more verifying) rounded up.
#include <cstdint>

namespace bcs {

constexpr int kCoverBytesPerTriangle = 180;
constexpr std::int64_t kDefaultCoverMemoryLimitMB = 2048;

// Bytes a cover of N x base_faces triangles needs at its peak (building and verifying it).
std::int64_t cover_memory_estimate(int N, int base_faces);

// Throws CoverError, with the estimate and the fix, when the estimate exceeds limit_mb.
void check_cover_memory(int N, int base_faces, std::int64_t limit_mb = kDefaultCoverMemoryLimitMB);

}  // namespace bcs
