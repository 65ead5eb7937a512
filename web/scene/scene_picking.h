#pragma once
// Picking and hovering in the scene (no GL): the click tools, what the pointer rests on
// (Hover) and its tooltip line, the fibers shown, and where a fiber point or a lift is drawn.
// Drawn surfaces are numbered as everywhere in web/scene: 0 the cover base, 1 + l layer l.
// The fibers themselves are the core's (core/cover/fiber.h).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/common/enum_names.h"
#include "core/cover/fiber.h"
#include "core/cover/verified_cover.h"
#include "web/scene/cover_parts.h"

namespace bcs::web {

// What a click on the base does, or (the last three, cover_tools.h) what a press and drag on
// the cover does: move a layer, re-route a tube by a stroke, select deformation handles. With
// the fibers tool a press on a docking station drags it.
enum class SceneTool { fibers, place_pair, remove_pair, merge, split, edit_cut, move_layers, reroute_tube, select_handles };
inline constexpr EnumName<SceneTool> kSceneToolNames[] = {
    {SceneTool::fibers, "fibers"},           {SceneTool::place_pair, "placePair"},
    {SceneTool::remove_pair, "removePair"},  {SceneTool::merge, "merge"},
    {SceneTool::split, "split"},             {SceneTool::edit_cut, "editCut"},
    {SceneTool::move_layers, "moveLayers"},  {SceneTool::reroute_tube, "rerouteTube"},
    {SceneTool::select_handles, "selectHandles"}};
// The tools that take two clicks (a first vertex, then a second).
inline bool two_click_tool(SceneTool t) {
  return t == SceneTool::place_pair || t == SceneTool::remove_pair || t == SceneTool::merge || t == SceneTool::split;
}
// The tools that act on the cover by press and drag (cover_tools.h).
inline bool cover_tool(SceneTool t) {
  return t == SceneTool::move_layers || t == SceneTool::reroute_tube || t == SceneTool::select_handles;
}

// What is under the mouse (no button pressed): a singularity glyph, the glyph of a lift of
// one (a ramification point), a base edge of the (essential) cut graph, a point of a surface,
// or a part of a realized cover (a layer, tube or docking station: what a press there does).
enum class HoverKind { singularity, ramification, edge, point, part };
inline constexpr EnumName<HoverKind> kHoverKindNames[] = {{HoverKind::singularity, "singularity"},
                                                          {HoverKind::ramification, "ramification"},
                                                          {HoverKind::edge, "edge"},
                                                          {HoverKind::point, "point"},
                                                          {HoverKind::part, "part"}};

struct Hover {
  HoverKind kind = HoverKind::point;
  int surface = -1;                          // drawn surface (0 base, 1 + l layer l)
  int vertex = -1, k = 0;                    // singularity (or the base vertex under a ramification point), index numerator
  int cover_vertex = -1, e = 1, lifted = 0;  // ramification point: its cover vertex, sheets meeting there, lifted index
  int edge = -1, face = -1, gap = 0;         // edge: the base edge, the face the pointer is on, the gap out of it
  std::string click;                         // with the cut-graph tool: what a click here would do, or why it cannot
  std::optional<CoverPart> part;             // part: which (face is then its cover face)
};
bool same_hover(const std::optional<Hover>& a, const std::optional<Hover>& b);

// The ramification point at `cover_vertex` with the lifted index the verification measured
// there; nullopt when no singular vertex has that lift.
std::optional<Hover> ramification_hover(const CoverReport& report, int cover_vertex);
Hover singularity_hover(const VerifiedCover& vc, int vertex);
// Which base edges a point hover may snap to (within 0.2 of the edge in barycentric weight).
struct EdgeHoverRules {
  bool essential_shown = true, cut_graph_shown = false;
  bool cut_tool = false;            // every edge, with what a click would do
  bool construction_shown = false;  // while a construction step is shown: none
};
// The pointer on drawn surface `surface`, face `face`, at barycentric `bary`.
Hover point_hover(const VerifiedCover& vc, int surface, int face, const std::array<double, 3>& bary, const EdgeHoverRules& rules);
// The pointer on a part of the realized cover, with what a press there does with `tool`.
Hover part_hover(const CoverPart& part, int surface, SceneTool tool);
// One line for the tooltip ("" for a plain point): a singularity's index and ramification, a
// ramification point's sheets, cone angle and lifted index, an edge's gap, a click's effect.
std::string hover_text(const Hover& h, const SurfaceMesh& base, int N);

// The base edge of `face` nearest the point with weights `bary` (opposite the smallest).
int nearest_edge(const SurfaceMesh& base, int face, const std::array<double, 3>& bary);
// Barycentric weights of `p` projected onto the triangle, clamped into it.
std::array<double, 3> barycentric(const std::array<glm::vec3, 3>& triangle, const glm::vec3& p);

// Whether every id of `fiber` exists in `vc` (a fiber kept across an edit until the next
// upload drops it may belong to the cover drawn before).
bool fiber_fits(const VerifiedCover& vc, const Fiber& fiber);
// Model-space position of a fiber point: on the base, the picked point (or its vertex when
// it snapped); on a layer, the same place on its cover face with the cover's vertices at
// `positions` (the cover's own, or a realization's: the point is where the surface is drawn).
glm::vec3 fiber_point_position(const VerifiedCover& vc, const std::vector<Vec3>& positions, const Fiber& fiber,
                               const FiberPoint& point);

// The fibers and hover shown, and the first vertex of a two-click tool.
struct PickState {
  std::optional<Fiber> fiber;        // pinned by a click (or fiberAt)
  std::optional<Fiber> hover_fiber;  // under the mouse, drawn while none is pinned
  std::optional<Hover> hover;
  std::optional<int> pending;
  const std::optional<Fiber>& shown_fiber() const { return fiber ? fiber : hover_fiber; }
  void clear_hover() { hover.reset(), hover_fiber.reset(); }
  void clear() { fiber.reset(), pending.reset(), clear_hover(); }
};

}  // namespace bcs::web
