// Stanford PLY, ASCII or binary (either endianness). Elements come in header order with any
// properties in any order and any scalar type; we take x, y, z of `vertex` and the
// `vertex_indices` (or `vertex_index`) list of `face`, and skip everything else, lists included.
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/mesh/io/mesh_readers.h"
#include "core/mesh/io/text_scanner.h"

namespace bcs::detail {

namespace {

enum class Type { i8, u8, i16, u16, i32, u32, f32, f64 };
enum class Format { ascii, little, big };

int size_of(Type t) {
  switch (t) {
    case Type::i8: case Type::u8: return 1;
    case Type::i16: case Type::u16: return 2;
    case Type::i32: case Type::u32: case Type::f32: return 4;
    case Type::f64: return 8;
  }
  return 0;
}

bool type_from_name(std::string_view s, Type& t) {
  struct Name { std::string_view a, b; Type t; };
  static constexpr Name names[] = {
      {"char", "int8", Type::i8},     {"uchar", "uint8", Type::u8},    {"short", "int16", Type::i16},
      {"ushort", "uint16", Type::u16}, {"int", "int32", Type::i32},     {"uint", "uint32", Type::u32},
      {"float", "float32", Type::f32}, {"double", "float64", Type::f64}};
  for (const auto& n : names)
    if (s == n.a || s == n.b) {
      t = n.t;
      return true;
    }
  return false;
}

struct Property {
  std::string name;
  Type type = Type::f32;        // of the value, or of the list entries
  bool is_list = false;
  Type count_type = Type::u8;   // lists only
};

struct Element {
  std::string name;
  std::int64_t count = 0;
  std::vector<Property> props;
  std::size_t line = 0;  // header line, for messages
};

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::size_t data_offset = 0;  // first byte after end_header's newline
  std::size_t data_line = 0;    // line number of that byte (ASCII messages)
};

Header parse_header(std::string_view text, const std::string& source) {
  Header h;
  std::size_t pos = 0, line_no = 0;
  bool have_format = false;
  auto next_line = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_no;
    return true;
  };
  std::string_view line, tok;
  if (!next_line(line) || line != "ply") fail(source, "not a PLY file: it must start with the line 'ply'");
  for (;;) {
    if (!next_line(line))
      fail_at_line(source, line_no, "the PLY header has no end_header line (truncated file?)");
    Tokens toks{line};
    if (!toks.next(tok)) continue;
    auto want = [&](const char* what) {
      if (!toks.next(tok)) fail_at_line(source, line_no, std::string("header line lacks ") + what);
      return tok;
    };
    if (tok == "end_header") break;
    if (tok == "comment" || tok == "obj_info") continue;
    if (tok == "format") {
      const std::string_view f = want("the format name");
      if (f == "ascii") h.format = Format::ascii;
      else if (f == "binary_little_endian") h.format = Format::little;
      else if (f == "binary_big_endian") h.format = Format::big;
      else fail_at_line(source, line_no, "unknown PLY format '" + std::string(f.substr(0, 30)) + "'");
      have_format = true;
    } else if (tok == "element") {
      Element e;
      e.name = want("the element name");
      const std::string_view c = want("the element count");
      if (!parse_int(c, e.count) || e.count < 0)
        fail_at_line(source, line_no, "element count '" + std::string(c.substr(0, 30)) +
                                          "' is not a non-negative integer");
      e.line = line_no;
      h.elements.push_back(std::move(e));
    } else if (tok == "property") {
      if (h.elements.empty()) fail_at_line(source, line_no, "property before any element");
      Property p;
      std::string_view t = want("the property type");
      if (t == "list") {
        p.is_list = true;
        const std::string_view ct = want("the list count type");
        if (!type_from_name(ct, p.count_type) || p.count_type == Type::f32 || p.count_type == Type::f64)
          fail_at_line(source, line_no, "list count type '" + std::string(ct.substr(0, 30)) +
                                            "' is not an integer type");
        t = want("the list entry type");
      }
      if (!type_from_name(t, p.type))
        fail_at_line(source, line_no, "unknown property type '" + std::string(t.substr(0, 30)) + "'");
      p.name = want("the property name");
      h.elements.back().props.push_back(std::move(p));
    } else {
      fail_at_line(source, line_no, "unknown PLY header keyword '" + std::string(tok.substr(0, 30)) + "'");
    }
  }
  if (!have_format) fail(source, "the PLY header has no format line");
  h.data_offset = std::min(pos, text.size());
  h.data_line = line_no + 1;
  return h;
}

