#pragma once
// Internal to mesh_io: one parser per format over a whole file held in memory, and the
// helpers they share. `source` (a path or a buffer name) starts every message. Parsers throw
// ParseError only; they keep NaN/Inf coordinates (validation reports them) and check every
// declared count against the bytes left before reserving memory for it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/common/error.h"
#include "core/common/quoted.h"
#include "core/mesh/triangle_soup.h"

namespace bcs::detail {

TriangleSoup parse_obj(std::string_view text, const std::string& source);
TriangleSoup parse_off(std::string_view text, const std::string& source);
TriangleSoup parse_ply(std::span<const std::uint8_t> bytes, const std::string& source);
// `binary` for .glb. `base_dir` is the folder external buffers are read from; empty for a
// memory load, which then refuses external buffers.
TriangleSoup parse_gltf(std::span<const std::uint8_t> bytes, bool binary,
                        const std::string& source, const std::string& base_dir);

// A refusal names its source first. A scene's file name is the user's text, so the name is
// kept to one line and 200 characters, like the words of the file quoted in `what`.
[[noreturn]] inline void fail_after(std::string where, const std::string& what) {
  throw ParseError(where + ": " + one_line(what));
}
[[noreturn]] inline void fail(const std::string& source, const std::string& what) {
  fail_after(one_line(source, 200), what);
}
[[noreturn]] inline void fail_at_line(const std::string& source, std::size_t line,
                                      const std::string& what) {
  fail_after(one_line(source, 200) + ":" + std::to_string(line), what);
}
[[noreturn]] inline void fail_at_byte(const std::string& source, std::size_t offset,
                                      const std::string& what) {
  fail_after(one_line(source, 200) + ": byte " + std::to_string(offset), what);
}

// The text of an OBJ/OFF file without a UTF-8 byte-order mark; a NUL byte means binary data.
inline std::string_view text_body(std::string_view text, const char* format, const std::string& source) {
  if (const auto nul = text.find('\0'); nul != std::string_view::npos)
    fail_at_byte(source, nul, std::string("NUL byte in an ") + format + " file: this is binary data, not " + format + " text");
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  return text;
}

// Appends polygon (vertex ids) fan-triangulated from its first vertex: n-2 consecutive faces.
inline void append_polygon(TriangleSoup& soup, const int* ids, std::size_t n) {
  for (std::size_t k = 1; k + 1 < n; ++k) soup.triangles.push_back({ids[0], ids[k], ids[k + 1]});
}

// A mesh without faces is nothing the tools can use; every parser ends with this check.
inline void require_faces(const TriangleSoup& soup, const std::string& source) {
  if (soup.triangles.empty())
    fail(source, "no faces found (" + std::to_string(soup.positions.size()) +
                     " vertices): a surface mesh needs at least one triangle");
}

}  // namespace bcs::detail
