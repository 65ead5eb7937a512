#include "core/mesh/signed_volume.h"

#include "core/mesh/soup_edges.h"

namespace bcs {

double signed_volume(const TriangleSoup& s) {
  const int nv = static_cast<int>(s.positions.size());
  double v = 0;
  for (const auto& t : s.triangles)
    if (is_proper_face(t, nv)) v += s.positions[t[0]].dot(s.positions[t[1]].cross(s.positions[t[2]]));
  return v / 6.0;
}

}  // namespace bcs
