#pragma once
// Internal to the mesh writers: writing a whole file at once.
#include <string>
#include <string_view>

namespace bcs::detail {

// Writes `bytes` to `path` (replacing it); throws Error naming the path on failure.
void write_file(const std::string& path, std::string_view bytes);

}  // namespace bcs::detail
