#include "core/mesh/repair/repair.h"

namespace bcs {

std::vector<RepairReport> apply_repairs(TriangleSoup& soup, const RepairOptions& o) {
  std::vector<RepairReport> done;
  if (o.remove_degenerate) done.push_back(remove_degenerate_faces(soup));
  if (o.orient) done.push_back(orient_faces(soup));
  if (o.fill_holes) {
    done.push_back(fill_holes(soup));
    // A filled surface is closed: orient again so its normals point outward.
    if (o.orient && done.back().changed > 0) done.push_back(orient_faces(soup));
  }
  if (o.largest_component) done.push_back(keep_largest_component(soup));
  if (o.drop_unused) done.push_back(drop_unused_vertices(soup));
  return done;
}

}  // namespace bcs
