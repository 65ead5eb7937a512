#include "core/field/rosy_file.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/common/error.h"

namespace bcs {

namespace {

struct Lines {
  std::string_view text;
  size_t pos = 0;
  int line = 0;
  bool next(std::string_view& out) {  // next non-empty line
    while (pos < text.size()) {
      size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      std::string_view l = text.substr(pos, end - pos);
      pos = end + 1;
      ++line;
      while (!l.empty() && (l.back() == '\r' || l.back() == ' ' || l.back() == '\t')) l.remove_suffix(1);
      while (!l.empty() && (l.front() == ' ' || l.front() == '\t')) l.remove_prefix(1);
      if (!l.empty()) {
        out = l;
        return true;
      }
    }
    return false;
  }
};

// Words are split at any whitespace, so that a word quoted in a message has no line break.
std::vector<std::string> split_words(std::string_view l) {
  std::vector<std::string> w;
  std::string cur;
  for (char c : l) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f') {
      if (!cur.empty()) w.push_back(cur), cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) w.push_back(cur);
  return w;
}

bool parse_double(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0';
}

}  // namespace

RosyFile parse_rosy(std::string_view text, const std::string& name) {
  Lines lines{text};
  std::string_view l;
  auto fail = [&](const std::string& what) -> ParseError {
    return ParseError(name + ":" + std::to_string(lines.line) + ": " + what);
  };
  if (!lines.next(l)) throw ParseError(name + ": file is empty (expected a first line `rosy N F`)");
  const auto head = split_words(l);
  long n = 0, f = 0;
  char* end = nullptr;
  if (head.size() != 3 || head[0] != "rosy") throw fail("first line must be `rosy N F`");
  auto quoted = [](const std::string& word) { return "'" + word.substr(0, 30) + "'"; };
  n = std::strtol(head[1].c_str(), &end, 10);
  if (*end || n < 1 || n > kMaxRosyN) throw fail("N must be a whole number from 1 to " + std::to_string(kMaxRosyN) + ", got " + quoted(head[1]));
  f = std::strtol(head[2].c_str(), &end, 10);
  if (*end || f < 0 || f > 100000000) throw fail("face count must be a whole number, got " + quoted(head[2]));
  RosyFile out;
  out.N = static_cast<int>(n);
  // Each vector line has at least 6 bytes ("0 0 0\n"): refuse a count the bytes cannot hold.
  if (static_cast<size_t>(f) > text.size() / 6 + 1)
    throw fail("declares " + std::to_string(f) + " faces but the file is too short for them");
  out.vectors.reserve(f);
  for (long i = 0; i < f; ++i) {
    if (!lines.next(l)) throw ParseError(name + ": declares " + std::to_string(f) + " vectors but has only " + std::to_string(i));
    const auto w = split_words(l);
    Vec3 v;
    if (w.size() != 3 || !parse_double(w[0], v.x()) || !parse_double(w[1], v.y()) || !parse_double(w[2], v.z()))
      throw fail("expected three numbers `x y z` for face " + std::to_string(i));
    out.vectors.push_back(v);
  }
  if (lines.next(l)) throw fail("unexpected data after the " + std::to_string(f) + " declared vectors");
  return out;
}

RosyFile read_rosy_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path + ": cannot open the field file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_rosy(ss.str(), path);
}

std::string rosy_string(const FaceFrames& frames, const RosyField& field) {
  std::string s = "rosy " + std::to_string(field.N) + " " + std::to_string(field.angle.size()) + "\n";
  char buf[96];
  const auto vectors = rosy_vectors(frames, field);
  for (const auto& v : vectors) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    s += buf;
  }
  return s;
}

void write_rosy_file(const std::string& path, const FaceFrames& frames, const RosyField& field) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot write the field file");
  out << rosy_string(frames, field);
  if (!out) throw Error(path + ": writing the field file failed");
}

RosyField rosy_field_on_mesh(const RosyFile& file, const FaceFrames& frames, int expected_N) {
  if (file.vectors.size() != frames.e1.size())
    throw FieldError("field file has " + std::to_string(file.vectors.size()) + " vectors but the mesh has " +
                     std::to_string(frames.e1.size()) + " faces: use the mesh the field was made for");
  if (expected_N > 0 && file.N != expected_N)
    throw FieldError("field file is a " + std::to_string(file.N) + "-RoSy but --n " + std::to_string(expected_N) +
                     " was given: drop --n or pass --n " + std::to_string(file.N));
  return rosy_from_vectors(frames, file.N, file.vectors);
}

}  // namespace bcs
