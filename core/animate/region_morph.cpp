#include "core/animate/region_morph.h"

#include <string>

#include "core/common/error.h"
#include "core/common/number_text.h"

namespace bcs {

namespace {

std::vector<char> held_vertices(const std::vector<MorphPart>& part) {
  std::vector<char> held(part.size());
  for (size_t v = 0; v < part.size(); ++v) held[v] = part[v] != MorphPart::transition;
  return held;
}

}  // namespace

RegionMorph::RegionMorph(const Eigen::SparseMatrix<double>& K, std::vector<MorphPart> part, Factorise when)
    : part_(std::move(part)) {
  if (static_cast<Eigen::Index>(part_.size()) != K.rows())
    throw InternalError("RegionMorph: " + std::to_string(part_.size()) + " parts for " + std::to_string(K.rows()) + " vertices");
  solver_.emplace(K, held_vertices(part_), when);
}

void RegionMorph::set_poses(std::vector<Vec3> rest, const std::vector<Vec3>& target) {
  if (!factorised()) throw InternalError("RegionMorph::set_poses before prepare() finished");
  if (rest.size() != part_.size() || target.size() != part_.size())
    throw InternalError("RegionMorph::set_poses: " + std::to_string(rest.size()) + " rest and " +
                        std::to_string(target.size()) + " target positions for " + std::to_string(part_.size()) + " vertices");
  std::vector<Vec3> held(part_.size(), Vec3::Zero());
  for (size_t v = 0; v < part_.size(); ++v)
    if (part_[v] == MorphPart::region) held[v] = target[v] - rest[v];
  displacement_ = solver_->solve(held);
  // Held rows come back as given; fixed ones are exactly zero.
  rest_ = std::move(rest);
}

void RegionMorph::positions(double t, std::vector<Vec3>& out) const {
  check_morph_time(t);
  if (!posed()) throw InternalError("RegionMorph::positions before set_poses");
  out.resize(rest_.size());
  for (size_t v = 0; v < rest_.size(); ++v) out[v] = rest_[v] + t * displacement_[v];
}

std::vector<MorphPart> face_parts(const std::vector<std::array<int, 3>>& triangles, const std::vector<MorphPart>& vertex_part) {
  std::vector<MorphPart> out(triangles.size());
  for (size_t f = 0; f < triangles.size(); ++f) {
    const auto& t = triangles[f];
    const MorphPart a = vertex_part[t[0]], b = vertex_part[t[1]], c = vertex_part[t[2]];
    out[f] = a == b && b == c && a != MorphPart::transition ? a : MorphPart::transition;
  }
  return out;
}

void check_morph_time(double t) {
  if (!(t >= 0 && t <= 1)) throw CoverError("the animation time t = " + short_number(t) + " is not between 0 and 1");
}

}  // namespace bcs
