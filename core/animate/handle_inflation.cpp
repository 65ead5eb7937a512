#include "core/animate/handle_inflation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <string>

#include "core/animate/handle_loops.h"
#include "core/animate/loop_band.h"
#include "core/common/error.h"
#include "core/common/number_text.h"
#include "core/realize/edge_distances.h"

namespace bcs {

namespace {

constexpr double kShrink = 0.8;  // automatic widths are tried smaller by this until the band fits
constexpr int kMaxTries = 40;

const std::vector<int>& chosen_loop(const std::vector<std::vector<int>>& loops, int index) {
  if (loops.empty())
    throw CoverError("this cover has no handle (every component is a sphere), so there is no handle loop to inflate");
  if (index < 0 || index >= static_cast<int>(loops.size()))
    throw CoverError("handle loop " + std::to_string(index) + " does not exist: the cover has " +
                     std::to_string(loops.size()) + " handle loops, 0 to " + std::to_string(loops.size() - 1));
  return loops[index];
}

}  // namespace

HandleInflation::HandleInflation(const BranchedCover& cover, const SurfaceMesh& base, std::vector<Vec3> rest,
                                 const std::vector<std::vector<int>>& loops, const HandleInflationParams& params,
                                 Factorise when)
    : Inflation(std::move(rest), cover.mesh, base), index_(params.loop), user_(params) {
  const std::vector<int>& halfedges = chosen_loop(loops, index_);
  loop_ = loop_vertices(cover.mesh, halfedges);
  const std::vector<double> length = cover_halfedge_lengths(cover, base);
  for (int h : halfedges) loop_length_ += length[h];
  const std::vector<double> distance = edge_distances(cover.mesh, length, loop_);
  choose_band(cover, base, distance);
  const double reach = (0.5 * *params_.width + *params_.transition) * radius_;
  std::vector<MorphPart> part(cover.mesh.num_vertices(), MorphPart::fixed);
  for (int v = 0; v < cover.mesh.num_vertices(); ++v)
    if (band_.local[v] >= 0)
      part[v] = MorphPart::region;
    else if (*params_.transition > 0 && distance[v] <= reach)
      part[v] = MorphPart::transition;
  chart_.emplace(band_.mesh, when);
  a_on_left_ = loop_has_loop_a_on_its_left(cover, halfedges);
  set_morph(cover, base, *chart_, std::move(part), when);
  resolve_target();
  if (when == Factorise::now) prepare(std::numeric_limits<double>::infinity());
}

// The band and the widths: the automatic width first (a message suggests it), then the user's.
void HandleInflation::choose_band(const BranchedCover& cover, const SurfaceMesh& base, const std::vector<double>& distance) {
  const SurfaceMesh& m = cover.mesh;
  double star = 0;  // the band never gets thinner than the loop's neighbours
  for (int v : loop_)
    for (int h : m.outgoing_halfedges(v)) star = std::max(star, 2 * distance[m.head(h)]);
  const auto band_problem = [&](double width) {
    LoopBand b = loop_band(cover, base, loop_, distance, width);
    band_ = std::move(b.patch);
    return b.problem;
  };
  const double edge = loop_length_ / static_cast<double>(loop_.size());
  double width = std::max(std::min(kDefaultBandWidthShare * loop_length_, kMaxAutomaticRegionSize * radius_),
                          2 * kMinAutomaticRings * edge);
  width = std::max(width, star);
  for (int tries = 0; !band_problem(width).empty(); ++tries) {
    if (width <= star || tries == kMaxTries)
      throw CoverError("the faces round handle loop " + std::to_string(index_) + " do not form a band (" +
                       band_problem(star) + "): this loop cannot be inflated");
    width = std::max(kShrink * width, star);
  }
  auto_width_ = width / radius_;
  params_ = user_;
  params_.width = auto_width_;
  if (user_.width) {
    check_positive(*user_.width, "the band width");
    const std::string problem = band_problem(*user_.width * radius_);
    if (!problem.empty())
      throw CoverError("the band of width " + short_number(*user_.width) + " radii round handle loop " +
                       std::to_string(index_) + " is not a cylinder (" + problem +
                       "): choose a smaller width (the automatic one is " + short_number(auto_width_) + " radii)");
    params_.width = *user_.width;
  }
  params_.transition = user_.transition.value_or(*params_.width);
  check_non_negative(*params_.transition, "the transition width");
}

// Whether the band's faces on the left of the loop (walking along its halfedges) reach the
// chart's loop A: then walking the loop is walking in increasing y (y increases to the left
// of x, and x runs from A to B).
bool HandleInflation::loop_has_loop_a_on_its_left(const BranchedCover& cover, const std::vector<int>& loop_halfedges) const {
  const SurfaceMesh& b = band_.mesh;
  std::vector<int> patch_face(cover.mesh.num_faces(), -1);
  for (size_t j = 0; j < band_.face.size(); ++j) patch_face[band_.face[j]] = static_cast<int>(j);
  std::vector<char> blocked(b.num_halfedges(), 0), seen(b.num_faces(), 0), on_a(b.num_vertices(), 0);
  std::deque<int> queue;
  for (int h : loop_halfedges) {
    const int ph = 3 * patch_face[SurfaceMesh::face_of(h)] + SurfaceMesh::corner_of(h);
    blocked[ph] = 1;
    blocked[b.twin(ph)] = 1;
    if (!seen[SurfaceMesh::face_of(ph)]) queue.push_back(SurfaceMesh::face_of(ph));
    seen[SurfaceMesh::face_of(ph)] = 1;
  }
  for (int v : chart_->loop_a()) on_a[v] = 1;
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (int c = 0; c < 3; ++c) {
      const int h = SurfaceMesh::halfedge(f, c), t = b.twin(h);
      if (t < 0 && on_a[b.tail(h)]) return true;
      if (t < 0 || blocked[h] || seen[SurfaceMesh::face_of(t)]) continue;
      seen[SurfaceMesh::face_of(t)] = 1;
      queue.push_back(SurfaceMesh::face_of(t));
    }
  }
  return false;
}

