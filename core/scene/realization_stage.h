#pragma once
// The realization stage: positions for the scene's verified cover in the scene's realization
// mode (docs/realization.md), computed after the cover stage in steps a scene job runs. A
// realization never invents topology: colocated, stacked and laplacian place the scene's
// cover; tubes rebuild the cover on a refined base (tube_base.h) and verify it first.
//
// Heavy parts (the tube base and its verification, the tubes' routing, the Laplacian
// factorisation, the deformation factorisation) are built once and shared, read-only, by
// every later stage built from the same cover and options: an edit that only moves things (a
// layer transform, a station, a tube's path, a handle's motion) is a re-placement or a
// back-substitution that rebuilds nothing.
//
// Measuring (RealizationMeasure) is a job of its own, so an edit shows before it is counted:
// the cover check's structural half on the realized mesh (chi, components, genus), the
// lifted indices of the field pushed forward onto the realized faces (realized_field.h) and
// the self-intersection count.
//
// The animation (core/animate) morphs the realization at the end: the layers placed, then
// deformed (the rest pose), then inflated to t (what is drawn and measured). A new t is one
// pass over the vertices; a new target shape or rest pose one back-substitution.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/animate/inflation.h"
#include "core/cover/verified_cover.h"
#include "core/realize/deformation.h"
#include "core/realize/laplacian_connection.h"
#include "core/realize/realized_field.h"
#include "core/realize/self_intersections.h"
#include "core/realize/tube_realization.h"
#include "core/scene/scene_params.h"
#include "core/scene/scene_stages.h"

namespace bcs {

// Measured on the realized mesh.
struct RealizationCheck {
  CoverReport report;  // the cover check's structural half: chi_cover, components, genus ...
  int lifts_checked = 0;  // cover vertices whose lifted index was measured (all of them, or 0 if it could not be)
  int wrong_lifted_indices = 0;  // lifts whose measured index is not (k - N) / gcd(k, N) + 1
  bool ok() const { return report.ok() && wrong_lifted_indices == 0; }
};

// The inflation of a realization, shared by the stages built on the same cover and regions.
// Retargeting changes it in place (Inflation::retarget, set_rest), so `set_to` and `rest`
// say what it holds now, and a stage that takes it over sets it to its own first.
struct StageInflation {
  std::unique_ptr<Inflation> inflation;
  InflationParams set_to;                          // what it was built or retargeted with (t 0)
  std::shared_ptr<const std::vector<Vec3>> rest;  // the rest pose it was given
};

struct RealizationStage {
  RealizationMode mode = RealizationMode::colocated;
  // What it places: the scene's cover, or for tubes the cover on the refined base (an alias
  // into `tubes`). Cover face ids of handles and picks refer to it.
  std::shared_ptr<const VerifiedCover> cover;
  std::shared_ptr<const TubeRealization> tubes;           // tubes: as built (default layout, routed)
  std::shared_ptr<const LaplacianConnection> connection;  // laplacian
  std::shared_ptr<const Deformation> deformation;         // when there are handles
  TubeLayout layout;            // tubes: the layout in effect (the user's or tubes->layout)
  // Per cover vertex: the layers placed; deformed (the animation's rest pose); inflated to the
  // animation's t (the realization drawn and measured). Shared, never copied per stage:
  // colocated without transforms is the cover mesh's own positions, and without handles or
  // animation the three are one vector.
  std::shared_ptr<const std::vector<Vec3>> placed_at, rest_at, positions_at;
  // The cover's homology loops (handle_loops.h), once a handle inflation needed them.
  std::shared_ptr<const std::vector<std::vector<int>>> handle_loops;
  std::shared_ptr<StageInflation> inflation;  // when the animation's kind is not none
  // The animation as shown: every automatic value filled in (Inflation::resolved), t as set;
  // kind none without one.
  InflationParams animation;
  std::optional<RealizationCheck> check;         // none until measured
  std::optional<long long> self_intersections;  // none until measured

