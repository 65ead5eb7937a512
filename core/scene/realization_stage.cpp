#include "core/scene/realization_stage.h"

#include <numeric>

#include "core/animate/handle_loops.h"
#include "core/animate/ramification_inflation.h"
#include "core/common/error.h"
#include "core/field/singularities.h"
#include "core/realize/layer_placement.h"
#include "core/realize/realized_field.h"

namespace bcs {

namespace {

std::string percent(double progress) { return " (" + std::to_string(static_cast<int>(100 * progress)) + "%)"; }

std::string holonomy_list(const std::vector<int>& h) {
  std::string s = "(";
  for (size_t i = 0; i < h.size(); ++i) s += (i ? ", " : "") + std::to_string(h[i]);
  return s + ")";
}

// The refusals that need no construction: higher-order singularities, and generator
// holonomies that join the layers round a handle (named with the ones that would not).
void check_tubes_apply(const FieldStage& f, const TubeParams& t) {
  const int N = f.field.N;
  check_tube_singularities(N, f.analysis.k);
  if (N == 1 || f.generators.empty()) return;
  const std::vector<int> want = tube_holonomy(f.mesh, f.field, f.analysis.k, f.generators, t.groups);
  if (want != f.analysis.holonomy)
    throw CoverError("the field turns the layers round a handle (generator holonomies " + holonomy_list(f.analysis.holonomy) +
                     "): the tube realization needs " + holonomy_list(want) +
                     "; set the holonomies to those, or use the laplacian, stacked or colocated realization");
}

}  // namespace

double layer_spacing_radii(RealizationMode mode, double explode) {
  const double spread = (mode == RealizationMode::stacked || mode == RealizationMode::laplacian ? 1.0 : 0.0) + explode;
  return kDefaultLayerSpacing * spread;
}

SurfaceMesh RealizationStage::mesh() const {
  SurfaceMesh m = cover->cover.mesh;
  if (!at_cover_positions()) m.positions() = positions();
  return m;
}

bool same_realization_parts(const RealizationParams& before, const RealizationParams& after, bool field_changed,
                            bool cover_rebuilt) {
  if (before.mode != after.mode) return false;
  switch (after.mode) {
    case RealizationMode::tubes:
      return !field_changed && before.tubes.groups == after.tubes.groups &&
             before.tubes.routing_rounds == after.tubes.routing_rounds;
    case RealizationMode::laplacian: return !cover_rebuilt && before.threshold == after.threshold;
    case RealizationMode::colocated:
    case RealizationMode::stacked: return !cover_rebuilt;
  }
  return false;
}

bool same_deformation(const RealizationParams& before, const RealizationParams& after) {
  return before.deformation.handles == after.deformation.handles;
}

bool same_rest(const RealizationParams& before, const RealizationParams& after) {
  RealizationParams b = before;
  b.animation = after.animation;
  return b == after;
}

RealizationBuild::RealizationBuild(Input in) : in_(std::move(in)), out_(std::make_shared<RealizationStage>()) {
  out_->mode = in_.next.mode;
  if (in_.same_parts && in_.previous) {
    const RealizationStage& was = *in_.previous;
    out_->cover = was.cover;
    out_->tubes = was.tubes;
    out_->connection = was.connection;
    out_->handle_loops = was.handle_loops;
    step_ = Step::place;
    if (in_.same_rest && in_.same_deformation) {  // only the animation changes: keep the rest pose
      out_->layout = was.layout;
      out_->deformation = was.deformation;
      out_->placed_at = was.placed_at;
      out_->rest_at = was.rest_at;
      step_ = Step::animate_start;
    }
    return;
  }
  in_.same_deformation = false;
  switch (in_.next.mode) {
    case RealizationMode::tubes: step_ = Step::tube_check; break;
    case RealizationMode::laplacian:
      out_->cover = in_.cover;
      step_ = Step::connect;
      break;
    case RealizationMode::colocated:
    case RealizationMode::stacked:
      out_->cover = in_.cover;
      step_ = Step::place;
      break;
  }
}

RealizationBuild::~RealizationBuild() = default;

bool RealizationBuild::done() const { return step_ == Step::done; }

void RealizationBuild::step() {
  const RealizationParams& p = in_.next;
  switch (step_) {
    case Step::tube_check:
      check_tubes_apply(*in_.field, p.tubes);
      step_ = Step::tube_refine;
      break;
    case Step::tube_refine: {
      TubeOptions o;
      o.groups = p.tubes.groups;
      o.routing_rounds = p.tubes.routing_rounds;
      tube_base_ = std::make_unique<TubeBaseBuild>(refine_tube_base(in_.field->mesh, in_.field->field, in_.field->analysis.k, o));
      step_ = Step::tube_verify;
      break;
    }
    case Step::tube_verify:
      cover_verify_structure_step(tube_base_->cover);
      step_ = Step::tube_verify_lifted;
      break;
    case Step::tube_verify_lifted:
      cover_verify_lifted_step(tube_base_->cover);
      step_ = Step::tube_start;
      break;
    case Step::tube_start:
      tubes_ = std::make_shared<TubeRealization>(start_tube_realization(finish_tube_base(std::move(*tube_base_))));
      tube_base_.reset();
      step_ = Step::tube_route;
      break;
    case Step::tube_route:
      if (route_tubes_round(*tubes_, p.tubes.routing_rounds)) {
        out_->tubes = tubes_;
        out_->cover = std::shared_ptr<const VerifiedCover>(tubes_, &tubes_->base.verified);
        step_ = Step::place;
      }
      break;
    case Step::connect:  // the connection keeps references to the cover, which in_ holds
      connection_ = std::make_shared<LaplacianConnection>(in_.cover->cover, in_.cover->safe.mesh, p.threshold, Factorise::in_steps);
      step_ = Step::connect_factorise;
      [[fallthrough]];
    case Step::connect_factorise:
      if (connection_->prepare(kStepBudgetMs)) {
        out_->connection = connection_;
        step_ = Step::place;
      }
      break;
    case Step::place: place(); break;
    case Step::deform_setup:
      deformation_ = std::make_shared<Deformation>(out_->cover->cover, out_->cover->safe.mesh, out_->placed(),
                                                   p.deformation.handles, Factorise::in_steps);
      step_ = Step::deform_factorise;
      break;
    case Step::deform_factorise:
      if (deformation_->prepare(kStepBudgetMs)) {
        out_->deformation = deformation_;
        step_ = Step::deform;
      }
      break;
    case Step::deform:
      out_->rest_at = std::make_shared<const std::vector<Vec3>>(out_->deformation->deform(p.deformation.motions, out_->placed()));
      start_animating();
      break;
    case Step::animate_start:
    case Step::animate_loops:
    case Step::animate_setup:
    case Step::animate_prepare:
    case Step::animate_pose: animate_step(); break;
    case Step::done: break;
  }
}

namespace {
bool all_identity(const std::vector<LayerTransform>& transforms) {
  for (const LayerTransform& t : transforms)
    if (!t.is_identity()) return false;
  return true;
}
}  // namespace

void RealizationBuild::place() {
  const RealizationParams& p = in_.next;
  const VerifiedCover& c = *out_->cover;
  RealizationStage& s = *out_;
  if (p.mode == RealizationMode::tubes) {
    const TubeRealization& r = *s.tubes;
    s.layout = p.tubes.layout.value_or(r.layout);
    // Re-place from the previous stage's placement when it has the same parts: only what moved.
    const bool from_previous = in_.previous && in_.previous->tubes == s.tubes && in_.previous->placed_at;
    std::vector<Vec3> placed = from_previous ? in_.previous->placed() : r.realization.positions;
    place_tube_layout(r, from_previous ? in_.previous->layout : r.layout, s.layout, placed);
    s.placed_at = std::make_shared<const std::vector<Vec3>>(std::move(placed));
  } else if (p.mode == RealizationMode::colocated && p.explode == 0 && all_identity(p.layer_transforms)) {
    // Every layer where the base is: the cover mesh's own positions, not a copy.
    s.placed_at = std::shared_ptr<const std::vector<Vec3>>(s.cover, &c.cover.mesh.positions());
  } else {
    const LayerPlacement placement =
        layer_placement(c.safe.mesh, c.cover.N, p.layer_transforms, layer_spacing_radii(p.mode, p.explode));
    s.placed_at = std::make_shared<const std::vector<Vec3>>(p.mode == RealizationMode::laplacian
                                                                ? s.connection->realize(placement).positions
                                                                : placed_positions(c.cover, c.safe.mesh, placement));
  }
  if (p.deformation.handles.empty()) {
    s.rest_at = s.placed_at;
    start_animating();
  } else if (in_.same_deformation && in_.previous && in_.previous->deformation) {
    s.deformation = in_.previous->deformation;
    step_ = Step::deform;
  } else {
    step_ = Step::deform_setup;
  }
}

void RealizationBuild::start_animating() {
  RealizationStage& s = *out_;
  animation_ = in_.next.animation;
  if (animation_.kind == InflationKind::none) {
    s.positions_at = s.rest_at;
    step_ = Step::done;
    return;
  }
  if (!(animation_.t >= 0 && animation_.t <= 1)) throw CoverError("the animation's t must be a number from 0 to 1");
  if (animation_.kind == InflationKind::ramification && animation_.ramification.vertex < 0) {
    const std::vector<int> points = ramification_points(s.cover->cover);
    if (!points.empty()) animation_.ramification.vertex = points[0];  // else the inflation says there is none
  }
  if (!s.handle_loops && in_.previous && in_.previous->cover == s.cover) s.handle_loops = in_.previous->handle_loops;
  if (animation_.kind == InflationKind::handle && !s.handle_loops) step_ = Step::animate_loops;
  else if (take_over_inflation()) pose();  // a new t or target shape: in this step
  else step_ = Step::animate_setup;
}

void RealizationBuild::pose() {
  RealizationStage& s = *out_;
  const Inflation& inflation = *s.inflation->inflation;
  auto frame = std::make_shared<std::vector<Vec3>>();
  inflation.positions(animation_.t, *frame);
  s.positions_at = std::move(frame);
  s.animation = inflation.resolved();
  s.animation.kind = animation_.kind;
  s.animation.t = animation_.t;
  step_ = Step::done;
}

bool RealizationBuild::take_over_inflation() {
  if (!in_.previous || in_.previous->cover != out_->cover || !in_.previous->inflation) return false;
  StageInflation& shared = *in_.previous->inflation;
  InflationParams want = animation_;
  want.t = 0;
  if (shared.set_to.kind != want.kind) return false;
  if (!(shared.set_to == want)) {
    if (!shared.inflation->retarget(want)) return false;  // other regions: a new inflation
    shared.set_to = want;
  }
  if (shared.rest != out_->rest_at) {
    shared.inflation->set_rest(out_->rest());
    shared.rest = out_->rest_at;
  }
  out_->inflation = in_.previous->inflation;
  return true;
}

void RealizationBuild::animate_step() {
  RealizationStage& s = *out_;
  switch (step_) {
    case Step::animate_start: start_animating(); break;
    case Step::animate_loops:
      s.handle_loops = std::make_shared<const std::vector<std::vector<int>>>(cover_handle_loops(s.cover->cover, s.cover->safe.mesh));
      step_ = Step::animate_setup;
      break;
    case Step::animate_setup: {
      static const std::vector<std::vector<int>> kNoLoops;
      InflationParams want = animation_;
      want.t = 0;
      inflation_ = std::make_shared<StageInflation>();
      inflation_->inflation = make_inflation(s.cover->cover, s.cover->safe.mesh, s.rest(), want,
                                             s.handle_loops ? *s.handle_loops : kNoLoops, Factorise::in_steps);
      inflation_->set_to = want;
      inflation_->rest = s.rest_at;
      step_ = Step::animate_prepare;
      break;
    }
    case Step::animate_prepare:
      if (inflation_->inflation->prepare(kStepBudgetMs)) {
        s.inflation = inflation_;
        step_ = Step::animate_pose;
      }
      break;
    case Step::animate_pose: pose(); break;
    default: break;
  }
}

std::string RealizationBuild::step_name() const {
  switch (step_) {
    case Step::tube_check: return "tubes: checking the singularities and holonomies";
    case Step::tube_refine: return "tubes: refining the base round each docking station";
    case Step::tube_verify: return "tubes: verifying the refined cover: closed, manifold, Riemann-Hurwitz";
    case Step::tube_verify_lifted: return "tubes: verifying the refined cover: lifted indices";
    case Step::tube_start: return "tubes: charting the docking stations and tubes";
    case Step::tube_route: return "tubes: routing round what they cross (round " + std::to_string(tubes_->routing_rounds + 1) + ")";
    case Step::connect: return "Laplacian connection: each vertex's layers";
    case Step::connect_factorise: return "Laplacian connection: " + connection_->prepare_step_name();
    case Step::place: return "placing the layers";
    case Step::deform_setup: return "deformation: handle weights";
    case Step::deform_factorise: return "deformation: factorising" + percent(deformation_->prepare_progress());
    case Step::deform: return "deformation: solving";
    case Step::animate_start: return "animation: choosing the region";
    case Step::animate_loops: return "animation: the cover's handle loops (tree-cotree)";
    case Step::animate_setup:
      return animation_.kind == InflationKind::handle ? "handle inflation: growing the band round the loop"
                                                      : "ramification-point inflation: growing the disk round the point";
    case Step::animate_prepare: return "animation: charting and factorising" + percent(inflation_->inflation->prepare_progress());
    case Step::animate_pose: return "animation: the frame at t";
    case Step::done: return "done";
  }
  return "";
}

std::shared_ptr<RealizationStage> RealizationBuild::take() {
  if (!done()) throw InternalError("RealizationBuild::take before the last step: this is a bug");
  return std::move(out_);
}

RealizationMeasure::RealizationMeasure(std::shared_ptr<const RealizationStage> stage)
    : out_(std::make_shared<RealizationStage>(*stage)) {
  base_face_ = cover_face_base_faces(out_->cover->cover);
  direction_ = cover_face_directions(out_->cover->cover);
}

RealizationMeasure::~RealizationMeasure() = default;

void RealizationMeasure::step() {
  const VerifiedCover& c = *out_->cover;
  switch (step_) {
    case Step::structure: {
      // This half reads no positions: the cover mesh itself stands for the realized one.
      CoverCheck check(c.safe.mesh, c.safe.field, c.cover.mesh, base_face_, direction_, c.cover.base_vertex,
                       c.safe_geometry.get());
      check.check_structure();
      out_->check.emplace();
      out_->check->report = check.take_report();
      step_ = Step::lifted;
      break;
    }
    case Step::lifted: {
      RealizationCheck& r = *out_->check;
      try {
        if (!lifted_) {
          if (!out_->at_cover_positions()) moved_.emplace(out_->mesh());
          lifted_ = std::make_unique<SteppedLiftedIndices>(c.cover, c.safe.mesh, c.safe.field, moved_ ? *moved_ : c.cover.mesh);
        }
        if (!lifted_->step(kStepBudgetMs)) break;
        const std::vector<int>& index = lifted_->indices();
        std::vector<int> k(c.safe.mesh.num_vertices(), 0);
        for (const Ramification& ram : c.cover.ramification) k[ram.base_vertex] = ram.k;
        const int N = c.cover.N;
        for (size_t v = 0; v < index.size(); ++v) {
          const int kv = k[c.cover.base_vertex[v]];
          r.wrong_lifted_indices += index[v] != (kv - N) / std::gcd(kv, N) + 1;
        }
        r.lifts_checked = static_cast<int>(index.size());
      } catch (const MeshError& e) {  // a degenerate realized face has no tangent plane
        r.report.failures.push_back(std::string("lifted indices not measured: ") + e.what());
      }
      lifted_.reset();
      moved_.reset();
      step_ = Step::count;
      break;
    }
    case Step::count:
      if (!count_) count_ = std::make_unique<SelfIntersectionCount>(out_->positions(), c.cover.mesh.triangles());
      if (count_->step(kStepBudgetMs)) {
        out_->self_intersections = count_->count();
        count_.reset();
        step_ = Step::done;
      }
      break;
    case Step::done: break;
  }
}

std::string RealizationMeasure::step_name() const {
  switch (step_) {
    case Step::structure: return "measuring the realization: closed, manifold, genus";
    case Step::lifted: return std::string("measuring the realization: lifted indices, ") + (lifted_ ? lifted_->next_part() : "the frames");
    case Step::count:
      return "counting self-intersections" + (count_ ? " (" + std::to_string(count_->count()) + " so far)" : std::string());
    case Step::done: return "done";
  }
  return "";
}

std::shared_ptr<RealizationStage> RealizationMeasure::take() {
  if (!done()) throw InternalError("RealizationMeasure::take before the last step: this is a bug");
  return std::move(out_);
}

std::shared_ptr<RealizationStage> build_realization(const RealizationParams& params, std::shared_ptr<const FieldStage> field,
                                                    std::shared_ptr<const VerifiedCover> cover) {
  RealizationBuild build({params, std::move(field), std::move(cover), nullptr, false, false, false});
  while (!build.done()) build.step();
  RealizationMeasure measure(build.take());
  while (!measure.done()) measure.step();
  return measure.take();
}

}  // namespace bcs
