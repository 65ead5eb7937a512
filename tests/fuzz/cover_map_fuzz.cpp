// The cover map file on arbitrary text. A refusal is a one-line ParseError naming the file. A
// map read has one base face, layer and direction per cover face and one base vertex per cover
// vertex, all within the header's ranges, and writes back to text that reads as the same map.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/cover/cover_map_file.h"
#include "tests/fuzz/fuzz_check.h"

using namespace bcs;
using bcs::fuzz::require;

namespace {

const std::string kName = "fuzz.map";

bool all_in(const std::vector<int>& ids, int end) {
  for (int i : ids)
    if (i < 0 || i >= end) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  CoverMap m;
  try {
    m = parse_cover_map(fuzz::text_of(data, size), kName);
  } catch (const ParseError& e) {
    fuzz::require_one_line(e, kName);
    return 0;
  }
  require(m.N >= 1 && m.base_faces >= 0 && m.base_vertices >= 0, "header out of range");
  require(m.layer.size() == m.base_face.size() && m.direction.size() == m.base_face.size(), "per-face lists differ in length");
  require(all_in(m.base_face, m.base_faces) && all_in(m.layer, m.N) && all_in(m.direction, m.N) &&
              all_in(m.base_vertex, m.base_vertices),
          "an id is out of the header's range");
  CoverMap back;
  try {
    back = parse_cover_map(cover_map_string(m), "back.map");
  } catch (const ParseError& e) {
    require(false, "a written map does not read back:", e.what());
  }
  require(back.N == m.N && back.base_faces == m.base_faces && back.base_vertices == m.base_vertices &&
              back.base_face == m.base_face && back.layer == m.layer && back.direction == m.direction &&
              back.base_vertex == m.base_vertex,
          "the map changed when written");
  return 0;
}
