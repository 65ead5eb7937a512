#pragma once
// Editing the essential cut graph (paper sections 6 and 8) without changing the cover: an
// edit moves one face across the cut, i.e. adds delta to its combing offset, which changes
// the layer gaps of its three edges by the same amount (gaps recomputed, never typed in).
//  - replace_edge_by_two: essential edge e of triangle f is replaced by f's other two edges
//    (delta = minus e's gap out of f, so e's gap becomes 0);
//  - replace_two_by_third: two essential edges of f with the same gap out of f are replaced by
//    f's third edge.
// Refused (CoverError with the reason) when the edge or face does not fit the operation, or
// when a singular vertex of f would be left without an essential edge ("no singularity is
// removed from the essential cut graph"). Edges that become essential leave the dual tree, so
// the essential cut graph stays inside the cut graph; the growth order is not changed.
// `checked_edit` rebuilds and verifies the cover after the edit and throws InternalError if
// its chi, components or genus per component changed (paper property 7: they cannot).
// An edit is also data (CutGraphEdit): a scene stores its edits and replays them in order on
// the grown cut graph, so a saved scene reopens with the same essential cut graph.
#include <vector>

#include "core/common/enum_names.h"
#include "core/cover/cut_graph.h"
#include "core/cover/verify_cover.h"

namespace bcs {

enum class CutGraphEditKind { replace_edge_by_two, replace_two_by_third };
// The spelling of scene files (saved files and ?scene= links use it) and of the JS bridge.
inline constexpr EnumName<CutGraphEditKind> kCutGraphEditKindNames[] = {
    {CutGraphEditKind::replace_edge_by_two, "edge_by_two"},
    {CutGraphEditKind::replace_two_by_third, "two_by_third"},
};

// One edit: for replace_two_by_third `edge` is the third edge (the one that becomes essential).
struct CutGraphEdit {
  CutGraphEditKind kind = CutGraphEditKind::replace_edge_by_two;
  int edge = -1;
  int face = -1;
  bool operator==(const CutGraphEdit&) const = default;
};

CutGraph replace_edge_by_two(const SurfaceMesh& mesh, const CutGraph& cut, const std::vector<int>& k, int edge,
                             int face);
CutGraph replace_two_by_third(const SurfaceMesh& mesh, const CutGraph& cut, const std::vector<int>& k, int face,
                              int third_edge);

// Adds delta (mod N) to face f's offset and updates the gaps of its edges (no checks).
void shift_face_offset(const SurfaceMesh& mesh, CutGraph& cut, int face, int delta);

// The topology a cover must keep under edits.
struct CoverTopology {
  int chi = 0;
  std::vector<int> components_genus;
  bool operator==(const CoverTopology&) const = default;
};
CoverTopology topology_of(const CoverReport& report);

// Applies one edit (throws as the two operations above).
CutGraph apply_cut_graph_edit(const SurfaceMesh& mesh, const CutGraph& cut, const std::vector<int>& k,
                              const CutGraphEdit& edit);

// The edit a click on `face` next to its edge `edge` asks for: replace_edge_by_two when `edge`
// is essential, replace_two_by_third when it is not and the face's other two edges are (with
// the same gap). Otherwise CoverError saying what to click instead.
CutGraphEdit cut_graph_edit_at(const SurfaceMesh& mesh, const CutGraph& cut, int face, int edge);

// Applies the edit (kind, edge, face as above: for replace_two_by_third `edge` is the third
// edge), rebuilds and verifies the cover, and compares its topology with `before`.
CutGraph checked_edit(const SurfaceMesh& mesh, const RosyField& field, const std::vector<int>& k,
                      const CutGraph& cut, CutGraphEditKind kind, int edge, int face, const CoverTopology& before);

}  // namespace bcs
