#include "web/scene/scene_state.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/cover/cover_report_summary.h"
#include "core/cover/edit_cut_graph.h"
#include "core/mesh/geometry.h"
#include "web/scene/scene_view.h"

namespace bcs::web {

namespace {
using nlohmann::json;

json counts(const SurfaceMesh& m) {
  return {{"V", m.num_vertices()}, {"E", m.num_edges()}, {"F", m.num_faces()}, {"chi", m.euler_characteristic()}};
}

json cover_json(const VerifiedCover& vc) {
  const CoverReport& r = vc.report;
  return {{"V", r.vertices}, {"E", r.edges}, {"F", r.faces}, {"chi", r.chi_cover}, {"components", r.components},
          {"genus", r.genus ? json(*r.genus) : json(nullptr)}, {"componentsGenus", r.components_genus},
          {"riemannHurwitz", {{"lhs", r.riemann_hurwitz_lhs}, {"rhs", r.riemann_hurwitz_rhs}, {"holds", r.riemann_hurwitz_holds}}},
          {"checks",
           {{"closed", r.closed}, {"manifold", r.manifold}, {"orientable", r.orientable}, {"coveringMap", r.covering_map},
            {"riemannHurwitz", r.riemann_hurwitz_holds}, {"preimages", preimages_as_expected(r)},
            {"liftedIndices", r.lifted_indices}}},
          {"buildMs", vc.build_ms}, {"verifyMs", vc.verify_ms}};
}

// Per singular vertex of the cover base: its lifts, ramification index, the lifted index
// measured at each lift, and each lift's cone angle summed from the cover's own corners.
json ramification_json(const VerifiedCover& vc) {
  json out = json::array();
  const SurfaceMesh& cm = vc.cover.mesh;
  for (const auto& rc : vc.report.ramification) {
    json cones = json::array();
    for (int cv : rc.cover_vertices) {
      double a = 0;
      for (int h : cm.outgoing_halfedges(cv)) a += corner_angle(cm, h);
      cones.push_back(a);
    }
    out.push_back({{"vertex", rc.base_vertex}, {"k", rc.k}, {"preimages", rc.preimages}, {"e", rc.e},
                   {"coverVertices", rc.cover_vertices}, {"lifted", rc.lifted_index},
                   {"expectedLifted", rc.expected_lifted_index}, {"coneAngle", cones},
                   {"baseAngle", 2 * M_PI - angle_defect(vc.safe.mesh, rc.base_vertex)}});
  }
  return out;
}

json fiber_json(const SceneView& sv, const Fiber& fb) {
  json pts = json::array();
  for (const FiberPoint& p : fb.points) {
    const glm::vec3 w = sv.fiber_point_world(fb, p);
    pts.push_back({{"layer", p.layer}, {"face", p.base_face}, {"coverFace", p.cover_face}, {"coverVertex", p.cover_vertex},
                   {"direction", p.direction}, {"world", {w.x, w.y, w.z}}});
  }
  return {{"from", enum_name(kFiberOriginNames, fb.from)}, {"baseFace", fb.base_face}, {"baseVertex", fb.base_vertex},
          {"k", fb.k}, {"bary", fb.bary}, {"points", pts}, {"count", fb.count()}};
}

// state().scene.realization: the mode, what was measured on the realized mesh (null until
// measured), the tube parts and the animation as shown (its automatic values filled in).
json realization_json(const Scene& s) {
  const RealizationStage& r = s.realization();
  const bool m = r.measured();
  const CoverReport* rep = m ? &r.check->report : nullptr;
  json anim = {{"kind", enum_name(kInflationKindNames, r.animation.kind)}, {"t", r.animation.t}};
  if (r.animation.kind == InflationKind::ramification) {
    const int v = r.animation.ramification.vertex;
    const int b = r.cover->cover.base_vertex[v];
    int e = 1;
    for (const Ramification& x : r.cover->cover.ramification) e = x.base_vertex == b ? x.e : e;
    anim.update({{"vertex", v}, {"baseVertex", b}, {"e", e}, {"size", *r.animation.ramification.size},
                 {"radius", *r.animation.ramification.radius}});
  } else if (r.animation.kind == InflationKind::handle) {
    anim.update({{"loop", r.animation.handle.loop}, {"width", *r.animation.handle.width},
                 {"outerRadius", *r.animation.handle.outer_radius}, {"innerRadius", *r.animation.handle.inner_radius}});
  }
  anim["loops"] = r.handle_loops ? json(r.handle_loops->size()) : json(nullptr);
  const int stations = r.tubes ? r.tubes->components() : 0;
  return {{"mode", enum_name(kRealizationModeNames, r.mode)},
          {"measured", m},
          {"chi", m ? json(rep->chi_cover) : json(nullptr)},
          {"components", m ? json(rep->components) : json(nullptr)},
          {"genus", m && rep->genus ? json(*rep->genus) : json(nullptr)},
          {"ok", m ? json(r.check->ok()) : json(nullptr)},
          {"selfIntersections", m ? json(*r.self_intersections) : json(nullptr)},
          {"coverFaces", r.cover->cover.mesh.num_faces()},
          {"stations", stations},
          {"tubes", r.tubes ? stations * r.tubes->N() : 0},
          {"threshold", s.params().connection_threshold},
          {"handles", static_cast<int>(s.params().deformation.handles.size())},
          {"animation", anim}};
}

json hover_json(const SceneView& sv, const Hover& h) {
  json out = {{"kind", enum_name(kHoverKindNames, h.kind)}, {"layer", h.surface}, {"vertex", h.vertex}, {"k", h.k},
          {"coverVertex", h.cover_vertex}, {"e", h.e}, {"lifted", h.lifted}, {"edge", h.edge}, {"face", h.face},
          {"gap", h.gap}, {"click", h.click}, {"text", sv.hover_text()}};
  if (h.part) out.update({{"part", enum_name(kRealizedPartNames, h.part->part)}, {"component", h.part->component}});
  return out;
}

json field_json(const Scene& s) {
  const SceneParams& p = s.params();
  json sing = json::array();
  for (const auto& x : s.field().analysis.singularities)
    sing.push_back({{"vertex", x.vertex}, {"k", x.k}, {"index", double(x.k) / p.N}});
  return {{"singularities", sing},
          {"poincareHopf", {{"sumK", s.field().analysis.sum_k}, {"Nchi", (long long)p.N * s.input_mesh().euler_characteristic()},
                            {"holds", s.field().analysis.poincare_hopf}}},
          {"holonomy", s.field().analysis.holonomy},
          {"generators", static_cast<int>(s.field().generators.size())}};
}

json jobs_json(const SceneJobs& jobs) {
  const SceneJob* job = jobs.job();
  const JobFigures& last = jobs.last();
  return {{"job", job ? json{{"stepName", job->step_name()}, {"progress", job->progress()}, {"steps", jobs.running().step_ms.size()}}
                      : json(nullptr)},
          {"lastJob", {{"ok", last.ok}, {"error", last.error}, {"steps", last.step_ms.size()},
                       {"longestStepMs", last.longest_step_ms()}, {"totalMs", last.total_ms()}, {"stepMs", last.step_ms}}},
          {"error", jobs.last_error()},
          {"editMs", jobs.last_edit_ms()}};
}

// state().scene.loopTrace: null, or the loop round the inflated ramification point with how
// far the marker is round it and what its shadow on the base has done so far (measured).
json loop_trace_json(const SceneView& sv) {
  const RamificationLoop* loop = sv.loop_trace.loop(sv.scene());
  if (!loop) return nullptr;
  const BranchedCover& c = sv.scene().realization().cover->cover;
  const double at = *sv.loop_trace.at();
  const int n = static_cast<int>(loop->face.size());
  const int marker = std::min(n - 1, static_cast<int>(at * n));
  std::set<int> passed;
  for (int i = 0; i <= marker; ++i) passed.insert(c.layer(loop->face[i]));
  const auto nine = [](double x) { return std::round(x * 1e9) / 1e9; };  // 3, not 2.9999999999999996
  return {{"at", at}, {"vertex", loop->vertex}, {"baseVertex", loop->base_vertex}, {"e", loop->e},
          {"turns", nine(loop->turns)}, {"turnsSoFar", nine(loop_turns_at(*loop, at))},
          {"layer", c.layer(loop->face[marker])}, {"layersPassed", static_cast<int>(passed.size())}};
}

// The cover tools (cover_parts.h ... handle_selection.h): the last part drag with its per-move
// figures, the stroke being drawn, the selected handle triangles, the deformation's handles
// and motions.
json cover_tools_json(const SceneView& sv) {
  const PartDrag& d = sv.part_drag();
  const PartMoveFigures& f = d.figures();
  const DeformationParams& def = sv.scene().params().deformation;
  json motions = json::array();
  for (const HandleMotion& m : def.motions) motions.push_back({{"translate", m.translate}, {"rotate", m.rotate_deg}});
  const CoverStroke& st = sv.stroke();
  return {{"partDrag", {{"kind", enum_name(kPartDragKindNames, d.kind())}, {"active", d.active()}, {"index", d.index()},
                        {"moves", f.moves}, {"lastMoveMs", f.last_ms}, {"maxMoveMs", f.max_ms}, {"meanMoveMs", f.mean_ms()}}},
          {"stroke", st.active() ? json{{"kind", st.kind == StrokeKind::tube ? "tube" : "lasso"}, {"points", st.points.size()}}
                                 : json(nullptr)},
          {"handleSelection", sv.selection().faces()},
          {"activeHandle", sv.selection().active_handle},
          {"deformation", {{"handles", def.handles}, {"motions", motions}}}};
}

json view_json(const SceneView& sv) {
  const PickState& picks = sv.picks();
  const OverlayOptions& o = sv.overlay;
  const ConstructionView& cv = sv.construction();
  const std::optional<Fiber>& hf = picks.hover_fiber;
  return {{"realization", realization_json(sv.scene())},
          {"explode", sv.scene().params().explode},
          {"arrangement", enum_name(kArrangementNames, sv.layout().arrangement)},
          {"constructionStep", cv.step},
          {"constructionSteps", ConstructionView::num_steps()},
          {"constructionStepName", cv.step_name()},
          {"fiber", picks.fiber && fiber_fits(sv.drawn_cover(), *picks.fiber) ? fiber_json(sv, *picks.fiber) : json(nullptr)},
          {"loopTrace", loop_trace_json(sv)},
          {"pending", picks.pending ? json(*picks.pending) : json(nullptr)},
          {"hover", picks.hover ? hover_json(sv, *picks.hover) : json(nullptr)},
          {"hoverFiberCount", hf && hf->from != FiberOrigin::cover ? hf->count() : 0},
          {"tool", enum_name(kSceneToolNames, sv.tool())},
          {"overlay", {{"cutGraph", o.cut_graph}, {"essential", o.essential}, {"loops", o.generators}, {"glyphs", o.glyphs},
                       {"directions", o.directions},
                       {"directionStride", direction_face_stride(sv.scene().cover_base().num_faces())}}}};
}
}  // namespace

json scene_state_json(const SceneView& sv) {
  const Scene& s = sv.scene();
  const VerifiedCover& vc = s.cover();
  const SceneParams& p = s.params();
  json out = {
      {"visible", sv.visible()},
      {"revision", s.revision()},
      {"mesh", {{"kind", enum_name(kMeshSourceKindNames, p.mesh.kind)}, {"name", p.mesh.name}, {"faces", p.mesh.faces}}},
      {"N", p.N},
      {"fieldMode", enum_name(kFieldModeNames, p.field_mode)},
      {"inputMesh", counts(s.input_mesh())},
      {"fieldMesh", counts(s.field_mesh())},
      {"coverBase", counts(s.cover_base())},
      {"cover", cover_json(vc)},
      {"ramification", ramification_json(vc)},
      {"canUndo", s.can_undo()},
      {"canRedo", s.can_redo()},
      {"cutEdits", static_cast<int>(p.cut_edits.size())},
      {"essentialEdges", static_cast<int>(essential_cut_graph_edges(vc.cut).size())},
      {"uploadMs", sv.surfaces().upload_ms()},
      {"fieldNote", s.field_design_note()},
      {"colourBy", enum_name(kCoverColouringNames, sv.colour_by)},
      {"componentLabel", sv.component_label()},
      {"repair", sv.jobs().repair_label().empty() ? json(nullptr) : json(sv.jobs().repair_label())},
  };
  out.update(field_json(s));
  out.update(view_json(sv));
  out.update(cover_tools_json(sv));
  out.update(jobs_json(sv.jobs()));
  return out;
}

}  // namespace bcs::web
