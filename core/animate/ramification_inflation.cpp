#include "core/animate/ramification_inflation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/common/error.h"
#include "core/common/number_text.h"
#include "core/mesh/geometry.h"
#include "core/realize/edge_distances.h"

namespace bcs {

namespace {

constexpr double kShrink = 0.8;  // automatic sizes are tried smaller by this until the region fits
constexpr int kMaxTries = 40;

std::string list_of(const std::vector<int>& ids) {
  constexpr size_t kShown = 8;
  std::string s;
  for (size_t i = 0; i < std::min(ids.size(), kShown); ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
  if (ids.size() > kShown) s += " and " + std::to_string(ids.size() - kShown) + " more";
  return s;
}

void check_ramification_point(const BranchedCover& cover, int v) {
  const std::vector<int> points = ramification_points(cover);
  if (points.empty())
    throw CoverError("this cover has no ramification point (no singular base vertex has ramification index > 1): there is nothing to inflate");
  if (std::binary_search(points.begin(), points.end(), v)) return;
  const bool exists = v >= 0 && v < cover.mesh.num_vertices();
  throw CoverError("cover vertex " + std::to_string(v) + (exists ? " is not a ramification point" : " does not exist") +
                   ": choose one of the cover vertices " + list_of(points) + " (the lifts with ramification index > 1)");
}

// The base's vector area round base vertex b: a normal side when the rest pose gives none.
Vec3 base_star_normal(const SurfaceMesh& base, int b) {
  Vec3 n = Vec3::Zero();
  for (int h : base.outgoing_halfedges(b)) {
    const auto& t = base.triangle(SurfaceMesh::face_of(h));
    n += (base.position(t[1]) - base.position(t[0])).cross(base.position(t[2]) - base.position(t[0]));
  }
  return n.norm() > 0 ? n : Vec3::UnitZ();
}

}  // namespace

std::vector<int> ramification_points(const BranchedCover& cover) {
  std::vector<int> out;
  for (const Ramification& r : cover.ramification)
    if (r.e > 1) out.insert(out.end(), r.cover_vertices.begin(), r.cover_vertices.end());
  std::sort(out.begin(), out.end());
  return out;
}

RamificationInflation::RamificationInflation(const BranchedCover& cover, const SurfaceMesh& base, std::vector<Vec3> rest,
                                             const RamificationInflationParams& params, Factorise when)
    : Inflation(std::move(rest), cover.mesh, base), vertex_(params.vertex), user_(params) {
  check_ramification_point(cover, vertex_);
  const int b = cover.base_vertex[vertex_];
  for (const Ramification& r : cover.ramification)
    if (r.base_vertex == b) e_ = r.e;
  base_normal_ = base_star_normal(base, b);
  const std::vector<double> distance = edge_distances(cover.mesh, cover_halfedge_lengths(cover, base), {vertex_});
  choose_region(cover, base, distance);
  const double reach = (*params_.size + *params_.transition) * radius_;
  std::vector<MorphPart> part(cover.mesh.num_vertices(), MorphPart::fixed);
  for (int v = 0; v < cover.mesh.num_vertices(); ++v)
    if (region_.local[v] >= 0)
      part[v] = MorphPart::region;
    else if (*params_.transition > 0 && distance[v] <= reach)
      part[v] = MorphPart::transition;
  chart_.emplace(region_.mesh, region_.local[vertex_], when);
  set_morph(cover, base, *chart_, std::move(part), when);
  resolve_target();
  if (when == Factorise::now) prepare(std::numeric_limits<double>::infinity());
}

// R and the sizes: the automatic size first (it is what a message suggests), then the user's.
void RamificationInflation::choose_region(const BranchedCover& cover, const SurfaceMesh& base,
                                          const std::vector<double>& distance) {
  const SurfaceMesh& m = cover.mesh;
  double star = 0, edges = 0, other = std::numeric_limits<double>::infinity();
  const std::vector<int> spokes = m.outgoing_halfedges(vertex_);
  for (int h : spokes) {
    star = std::max(star, distance[m.head(h)]);
    edges += distance[m.head(h)] / static_cast<double>(spokes.size());
  }
  for (const Ramification& r : cover.ramification)
    for (int v : r.cover_vertices)
      if (v != vertex_) other = std::min(other, distance[v]);
  const auto disk_problem = [&](double size) {
    std::vector<char> inside(m.num_vertices());
    for (int v = 0; v < m.num_vertices(); ++v) inside[v] = distance[v] <= size;
    region_ = region_patch(cover, base, without_ears(m, faces_within(m, inside)));
    std::string problem = region_shape_problem(region_.mesh, 1, 1);
    if (problem.empty()) problem = boundary_face_problem(region_.mesh);
    if (problem.empty() && (region_.local[vertex_] < 0 || region_.mesh.is_boundary_vertex(region_.local[vertex_])))
      problem = "it does not surround the point";
    if (problem.empty() && other <= size) problem = "it reaches another singular point";
    return problem;
  };
  double size = std::max(std::min(kDefaultInflationSizeShare * other, kMaxAutomaticRegionSize * radius_),
                         kMinAutomaticRings * edges);
  size = std::max(size, star);
  for (int tries = 0; !disk_problem(size).empty(); ++tries) {
    if (size <= star || tries == kMaxTries)
      throw CoverError("no neighbourhood of cover vertex " + std::to_string(vertex_) + " is a disk: it cannot be inflated");
    size = std::max(kShrink * size, star);
  }
  auto_size_ = size / radius_;
  const auto area_of_region = [&] {
    region_area_ = 0;
    for (int f = 0; f < region_.mesh.num_faces(); ++f) region_area_ += face_area(region_.mesh, f);
  };
  area_of_region();
  params_ = user_;
  params_.size = auto_size_;
  if (user_.size) {
    check_positive(*user_.size, "the inflation size");
    const std::string problem = disk_problem(*user_.size * radius_);
    if (!problem.empty()) {
      const std::string advice = *user_.size * radius_ < star
                                     ? "a size of at least " + short_number(star / radius_) + " radii"
                                     : "a smaller size (the automatic one is " + short_number(auto_size_) + " radii)";
      throw CoverError("the neighbourhood of size " + short_number(*user_.size) + " radii round cover vertex " +
                       std::to_string(vertex_) + " is not a disk round it (" + problem + "): choose " + advice);
    }
    params_.size = *user_.size;
    area_of_region();
  }
  params_.transition = user_.transition.value_or(*params_.size);
  check_non_negative(*params_.transition, "the transition width");
}

void RamificationInflation::resolve_target() {
  const double radius = user_.radius.value_or(std::sqrt(region_area_ / (2 * std::numbers::pi)) / radius_);
  check_positive(radius, "the hemisphere radius");
  std::vector<Vec3> rest_of_region(region_.vertex.size());
  for (size_t i = 0; i < region_.vertex.size(); ++i) rest_of_region[i] = rest_[region_.vertex[i]];
  std::vector<int> all(region_.mesh.num_faces());
  for (int f = 0; f < region_.mesh.num_faces(); ++f) all[f] = f;
  Vec3 axis = vector_area(region_.mesh, all, rest_of_region);
  if (!(axis.norm() > 1e-12 * radius_ * radius_)) axis = base_normal_;
  if (user_.axis) axis = checked_direction(*user_.axis, "the hemisphere axis");
  axis.normalize();
  const Vec3 centre = user_.centre ? checked_point(*user_.centre, "the hemisphere centre")
                                   : Vec3(rest_[vertex_] + kHemisphereLift * radius * radius_ * axis);
  if (!std::isfinite(user_.spin_deg)) throw CoverError("the hemisphere spin is not a finite number of degrees");
  const Vec3 towards = rest_[region_.vertex[chart_->boundary()[0]]] - rest_[vertex_];
  // Nothing above throws past this point: the new target replaces the old one whole.
  frame_ = surface_frame(centre, axis, towards, user_.spin_deg);
  hemisphere_radius_ = radius * radius_;
  params_.radius = radius;
  params_.axis = {axis.x(), axis.y(), axis.z()};
  params_.centre = {centre.x(), centre.y(), centre.z()};
  params_.spin_deg = user_.spin_deg;
}

std::vector<Vec3> RamificationInflation::place() const {
  std::vector<Vec3> target = rest_;
  const std::vector<Eigen::Vector2d>& uv = chart_->uv();
  for (size_t i = 0; i < region_.vertex.size(); ++i) target[region_.vertex[i]] = hemisphere_point(frame_, hemisphere_radius_, uv[i]);
  return target;
}

InflationParams RamificationInflation::resolved() const {
  InflationParams p;
  p.kind = InflationKind::ramification;
  p.ramification = params_;
  return p;
}

bool RamificationInflation::retarget(const InflationParams& p) {
  const RamificationInflationParams& q = p.ramification;
  if (p.kind != InflationKind::ramification || q.vertex != vertex_) return false;
  const double size = q.size.value_or(auto_size_);
  if (size != *params_.size || q.transition.value_or(size) != *params_.transition) return false;
  replace_user_params(user_, q);
  return true;
}

}  // namespace bcs