void HandleInflation::resolve_target() {
  // The loop in increasing y, its plane's normal, and the side the band faces.
  std::vector<Vec3> core(loop_.size());
  for (size_t i = 0; i < loop_.size(); ++i) core[i] = rest_[loop_[a_on_left_ ? i : loop_.size() - 1 - i]];
  Vec3 mean = Vec3::Zero(), area = Vec3::Zero();
  for (const Vec3& p : core) mean += p / static_cast<double>(core.size());
  for (size_t i = 0; i < core.size(); ++i) area += 0.5 * (core[i] - mean).cross(core[(i + 1) % core.size()] - mean);
  std::vector<Vec3> rest_of_band(band_.vertex.size());
  for (size_t i = 0; i < band_.vertex.size(); ++i) rest_of_band[i] = rest_[band_.vertex[i]];
  std::vector<int> all(band_.mesh.num_faces());
  for (int f = 0; f < band_.mesh.num_faces(); ++f) all[f] = f;
  const bool swap = area.dot(vector_area(band_.mesh, all, rest_of_band)) < 0;
  if (swap) area = -area;
  if (!(area.norm() > 0)) area = Vec3::UnitZ();
  const Vec3 axis = user_.axis ? checked_direction(*user_.axis, "the half torus axis") : Vec3(area.normalized());
  const Vec3 centre = user_.centre ? checked_point(*user_.centre, "the half torus centre") : mean;
  // Radii: lengths along the loop and across the band kept.
  const double major = loop_length_ / (2 * std::numbers::pi) / radius_;
  const double minor = std::min(*params_.width / std::numbers::pi, kMaxTubeShare * major);
  const double outer = user_.outer_radius.value_or(major + minor), inner = user_.inner_radius.value_or(major - minor);
  check_positive(outer, "the outer radius");
  check_positive(inner, "the inner radius");
  if (!(inner < outer))
    throw CoverError("the inner radius " + short_number(inner) + " is not smaller than the outer radius " + short_number(outer));
  if (!std::isfinite(user_.spin_deg)) throw CoverError("the half torus spin is not a finite number of degrees");
  const Vec3 towards = rest_[band_.vertex[swap ? chart_->cut().back() : chart_->cut().front()]] - centre;
  // Nothing below throws: the new target replaces the old one whole.
  swap_ = swap;
  frame_ = surface_frame(centre, axis, towards, user_.spin_deg);
  major_ = 0.5 * (outer + inner) * radius_;
  minor_ = 0.5 * (outer - inner) * radius_;
  params_.outer_radius = outer;
  params_.inner_radius = inner;
  params_.axis = {axis.normalized().x(), axis.normalized().y(), axis.normalized().z()};
  params_.centre = {centre.x(), centre.y(), centre.z()};
  params_.spin_deg = user_.spin_deg;
}

std::vector<Vec3> HandleInflation::place() const {
  std::vector<Vec3> target = rest_;
  const std::vector<Eigen::Vector2d>& xy = chart_->xy();
  for (size_t i = 0; i < band_.vertex.size(); ++i) {
    const double x = swap_ ? 1 - xy[i].x() : xy[i].x(), y = swap_ ? -xy[i].y() : xy[i].y();
    target[band_.vertex[i]] = half_torus_point(frame_, major_, minor_, x, y);
  }
  return target;
}

InflationParams HandleInflation::resolved() const {
  InflationParams p;
  p.kind = InflationKind::handle;
  p.handle = params_;
  return p;
}

bool HandleInflation::retarget(const InflationParams& p) {
  const HandleInflationParams& q = p.handle;
  if (p.kind != InflationKind::handle || q.loop != index_) return false;
  const double width = q.width.value_or(auto_width_);
  if (width != *params_.width || q.transition.value_or(width) != *params_.transition) return false;
  replace_user_params(user_, q);
  return true;
}

}  // namespace bcs
