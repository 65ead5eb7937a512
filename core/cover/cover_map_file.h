#pragma once
// The cover map file (a contract other tools read). Text, ids 0-based, of the (refined) base:
//   bcsmap N F_base V_base F_cover V_cover
//   f BASEFACE LAYER DIRECTION      one line per cover face, in cover order
//   v BASEVERTEX                    one line per cover vertex, in cover order
// DIRECTION in 0..N-1 is which of the base face's N directions the cover face carries (the N
// faces over a base face carry each once). Each cover face lists the lifts of its base face's
// corners in the same cyclic order (the covering map preserves orientation).
#include <string>
#include <string_view>
#include <vector>

#include "core/cover/branched_cover.h"

namespace bcs {

struct CoverMap {
  int N = 0, base_faces = 0, base_vertices = 0;
  std::vector<int> base_face, layer, direction;  // per cover face
  std::vector<int> base_vertex;                  // per cover vertex
};

CoverMap cover_map_of(const BranchedCover& cover, int base_vertices);
std::string cover_map_string(const CoverMap& map);
void write_cover_map(const std::string& path, const CoverMap& map);

// Throws ParseError (`NAME:LINE: what`) for a bad header, a line that is not `f A B C` / `v A`,
// ids out of the header's ranges, or counts that disagree with the header. The header's
// counts are checked against the text before anything is allocated from them.
CoverMap parse_cover_map(std::string_view text, const std::string& name);
CoverMap read_cover_map(const std::string& path);

}  // namespace bcs