// Where the parts we need live: x/y/z of `vertex` and the index list of `face`.
struct Layout {
  int vertex = -1, face = -1;  // element indices
  int xyz[3] = {-1, -1, -1};   // property indices in the vertex element
  int indices = -1;            // property index in the face element
};

Layout find_layout(const Header& h, const std::string& source) {
  Layout l;
  for (int e = 0; e < static_cast<int>(h.elements.size()); ++e) {
    const Element& el = h.elements[e];
    if (el.name == "vertex" && l.vertex < 0) l.vertex = e;
    if (el.name == "face" && l.face < 0) l.face = e;
  }
  if (l.vertex < 0) fail(source, "the PLY header has no 'vertex' element");
  const Element& v = h.elements[l.vertex];
  for (int p = 0; p < static_cast<int>(v.props.size()); ++p)
    for (int c = 0; c < 3; ++c)
      if (v.props[p].name == std::string(1, static_cast<char>('x' + c))) {
        if (v.props[p].is_list) fail_at_line(source, v.line, "vertex property '" + v.props[p].name + "' is a list");
        l.xyz[c] = p;
      }
  for (int c = 0; c < 3; ++c)
    if (l.xyz[c] < 0)
      fail_at_line(source, v.line, std::string("the vertex element has no '") + static_cast<char>('x' + c) +
                                       "' property");
  if (v.count > std::numeric_limits<int>::max())
    fail_at_line(source, v.line, "too many vertices (" + std::to_string(v.count) + ")");
  if (l.face >= 0) {
    const Element& f = h.elements[l.face];
    for (int p = 0; p < static_cast<int>(f.props.size()); ++p)
      if (f.props[p].is_list && (f.props[p].name == "vertex_indices" || f.props[p].name == "vertex_index")) {
        l.indices = p;
        break;
      }
    if (l.indices < 0)
      fail_at_line(source, f.line, "the face element has no 'vertex_indices' list property");
  }
  return l;
}

// ---- binary ---------------------------------------------------------------------------

std::string item_name(const Element& e, std::int64_t i) {
  return "element '" + e.name + "' item " + std::to_string(i) + " of " + std::to_string(e.count);
}

class BinaryReader {
 public:
  BinaryReader(std::span<const std::uint8_t> bytes, std::size_t pos, bool swap, const std::string& source)
      : bytes_(bytes), pos_(pos), swap_(swap), source_(source) {}

  std::size_t pos() const { return pos_; }
  std::size_t left() const { return bytes_.size() - pos_; }
  const std::uint8_t* here() const { return bytes_.data() + pos_; }
  void skip(std::size_t n) { pos_ += n; }  // callers check left() first
  // Messages are built only on failure: this runs for every value of the file.
  void need(std::size_t n, const Element& e, std::int64_t i) const {
    if (n > left())
      fail_at_byte(source_, pos_, "file ends in " + item_name(e, i) + " (truncated or wrong counts)");
  }

  double value(Type t, const std::uint8_t* p) const {
    std::uint8_t b[8];
    const int n = size_of(t);
    std::memcpy(b, p, n);
    if (swap_)
      for (int i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Type::i8: return static_cast<std::int8_t>(b[0]);
      case Type::u8: return b[0];
      case Type::i16: return load<std::int16_t>(b);
      case Type::u16: return load<std::uint16_t>(b);
      case Type::i32: return load<std::int32_t>(b);
      case Type::u32: return load<std::uint32_t>(b);
      case Type::f32: return load<float>(b);
      case Type::f64: return load<double>(b);
    }
    return 0;
  }
  double read(Type t, const Element& e, std::int64_t i) {
    need(size_of(t), e, i);
    const double v = value(t, here());
    pos_ += size_of(t);
    return v;
  }

