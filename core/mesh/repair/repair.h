#pragma once
// Repairs a user asks for explicitly (`--orient`, `--fill-holes`, `--remove-degenerate`,
// `--drop-unused`, `--largest-component`); each changes the soup in place and returns what
// it did, for the report. Vertex ids are kept except by the two renumbering repairs
// (drop_unused_vertices, keep_largest_component), which say so; vertices a repair adds
// (hole centres) are appended. Face ids shift only where faces are removed.
// Welding is a load option (LoadOptions::weld in core/mesh/io/mesh_io.h; weld_vertices in
// weld.h).
#include <string>
#include <vector>

#include "core/common/enum_names.h"
#include "core/mesh/triangle_soup.h"

namespace bcs {

struct RepairReport {
  std::string name;          // the option's name, e.g. "orient"
  int changed = 0;           // how many elements it changed (faces, loops, vertices)
  bool renumbered = false;   // existing vertex ids changed
  std::string message;       // one line for people: what it did, with counts
};

// Per component (faces joined across two-face edges): flips faces to agree with the
// component's smallest face (BFS), then flips closed components whose signed volume is
// negative so normals point outward. A non-orientable component is left as it is (said so).
RepairReport orient_faces(TriangleSoup& soup);

// Closes every boundary loop: a triangle for a 3-edge loop, else a fan around a new vertex
// at the loop's centroid (appended). New faces follow the loop's orientation. Loops that
// cannot be traced (inconsistent orientation at the boundary) are left and counted.
RepairReport fill_holes(TriangleSoup& soup);

// Removes faces repeating a vertex id; fixes zero-area faces without opening the surface:
// a needle by collapsing its shortest edge (the collapsed vertex becomes unused: ids are
// kept), a cap by flipping its longest edge; each only where the link condition keeps the
// mesh manifold. Faces it cannot fix are left and counted.
RepairReport remove_degenerate_faces(TriangleSoup& soup);

// Removes vertices no face uses; RENUMBERS the rest (in order).
RepairReport drop_unused_vertices(TriangleSoup& soup);

// Keeps the component (faces joined through edges) with the most faces; RENUMBERS the
// vertices (those of the kept component, in order) and faces (in order).
RepairReport keep_largest_component(TriangleSoup& soup);

struct RepairOptions {
  bool orient = false, fill_holes = false, remove_degenerate = false, drop_unused = false,
       largest_component = false;
  friend bool operator==(const RepairOptions&, const RepairOptions&) = default;
};

// One repair as data (a problem's suggested fix, a scene's list of repairs); the names are
// the CLI's option names without the dashes.
enum class RepairKind { orient, fill_holes, remove_degenerate, drop_unused, largest_component };
inline constexpr EnumName<RepairKind> kRepairKindNames[] = {
    {RepairKind::orient, "orient"},
    {RepairKind::fill_holes, "fill-holes"},
    {RepairKind::remove_degenerate, "remove-degenerate"},
    {RepairKind::drop_unused, "drop-unused"},
    {RepairKind::largest_component, "largest-component"},
};
bool& repair_enabled(RepairOptions& options, RepairKind kind);
// The repairs `options` turns on, in kRepairKindNames order.
std::vector<RepairKind> enabled_repairs(const RepairOptions& options);

// In this order: remove degenerate, orient, fill holes (then orient again, so the filled
// surface is outward), largest component, drop unused. Returns a report per repair that ran.
std::vector<RepairReport> apply_repairs(TriangleSoup& soup, const RepairOptions& options);

}  // namespace bcs