  const std::vector<Vec3>& placed() const { return *placed_at; }
  const std::vector<Vec3>& rest() const { return *rest_at; }
  const std::vector<Vec3>& positions() const { return *positions_at; }
  bool measured() const { return check && self_intersections; }
  // The positions are the cover mesh's own (colocated, no transform, no deformation).
  bool at_cover_positions() const { return positions_at.get() == &cover->cover.mesh.positions(); }
  SurfaceMesh mesh() const;  // the cover mesh with the realized positions
};

// Builds the stage for `next` in steps. `previous` (the scene's stage, may be null) lends its
// heavy parts when `same_parts` says they fit: the same cover (or, for tubes, the same
// field) and the same mode and options. Throws CoverError (one line) when the realization
// cannot be built: tubes on a field whose holonomy joins the layers round a handle (the
// message names the holonomies tube_holonomy gives), higher-order singularities for tubes,
// a Laplacian threshold that holds nothing, bad handles; the job is then dropped.
class RealizationBuild {
 public:
  struct Input {
    RealizationParams next;
    std::shared_ptr<const FieldStage> field;
    std::shared_ptr<const VerifiedCover> cover;  // the scene's cover for `next`
    std::shared_ptr<const RealizationStage> previous;
    bool same_parts = false;       // previous's tubes / connection fit `next`
    bool same_deformation = false;  // and its deformation (the same handles on the same cover)
    bool same_rest = false;         // and every parameter but the animation: its rest pose fits
  };
  explicit RealizationBuild(Input in);
  ~RealizationBuild();

  bool done() const;
  void step();
  std::string step_name() const;  // what the next step computes
  std::shared_ptr<RealizationStage> take();  // once done

 private:
  enum class Step {
    tube_check, tube_refine, tube_verify, tube_verify_lifted, tube_start, tube_route,
    connect, connect_factorise, place, deform_setup, deform_factorise, deform,
    animate_start, animate_loops, animate_setup, animate_prepare, animate_pose, done
  };
  static constexpr double kStepBudgetMs = 30;
  void place();
  void animate_step();
  void start_animating();
  bool take_over_inflation();  // the previous stage's inflation, set to this stage's target and rest
  void pose();                 // the frame at t
  Input in_;
  std::shared_ptr<RealizationStage> out_;
  std::unique_ptr<TubeBaseBuild> tube_base_;
  std::shared_ptr<TubeRealization> tubes_;
  std::shared_ptr<LaplacianConnection> connection_;
  std::shared_ptr<Deformation> deformation_;
  std::shared_ptr<StageInflation> inflation_;
  InflationParams animation_;  // the animation asked for, its automatic ramification point chosen
  Step step_ = Step::done;
};

// Whether a stage built for `before` on its cover can lend its heavy parts to `after`:
// `cover_rebuilt` / `field_changed` say whether the scene's cover / field change too.
bool same_realization_parts(const RealizationParams& before, const RealizationParams& after, bool field_changed,
                            bool cover_rebuilt);
bool same_deformation(const RealizationParams& before, const RealizationParams& after);
// The same parameters but for the animation: the rest pose does not change.
bool same_rest(const RealizationParams& before, const RealizationParams& after);

// Measures a stage in steps (structure, lifted indices, then the self-intersection count a
// budget at a time); take() gives the stage with check and self_intersections filled.
class RealizationMeasure {
 public:
  explicit RealizationMeasure(std::shared_ptr<const RealizationStage> stage);
  ~RealizationMeasure();
  bool done() const { return step_ == Step::done; }
  void step();
  std::string step_name() const;
  std::shared_ptr<RealizationStage> take();

 private:
  enum class Step { structure, lifted, count, done };
  static constexpr double kStepBudgetMs = 30;
  std::shared_ptr<RealizationStage> out_;
  std::vector<int> base_face_, direction_;
  std::optional<SurfaceMesh> moved_;              // the realized mesh, while its indices are measured
  std::unique_ptr<SteppedLiftedIndices> lifted_;  // in parts, a step each
  std::unique_ptr<SelfIntersectionCount> count_;
  Step step_ = Step::structure;
};

// The stage of `params` at once, measured (the CLI, tests and benchmarks).
std::shared_ptr<RealizationStage> build_realization(const RealizationParams& params,
                                                    std::shared_ptr<const FieldStage> field,
                                                    std::shared_ptr<const VerifiedCover> cover);

// The spread between layers for a mode, in bounding radii of the base: the web view's
// stacked layout (kDefaultLayerSpacing per unit of spread) with explode added; laplacian
// spreads like stacked, so its layers are apart to be joined.
double layer_spacing_radii(RealizationMode mode, double explode);

}  // namespace bcs
