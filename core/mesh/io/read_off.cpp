// Object File Format: an `OFF` header (also COFF, NOFF, STOFF..., counts possibly on the same
// line), `V F E`, one vertex per line (extra colour/normal/texture values ignored), then one
// face per line `n i0 .. in-1 [colour]`, 0-based indices. `#` starts a comment anywhere.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/mesh/io/mesh_readers.h"
#include "core/mesh/io/text_scanner.h"

namespace bcs::detail {

namespace {

std::string_view strip_comment(std::string_view line) {
  const auto hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

// The next line with something on it (comments removed); false at the end of the text.
bool next_content_line(LineScanner& lines, Tokens& toks) {
  std::string_view line;
  while (lines.next(line)) {
    toks = Tokens{strip_comment(line)};
    if (!toks.empty()) return true;
  }
  return false;
}

// [ST][C][N][4][n]OFF: which optional per-vertex data the file has. We read x y z only.
void check_header(std::string_view tok, Tokens& rest, const std::string& source, std::size_t ln) {
  if (tok.size() < 3 || tok.substr(tok.size() - 3) != "OFF")
    fail_at_line(source, ln, "not an OFF file: it must start with OFF (found '" +
                                 std::string(tok.substr(0, 20)) + "')");
  const std::string_view prefix = tok.substr(0, tok.size() - 3);
  for (char c : prefix) {
    if (c == '4' || c == 'n')
      fail_at_line(source, ln, "'" + std::string(tok) + "': only 3D OFF files are supported");
    if (c != 'S' && c != 'T' && c != 'C' && c != 'N')
      fail_at_line(source, ln, "unknown OFF header '" + std::string(tok.substr(0, 20)) + "'");
  }
  Tokens peek = rest;
  std::string_view next;
  if (peek.next(next) && next == "BINARY")
    fail_at_line(source, ln, "binary OFF is not supported: convert it to ASCII OFF, PLY or OBJ");
}

std::int64_t read_count(Tokens& toks, const char* what, const std::string& source, std::size_t ln) {
  std::string_view tok;
  std::int64_t n;
  if (!toks.next(tok))
    fail_at_line(source, ln, std::string("the counts line 'V F E' has no ") + what + " count");
  if (!parse_int(tok, n) || n < 0)
    fail_at_line(source, ln, std::string(what) + " count '" + std::string(tok.substr(0, 30)) +
                                 "' is not a non-negative integer");
  return n;
}

}  // namespace

TriangleSoup parse_off(std::string_view text, const std::string& source) {
  text = text_body(text, "OFF", source);
  LineScanner lines(text);
  Tokens toks;
  std::string_view tok;
  if (!next_content_line(lines, toks) || !toks.next(tok))
    fail(source, "no OFF header: the file has only comments or blank lines");
  check_header(tok, toks, source, lines.line_number());
  if (toks.empty() && !next_content_line(lines, toks))
    fail_at_line(source, lines.line_number(), "file ends after the OFF header: the counts 'V F E' are missing");
  const std::size_t counts_line = lines.line_number();
  const std::int64_t nv = read_count(toks, "vertex", source, counts_line);
  const std::int64_t nf = read_count(toks, "face", source, counts_line);

  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line 8 ("3 0 1 2\n"): a count
  // that cannot fit in the rest of the file is a lie, refused before any allocation.
  const auto left = static_cast<std::int64_t>(text.size() - lines.offset());
  if (nv > left || nf > left || 6 * nv + 8 * nf > left + 2)
    fail_at_line(source, counts_line, "header declares " + std::to_string(nv) + " vertices and " +
                                          std::to_string(nf) + " faces but only " + std::to_string(left) +
                                          " bytes follow: the file is truncated or the counts are wrong");
  if (nv > std::numeric_limits<int>::max())
    fail_at_line(source, counts_line, "too many vertices (" + std::to_string(nv) + ")");

  TriangleSoup soup;
  soup.positions.reserve(static_cast<std::size_t>(nv));
  soup.triangles.reserve(static_cast<std::size_t>(nf));
  for (std::int64_t v = 0; v < nv; ++v) {
    if (!next_content_line(lines, toks))
      fail_at_line(source, lines.line_number(), "file ends after " + std::to_string(v) + " of the " +
                                                    std::to_string(nv) + " vertices the header declares (truncated or wrong counts)");
    const std::size_t ln = lines.line_number();
    Vec3 p;
    for (int c = 0; c < 3; ++c) {
      if (!toks.next(tok))
        fail_at_line(source, ln, "vertex " + std::to_string(v) + " has " + std::to_string(c) +
                                     " coordinates, needs x y z");
      if (!parse_double(tok, p[c]))
        fail_at_line(source, ln, "vertex coordinate '" + std::string(tok.substr(0, 30)) + "' is not a number");
    }
    soup.positions.push_back(p);
  }
  std::vector<int> polygon;
  for (std::int64_t f = 0; f < nf; ++f) {
    if (!next_content_line(lines, toks))
      fail_at_line(source, lines.line_number(), "file ends after " + std::to_string(f) + " of the " +
                                                    std::to_string(nf) + " faces the header declares (truncated or wrong counts)");
    const std::size_t ln = lines.line_number();
    std::int64_t n;
    toks.next(tok);
    if (!parse_int(tok, n))
      fail_at_line(source, ln, "face " + std::to_string(f) + " starts with '" + std::string(tok.substr(0, 30)) +
                                   "', not a vertex count");
    if (n < 3)
      fail_at_line(source, ln, "face " + std::to_string(f) + " has " + std::to_string(n) +
                                   " vertices; a face needs at least 3");
    // Each index needs at least two bytes of the line, so n is bounded before we loop on it.
    if (n > static_cast<std::int64_t>(toks.rest.size()))
      fail_at_line(source, ln, "face " + std::to_string(f) + " declares " + std::to_string(n) +
                                   " vertices but the line is far too short for them");
    polygon.clear();
    for (std::int64_t k = 0; k < n; ++k) {
      std::int64_t id;
      if (!toks.next(tok))
        fail_at_line(source, ln, "face " + std::to_string(f) + " declares " + std::to_string(n) +
                                     " vertices but the line has only " + std::to_string(k) + " indices");
      if (!parse_int(tok, id))
        fail_at_line(source, ln, "face index '" + std::string(tok.substr(0, 30)) + "' is not an integer");
      if (id < 0 || id >= nv)
        fail_at_line(source, ln, "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
                                     ", out of range: the file has " + std::to_string(nv) +
                                     " vertices (ids are 0-based)");
      polygon.push_back(static_cast<int>(id));
    }
    append_polygon(soup, polygon.data(), polygon.size());  // the rest of the line: a colour
  }
  if (next_content_line(lines, toks))
    fail_at_line(source, lines.line_number(), "more data after the " + std::to_string(nf) +
                                                  " faces the header declares (wrong counts?)");
  require_faces(soup, source);
  return soup;
}

}  // namespace bcs::detail
