// Wavefront OBJ: `v x y z [w]` and `f` with i, i/t, i//n or i/t/n corners; everything else
// that OBJ defines (vt, vn, groups, materials, lines, points, free-form data) is skipped.
// Indices are 1-based; negative ones count back from the last vertex defined so far.
#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/mesh/io/mesh_readers.h"
#include "core/mesh/io/text_scanner.h"

namespace bcs::detail {

namespace {

bool is_ignored_statement(std::string_view k) {
  static constexpr std::array<std::string_view, 37> ignored = {
      "vt",     "vn",     "vp",       "l",        "p",          "g",         "o",     "s",
      "mtllib", "usemtl", "usemap",   "maplib",   "cstype",     "deg",       "bmat",  "step",
      "curv",   "curv2",  "surf",     "parm",     "trim",       "hole",      "scrv",  "sp",
      "end",    "con",    "mg",       "bevel",    "c_interp",   "d_interp",  "lod",   "ctech",
      "stech",  "call",   "csh",      "shadow_obj", "trace_obj"};
  return std::find(ignored.begin(), ignored.end(), k) != ignored.end();
}

// The part after the vertex index of a corner: "", "/t", "//n" or "/t/n" (t, n integers).
bool valid_corner_suffix(std::string_view s) {
  int slashes = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '/') {
      if (++slashes > 2) return false;
    } else if (!((c >= '0' && c <= '9') || (c == '-' && i > 0 && s[i - 1] == '/'))) {
      return false;
    }
  }
  return true;
}

struct ForwardReference {  // a positive index beyond the vertices defined so far
  std::size_t line;
  std::int64_t index;
};

}  // namespace

TriangleSoup parse_obj(std::string_view text, const std::string& source) {
  text = text_body(text, "OBJ", source);
  TriangleSoup soup;
  LineScanner lines(text, /*continuations=*/true);
  std::string_view line, tok;
  std::vector<int> polygon;
  std::vector<ForwardReference> forward;
  while (lines.next(line)) {
    Tokens toks{line};
    if (!toks.next(tok) || tok[0] == '#') continue;
    const std::size_t ln = lines.line_number();
    if (tok == "v") {
      Vec3 p;
      int n = 0;
      while (toks.next(tok)) {
        if (tok[0] == '#') break;
        double x;
        if (!parse_double(tok, x))
          fail_at_line(source, ln, "vertex coordinate '" + std::string(tok) + "' is not a number");
        if (n < 3) p[n] = x;
        ++n;  // w, or the r g b some writers append: read and ignored
      }
      if (n < 3)
        fail_at_line(source, ln, "vertex has " + std::to_string(n) + " coordinates, needs x y z");
      soup.positions.push_back(p);
    } else if (tok == "f" || tok == "fo") {
      polygon.clear();
      const auto defined = static_cast<std::int64_t>(soup.positions.size());
      while (toks.next(tok)) {
        if (tok[0] == '#') break;
        const std::size_t slash = std::min(tok.find('/'), tok.size());
        std::int64_t i;
        if (!parse_int(tok.substr(0, slash), i) || !valid_corner_suffix(tok.substr(slash)))
          fail_at_line(source, ln, "face corner '" + std::string(tok) +
                                       "' is not an index (expected i, i/t, i//n or i/t/n)");
        if (i == 0) fail_at_line(source, ln, "face index 0: OBJ indices start at 1");
        const std::int64_t id = i > 0 ? i - 1 : defined + i;
        if (id < 0)
          fail_at_line(source, ln, "face index " + std::to_string(i) + " refers before the first vertex (only " +
                                       std::to_string(defined) + " vertices defined so far)");
        if (id >= std::numeric_limits<int>::max())
          fail_at_line(source, ln, "face index " + std::to_string(i) + " is out of range");
        if (id >= defined) forward.push_back({ln, i});
        polygon.push_back(static_cast<int>(id));
      }
      if (polygon.size() < 3)
        fail_at_line(source, ln, "face has " + std::to_string(polygon.size()) +
                                     " vertices; a face needs at least 3");
      append_polygon(soup, polygon.data(), polygon.size());
    } else if (!is_ignored_statement(tok)) {
      fail_at_line(source, ln, "unknown OBJ statement '" + std::string(tok.substr(0, 40)) +
                                   "' (expected v, f, vt, vn, g, o, usemtl, ...)");
    }
  }
  // Positive indices may refer to vertices defined later in the file; check them at the end.
  const auto total = static_cast<std::int64_t>(soup.positions.size());
  for (const auto& f : forward)
    if (f.index > total)
      fail_at_line(source, f.line, "face index " + std::to_string(f.index) + " is out of range: the file has " +
                                       std::to_string(total) + " vertices");
  require_faces(soup, source);
  return soup;
}

}  // namespace bcs::detail
