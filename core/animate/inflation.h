#pragma once
// What the two inflations of the paper's section 7 share (ramification_inflation.h,
// handle_inflation.h): a region of the cover is charted onto a flat domain (a disk, a
// flat cylinder), the chart is placed on a target surface (a hemisphere, a half torus) in the
// space of the rest pose, and the region morphs there while a transition ring follows
// (region_morph.h). Construct once per choice of region and ring (charts and ring
// factorised, in steps if asked), then:
//  - positions(t): a frame, one pass over the vertices;
//  - retarget(params): a new target shape on the same regions, one back-substitution;
//  - set_rest(rest): a new rest pose (the realization changed), one back-substitution.
// The cover's connectivity is never touched: every frame is a realization of the same cover.
// Nothing is kept of the cover and base passed in: they need not outlive the object.
#include <memory>
#include <optional>
#include <vector>

#include "core/animate/inflation_params.h"
#include "core/animate/region_morph.h"
#include "core/animate/stepped_chart.h"
#include "core/cover/branched_cover.h"

namespace bcs {

// The largest automatic size of an inflated region (radius of R, width of a band), in radii:
// large enough to show the target shape's pattern, small enough to stay a neighbourhood.
inline constexpr double kMaxAutomaticRegionSize = 0.3;
// ... but at least this many mean edge lengths (round the point, on each side of the loop),
// so that the target shape has faces enough to be seen: on a coarse mesh this wins.
inline constexpr double kMinAutomaticRings = 3;

class Inflation {
 public:
  virtual ~Inflation() = default;
  Inflation(const Inflation&) = delete;  // it points into itself (its chart)
  Inflation& operator=(const Inflation&) = delete;

  bool prepare(double budget_ms);
  double prepare_progress() const;
  bool ready() const { return morph_->posed(); }

  // Positions per cover vertex at t in [0, 1] (CoverError otherwise): the rest pose at 0, the
  // region on its target at 1. InternalError before prepare() finished.
  void positions(double t, std::vector<Vec3>& out) const { morph_->positions(t, out); }
  std::vector<Vec3> positions(double t) const;

  const std::vector<MorphPart>& vertex_parts() const { return morph_->parts(); }
  const std::vector<MorphPart>& face_parts() const { return face_part_; }
  const std::vector<Vec3>& rest() const { return rest_; }
  const std::vector<Vec3>& target() const { return target_; }  // per vertex: on the region, rest elsewhere
  int num_transition() const { return morph_->num_transition(); }

  // The parameters with every automatic value filled in (t left 0).
  virtual InflationParams resolved() const = 0;
  // New parameters of the same kind. When they keep the regions (the same point or loop,
  // size or width, transition; empty ones meaning the automatic values), the target is
  // placed anew, one back-substitution once prepared, and true is returned; otherwise false
  // and nothing changes (build a new inflation). Throws CoverError, changing nothing, for bad
  // target values.
  virtual bool retarget(const InflationParams& params) = 0;
  // Throws InternalError unless there is one position per cover vertex.
  void set_rest(std::vector<Vec3> rest);

 protected:
  Inflation(std::vector<Vec3> rest, const SurfaceMesh& cover_mesh, const SurfaceMesh& base);
  // The target shape's frame and sizes from the user's parameters and rest_ (automatic values
  // filled in); throws CoverError for bad values. Called on construction, retarget, set_rest.
  virtual void resolve_target() = 0;
  // Targets of the region's vertices (per cover vertex; rest elsewhere) from the chart and the
  // resolved target; only once the chart is ready.
  virtual std::vector<Vec3> place() const = 0;
  // The derived constructor calls this once its chart and parts are known: the morph (its
  // factorisation) and the face parts. `chart` must live as long as this inflation.
  void set_morph(const BranchedCover& cover, const SurfaceMesh& base, SteppedChart& chart,
                 std::vector<MorphPart> part, Factorise when);
  void pose();  // targets, then the morph's back-substitution; only once prepared
  bool charted_and_factorised() const { return morph_->factorised() && stepped_chart_->ready(); }
  // Takes `next` as the user's parameters and places the target anew (posed once prepared);
  // when that throws, the old ones are kept and the error goes on.
  template <class Params>
  void replace_user_params(Params& user, const Params& next) {
    const Params old = user;
    user = next;
    try {
      resolve_target();
    } catch (...) {
      user = old;
      throw;
    }
    if (charted_and_factorised()) pose();
  }

  std::vector<Vec3> rest_;
  double radius_ = 1;  // the base's bounding radius: params in radii times this

 private:
  SteppedChart* stepped_chart_ = nullptr;  // the derived class's chart
  std::optional<RegionMorph> morph_;
  std::vector<MorphPart> face_part_;
  std::vector<Vec3> target_;
};

// The inflation `params` choose (kind ramification or handle; CoverError for none), on the
// cover with `rest` positions; `handle_loops` from cover_handle_loops (used for handles).
std::unique_ptr<Inflation> make_inflation(const BranchedCover& cover, const SurfaceMesh& base, std::vector<Vec3> rest,
                                          const InflationParams& params, const std::vector<std::vector<int>>& handle_loops,
                                          Factorise when = Factorise::now);

// Shared checks for target values, one-line CoverErrors naming the parameter.
void check_positive(double value, const char* what);      // finite and > 0
void check_non_negative(double value, const char* what);  // finite and >= 0
Vec3 checked_point(const std::array<double, 3>& p, const char* what);      // finite
Vec3 checked_direction(const std::array<double, 3>& d, const char* what);  // finite, non-zero
// Sum over faces of their area vectors at `positions`: the normal side of a region (its length is the area for a flat one).
Vec3 vector_area(const SurfaceMesh& mesh, const std::vector<int>& faces, const std::vector<Vec3>& positions);

}  // namespace bcs
