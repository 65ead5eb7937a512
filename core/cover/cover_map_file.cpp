#include "core/cover/cover_map_file.h"

#include <charconv>
#include <fstream>
#include <sstream>

#include "core/common/error.h"
#include "core/mesh/io/text_scanner.h"

namespace bcs {

CoverMap cover_map_of(const BranchedCover& cover, int base_vertices) {
  CoverMap m;
  m.N = cover.N;
  m.base_faces = cover.base_faces;
  m.base_vertices = base_vertices;
  m.base_face = cover_face_base_faces(cover);
  m.layer = cover_face_layers(cover);
  m.direction = cover_face_directions(cover);
  m.base_vertex = cover.base_vertex;
  return m;
}

namespace {

void append_int(std::string& s, long long x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  s.append(buf, r.ptr);
}

}  // namespace

std::string cover_map_string(const CoverMap& m) {
  std::string s;
  s.reserve(m.base_face.size() * 20 + m.base_vertex.size() * 9 + 64);
  s += "bcsmap ";
  for (long long x : {static_cast<long long>(m.N), static_cast<long long>(m.base_faces),
                      static_cast<long long>(m.base_vertices), static_cast<long long>(m.base_face.size()),
                      static_cast<long long>(m.base_vertex.size())}) {
    append_int(s, x);
    s += ' ';
  }
  s.back() = '\n';
  for (size_t f = 0; f < m.base_face.size(); ++f) {
    s += "f ";
    append_int(s, m.base_face[f]);
    s += ' ';
    append_int(s, m.layer[f]);
    s += ' ';
    append_int(s, m.direction[f]);
    s += '\n';
  }
  for (int v : m.base_vertex) {
    s += "v ";
    append_int(s, v);
    s += '\n';
  }
  return s;
}

void write_cover_map(const std::string& path, const CoverMap& map) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot write the cover map file");
  const std::string s = cover_map_string(map);
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
  if (!out) throw Error(path + ": writing the cover map file failed");
}

CoverMap parse_cover_map(std::string_view text, const std::string& name) {
  detail::LineScanner lines(text);
  std::string_view line;
  auto fail = [&](const std::string& what) {
    return ParseError(name + ":" + std::to_string(lines.line_number()) + ": " + what);
  };
  auto read_ints = [&](detail::Tokens& t, std::int64_t* out, int count) {
    std::string_view tok;
    for (int i = 0; i < count; ++i)
      if (!t.next(tok) || !detail::parse_int(tok, out[i])) return false;
    return t.empty();
  };
  if (!lines.next(line)) throw ParseError(name + ": file is empty, expected `bcsmap N F_base V_base F_cover V_cover`");
  detail::Tokens head{line};
  std::string_view tok;
  std::int64_t h[5];
  if (!head.next(tok) || tok != "bcsmap" || !read_ints(head, h, 5))
    throw fail("expected the header `bcsmap N F_base V_base F_cover V_cover`");
  for (int i = 0; i < 5; ++i)
    if (h[i] < (i == 0 ? 1 : 0) || h[i] > (1LL << 31) - 1) throw fail("header count " + std::to_string(h[i]) + " out of range");
  // Each line has at least 4 bytes ("v 0\n"), so the text bounds the counts before allocating.
  if ((h[3] + h[4]) * 4 > static_cast<std::int64_t>(text.size()))
    throw fail("the header declares " + std::to_string(h[3]) + " faces and " + std::to_string(h[4]) +
               " vertices but the file is too short to hold them");
  CoverMap m;
  m.N = static_cast<int>(h[0]);
  m.base_faces = static_cast<int>(h[1]);
  m.base_vertices = static_cast<int>(h[2]);
  m.base_face.reserve(h[3]);
  m.layer.reserve(h[3]);
  m.direction.reserve(h[3]);
  m.base_vertex.reserve(h[4]);
  while (lines.next(line)) {
    detail::Tokens t{line};
    if (!t.next(tok)) continue;  // blank line
    std::int64_t x[3];
    if (tok == "f") {
      if (!m.base_vertex.empty()) throw fail("face line after the vertex lines");
      if (static_cast<std::int64_t>(m.base_face.size()) == h[3]) throw fail("more face lines than the header's " + std::to_string(h[3]));
      if (!read_ints(t, x, 3)) throw fail("expected `f BASEFACE LAYER DIRECTION`");
      if (x[0] < 0 || x[0] >= h[1]) throw fail("base face " + std::to_string(x[0]) + " out of range (F_base = " + std::to_string(h[1]) + ")");
      if (x[1] < 0 || x[1] >= h[0] || x[2] < 0 || x[2] >= h[0])
        throw fail("layer " + std::to_string(x[1]) + " / direction " + std::to_string(x[2]) + " out of range 0.." + std::to_string(h[0] - 1));
      m.base_face.push_back(static_cast<int>(x[0]));
      m.layer.push_back(static_cast<int>(x[1]));
      m.direction.push_back(static_cast<int>(x[2]));
    } else if (tok == "v") {
      if (static_cast<std::int64_t>(m.base_vertex.size()) == h[4]) throw fail("more vertex lines than the header's " + std::to_string(h[4]));
      if (!read_ints(t, x, 1)) throw fail("expected `v BASEVERTEX`");
      if (x[0] < 0 || x[0] >= h[2]) throw fail("base vertex " + std::to_string(x[0]) + " out of range (V_base = " + std::to_string(h[2]) + ")");
      m.base_vertex.push_back(static_cast<int>(x[0]));
    } else {
      throw fail("unknown line `" + std::string(tok) + "`: expected `f` or `v` lines");
    }
  }
  if (static_cast<std::int64_t>(m.base_face.size()) != h[3] || static_cast<std::int64_t>(m.base_vertex.size()) != h[4])
    throw ParseError(name + ": the header declares " + std::to_string(h[3]) + " faces and " + std::to_string(h[4]) +
                     " vertices but the file lists " + std::to_string(m.base_face.size()) + " and " +
                     std::to_string(m.base_vertex.size()));
  return m;
}

CoverMap read_cover_map(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path + ": cannot open the cover map file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_cover_map(ss.str(), path);
}

}  // namespace bcs
