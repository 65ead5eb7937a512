#include "core/animate/inflation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/animate/handle_inflation.h"
#include "core/animate/ramification_inflation.h"
#include "core/common/error.h"
#include "core/common/number_text.h"
#include "core/common/stopwatch.h"
#include "core/realize/cotan_laplacian.h"
#include "core/realize/layer_placement.h"

namespace bcs {

Inflation::Inflation(std::vector<Vec3> rest, const SurfaceMesh& cover_mesh, const SurfaceMesh& base)
    : rest_(std::move(rest)), radius_(bounds_of(base.positions()).radius) {
  if (static_cast<int>(rest_.size()) != cover_mesh.num_vertices())
    throw InternalError("Inflation: " + std::to_string(rest_.size()) + " rest positions for " +
                        std::to_string(cover_mesh.num_vertices()) + " cover vertices");
}

void Inflation::set_morph(const BranchedCover& cover, const SurfaceMesh& base, SteppedChart& chart,
                          std::vector<MorphPart> part, Factorise when) {
  stepped_chart_ = &chart;
  face_part_ = bcs::face_parts(cover.mesh.triangles(), part);
  morph_.emplace(cover_cotan_laplacian(cover, base), std::move(part), when);
}

bool Inflation::prepare(double budget_ms) {
  if (ready()) return true;
  const auto start = std::chrono::steady_clock::now();
  if (!stepped_chart_->prepare(budget_ms)) return false;
  if (!morph_->prepare(std::max(budget_ms - ms_since(start), 0.0))) return false;
  pose();
  return true;
}

double Inflation::prepare_progress() const {
  if (ready()) return 1;
  return 0.5 * stepped_chart_->prepare_progress() + 0.5 * morph_->prepare_progress();
}

std::vector<Vec3> Inflation::positions(double t) const {
  std::vector<Vec3> out;
  positions(t, out);
  return out;
}

void Inflation::pose() {
  target_ = place();
  morph_->set_poses(rest_, target_);
}

void Inflation::set_rest(std::vector<Vec3> rest) {
  if (rest.size() != rest_.size())
    throw InternalError("Inflation::set_rest: " + std::to_string(rest.size()) + " positions for " + std::to_string(rest_.size()) + " vertices");
  rest_ = std::move(rest);
  resolve_target();
  if (charted_and_factorised()) pose();
}

std::unique_ptr<Inflation> make_inflation(const BranchedCover& cover, const SurfaceMesh& base, std::vector<Vec3> rest,
                                          const InflationParams& params, const std::vector<std::vector<int>>& handle_loops,
                                          Factorise when) {
  switch (params.kind) {
    case InflationKind::ramification:
      return std::make_unique<RamificationInflation>(cover, base, std::move(rest), params.ramification, when);
    case InflationKind::handle:
      return std::make_unique<HandleInflation>(cover, base, std::move(rest), handle_loops, params.handle, when);
    case InflationKind::none:
      break;
  }
  throw CoverError("no inflation is chosen: pick a ramification point or a handle loop");
}

void check_positive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value))
    throw CoverError(std::string(what) + " " + short_number(value) + " is not a finite number > 0");
}

void check_non_negative(double value, const char* what) {
  if (!(value >= 0) || !std::isfinite(value))
    throw CoverError(std::string(what) + " " + short_number(value) + " is not a finite number >= 0");
}

Vec3 checked_point(const std::array<double, 3>& p, const char* what) {
  const Vec3 x(p[0], p[1], p[2]);
  if (!x.allFinite()) throw CoverError(std::string(what) + " has a coordinate that is not a finite number");
  return x;
}

Vec3 checked_direction(const std::array<double, 3>& d, const char* what) {
  const Vec3 x = checked_point(d, what);
  if (!(x.norm() > 0)) throw CoverError(std::string(what) + " is the zero vector: give a direction");
  return x;
}

Vec3 vector_area(const SurfaceMesh& mesh, const std::vector<int>& faces, const std::vector<Vec3>& positions) {
  Vec3 sum = Vec3::Zero();
  for (int f : faces) {
    const auto& t = mesh.triangle(f);
    sum += 0.5 * (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);
  }
  return sum;
}

}  // namespace bcs
