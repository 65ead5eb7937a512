#include "core/cover/cover_memory.h"

#include <string>

#include "core/common/error.h"

namespace bcs {

std::int64_t cover_memory_estimate(int N, int base_faces) {
  return static_cast<std::int64_t>(N) * base_faces * kCoverBytesPerTriangle;
}

void check_cover_memory(int N, int base_faces, std::int64_t limit_mb) {
  const std::int64_t bytes = cover_memory_estimate(N, base_faces);
  const std::int64_t mb = (bytes + (1 << 20) - 1) >> 20;
  if (mb > limit_mb)
    throw CoverError("a " + std::to_string(N) + "-fold cover of " + std::to_string(base_faces) + " faces (" +
                     std::to_string(static_cast<std::int64_t>(N) * base_faces) + " triangles) needs about " +
                     std::to_string(mb) + " MB (" + std::to_string(kCoverBytesPerTriangle) +
                     " bytes per cover triangle), above the limit of " + std::to_string(limit_mb) +
                     " MB: lower N, use a coarser mesh, or raise --max-memory");
}

}  // namespace bcs
