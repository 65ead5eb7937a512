#include "core/mesh/repair/repair.h"

namespace bcs {

bool& repair_enabled(RepairOptions& o, RepairKind kind) {
  switch (kind) {
    case RepairKind::orient: return o.orient;
    case RepairKind::fill_holes: return o.fill_holes;
    case RepairKind::remove_degenerate: return o.remove_degenerate;
    case RepairKind::drop_unused: return o.drop_unused;
    case RepairKind::largest_component: return o.largest_component;
  }
  return o.orient;  // unreachable: every kind is listed
}

std::vector<RepairKind> enabled_repairs(const RepairOptions& options) {
  RepairOptions o = options;
  std::vector<RepairKind> out;
  for (const auto& entry : kRepairKindNames)
    if (repair_enabled(o, entry.value)) out.push_back(entry.value);
  return out;
}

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