 private:
  template <class T>
  static T load(const std::uint8_t* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_;
  bool swap_;
  const std::string& source_;
};

// Exact integer value of a list count or vertex index, whatever its stored type.
bool as_index(double v, std::int64_t& out) {
  if (!(v >= -9.0e15 && v <= 9.0e15) || v != static_cast<double>(static_cast<std::int64_t>(v))) return false;
  out = static_cast<std::int64_t>(v);
  return true;
}

void check_polygon_size(std::int64_t n, std::int64_t f, const std::string& source, std::size_t where,
                        bool binary) {
  if (n >= 3) return;
  const std::string what = "face " + std::to_string(f) + " has " + std::to_string(n) +
                           " vertices; a face needs at least 3";
  binary ? fail_at_byte(source, where, what) : fail_at_line(source, where, what);
}

void check_vertex_id(std::int64_t id, std::int64_t nv, std::int64_t f, const std::string& source,
                     std::size_t where, bool binary) {
  if (id >= 0 && id < nv) return;
  const std::string what = "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
                           ", out of range: the file has " + std::to_string(nv) + " vertices (ids are 0-based)";
  binary ? fail_at_byte(source, where, what) : fail_at_line(source, where, what);
}

void read_binary(std::span<const std::uint8_t> bytes, const Header& h, const Layout& l,
                 const std::string& source, TriangleSoup& soup) {
  const bool file_big = h.format == Format::big;
  const bool swap = file_big != (std::endian::native == std::endian::big);
  BinaryReader in(bytes, h.data_offset, swap, source);
  std::vector<int> polygon;
  for (int e = 0; e < static_cast<int>(h.elements.size()); ++e) {
    const Element& el = h.elements[e];
    if (el.props.empty() || el.count == 0) continue;
    // Smallest possible item: every scalar, and every list empty. Checked before any loop
    // or allocation, so a huge declared count fails at once.
    std::size_t min_item = 0;
    bool fixed = true;
    for (const auto& p : el.props) {
      min_item += size_of(p.is_list ? p.count_type : p.type);
      fixed = fixed && !p.is_list;
    }
    if (static_cast<std::uint64_t>(el.count) > in.left() / min_item)
      fail_at_byte(source, in.pos(), "header declares " + std::to_string(el.count) + " items of element '" +
                                         el.name + "' (at least " + std::to_string(min_item) + " bytes each) but only " +
                                         std::to_string(in.left()) + " bytes are left: truncated file or wrong counts");
    if (e == l.vertex) {
      // Vertex items have no lists: fixed stride, bounds checked above for the whole element.
      if (!fixed) {
        for (const auto& p : el.props)
          if (p.is_list) fail_at_line(source, el.line, "vertex property '" + p.name + "' is a list (not supported)");
      }
      std::size_t offset[3];
      for (int c = 0; c < 3; ++c) {
        offset[c] = 0;
        for (int p = 0; p < l.xyz[c]; ++p) offset[c] += size_of(el.props[p].type);
      }
      const Type tx = el.props[l.xyz[0]].type, ty = el.props[l.xyz[1]].type, tz = el.props[l.xyz[2]].type;
      soup.positions.resize(static_cast<std::size_t>(el.count));
      for (std::int64_t i = 0; i < el.count; ++i) {
        const std::uint8_t* item = in.here();
        soup.positions[i] = Vec3(in.value(tx, item + offset[0]), in.value(ty, item + offset[1]),
                                 in.value(tz, item + offset[2]));
        in.skip(min_item);
      }
      continue;
    }
    const bool is_face = e == l.face;
    if (is_face) soup.triangles.reserve(static_cast<std::size_t>(el.count));
    const std::int64_t nv = h.elements[l.vertex].count;  // the face element may come first
    for (std::int64_t i = 0; i < el.count; ++i) {
      for (int p = 0; p < static_cast<int>(el.props.size()); ++p) {
        const Property& prop = el.props[p];
        if (!prop.is_list) {
          in.need(size_of(prop.type), el, i);
          in.skip(size_of(prop.type));
          continue;
        }
        const std::size_t at = in.pos();
        std::int64_t n;
        if (!as_index(in.read(prop.count_type, el, i), n) || n < 0)
          fail_at_byte(source, at, "negative list length in " + item_name(el, i));
        const std::size_t entry = size_of(prop.type);
        if (static_cast<std::uint64_t>(n) > in.left() / entry)
          fail_at_byte(source, at, "list of " + std::to_string(n) + " entries in " + item_name(el, i) +
                                       " runs past the end of the file (truncated or corrupt)");
        if (!(is_face && p == l.indices)) {
          in.skip(n * entry);
          continue;
        }
        check_polygon_size(n, i, source, at, true);
        polygon.clear();
        for (std::int64_t k = 0; k < n; ++k) {
          const std::size_t id_at = in.pos();
          std::int64_t id;
          if (!as_index(in.read(prop.type, el, i), id)) id = -1;
          check_vertex_id(id, nv, i, source, id_at, true);
          polygon.push_back(static_cast<int>(id));
        }
        append_polygon(soup, polygon.data(), polygon.size());
      }
    }
  }
  for (std::size_t k = in.pos(); k < bytes.size(); ++k)
    if (!is_space(static_cast<char>(bytes[k])) && bytes[k] != '\n')
      fail_at_byte(source, in.pos(), std::to_string(in.left()) +
                                         " bytes after the last element the header declares (wrong counts?)");
}

// ---- ASCII ----------------------------------------------------------------------------

void read_ascii(std::string_view text, const Header& h, const Layout& l, const std::string& source,
                TriangleSoup& soup) {
  if (const auto nul = text.find('\0', h.data_offset); nul != std::string_view::npos)
    fail_at_byte(source, nul, "NUL byte in ASCII PLY data: the file is binary or corrupt");
  TokenStream in(text.substr(h.data_offset), h.data_line);
  std::string_view tok;
  std::vector<int> polygon;
  const std::size_t left = text.size() - h.data_offset;
  for (int e = 0; e < static_cast<int>(h.elements.size()); ++e) {
    const Element& el = h.elements[e];
    if (el.props.empty() || el.count == 0) continue;
    // Every value takes at least two bytes (a digit and a separator).
    if (static_cast<std::uint64_t>(el.count) > left / (2 * el.props.size()) + 1)
      fail_at_line(source, el.line, "header declares " + std::to_string(el.count) + " items of element '" +
                                        el.name + "' but the file has only " + std::to_string(left) +
                                        " bytes of data: truncated file or wrong counts");
    const bool is_vertex = e == l.vertex, is_face = e == l.face;
    if (is_vertex) soup.positions.reserve(static_cast<std::size_t>(el.count));
    if (is_face) soup.triangles.reserve(static_cast<std::size_t>(el.count));
    const std::int64_t nv = h.elements[l.vertex].count;  // the face element may come first
    auto value = [&](std::int64_t i) {
      if (!in.next(tok))
        fail_at_line(source, in.line_number(), "file ends in " + item_name(el, i) + " (truncated or wrong counts)");
      double v;
      if (!parse_double(tok, v))
        fail_at_line(source, in.line_number(), "'" + std::string(tok.substr(0, 30)) + "' in " + item_name(el, i) +
                                                   " is not a number");
      return v;
    };
    auto integer = [&](std::int64_t i) {
      std::int64_t n;
      if (!as_index(value(i), n))
        fail_at_line(source, in.line_number(), "'" + std::string(tok.substr(0, 30)) + "' in " + item_name(el, i) +
                                                   " is not an integer");
      return n;
    };
    for (std::int64_t i = 0; i < el.count; ++i) {
      Vec3 x = Vec3::Zero();
      for (int p = 0; p < static_cast<int>(el.props.size()); ++p) {
        const Property& prop = el.props[p];
        if (!prop.is_list) {
          const double v = value(i);
          if (is_vertex)
            for (int c = 0; c < 3; ++c)
              if (p == l.xyz[c]) x[c] = v;
          continue;
        }
        const std::int64_t n = integer(i);
        if (n < 0) fail_at_line(source, in.line_number(), "negative list length in " + item_name(el, i));
        if (static_cast<std::uint64_t>(n) > left)
          fail_at_line(source, in.line_number(), "list of " + std::to_string(n) + " entries in " +
                                                     item_name(el, i) + " cannot fit in the file");
        if (!(is_face && p == l.indices)) {
          for (std::int64_t k = 0; k < n; ++k) value(i);
          continue;
        }
        check_polygon_size(n, i, source, in.line_number(), false);
        polygon.clear();
        for (std::int64_t k = 0; k < n; ++k) {
          const std::int64_t id = integer(i);
          check_vertex_id(id, nv, i, source, in.line_number(), false);
          polygon.push_back(static_cast<int>(id));
        }
        append_polygon(soup, polygon.data(), polygon.size());
      }
      if (is_vertex) soup.positions.push_back(x);
    }
  }
  if (in.next(tok))
    fail_at_line(source, in.line_number(), "more data after the last element the header declares (wrong counts?)");
}

}  // namespace

TriangleSoup parse_ply(std::span<const std::uint8_t> bytes, const std::string& source) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const Header h = parse_header(text, source);
  const Layout l = find_layout(h, source);
  TriangleSoup soup;
  if (h.format == Format::ascii) read_ascii(text, h, l, source, soup);
  else read_binary(bytes, h, l, source, soup);
  require_faces(soup, source);
  return soup;
}

}  // namespace bcs::detail
