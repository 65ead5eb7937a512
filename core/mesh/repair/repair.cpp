#include "core/mesh/repair/repair.h"

namespace bcs {

std::vector<RepairStep> apply_repairs(TriangleSoup& soup, const RepairOptions& o) {
  std::vector<RepairStep> steps;
  if (o.remove_degenerate) steps.push_back(remove_degenerate_faces(soup));
  if (o.orient) steps.push_back(orient_faces(soup));
  if (o.fill_holes) {
    steps.push_back(fill_holes(soup));
    // A filled surface is closed: orient again so its normals point outward.
    if (o.orient && steps.back().changed > 0) steps.push_back(orient_faces(soup));
  }
  if (o.largest_component) steps.push_back(keep_largest_component(soup));
  if (o.drop_unused) steps.push_back(drop_unused_vertices(soup));
  return steps;
}

}  // namespace bcs
