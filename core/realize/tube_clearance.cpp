#include "core/realize/tube_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/realize/tube_path.h"

namespace bcs {

namespace {

constexpr long long kCellBits = 21, kCellOffset = 1LL << 20;

long long cell_key(long long x, long long y, long long z) {
  return ((x + kCellOffset) << (2 * kCellBits)) | ((y + kCellOffset) << kCellBits) | (z + kCellOffset);
}

double smoothstep(double t) { return t * t * (3 - 2 * t); }

bool boxes_apart(const SampledTube& a, const SampledTube& b, double grow) {
  for (int x = 0; x < 3; ++x)
    if (a.lo[x] - grow > b.hi[x] || b.lo[x] - grow > a.hi[x]) return true;
  return false;
}

}  // namespace

TubeClearance::TubeClearance(int N, const Vec3& centre, const std::vector<Vec3>& layer_points, double spacing,
                             std::vector<double> station_radius, std::vector<RestEnds> rest)
    : N_(N), centre_(centre), spacing_(spacing), station_radius_(std::move(station_radius)), rest_(std::move(rest)) {
  // Cells about as wide as the widest opening: a query for one tube looks at a few cells.
  cell_ = 0;
  for (const RestEnds& e : rest_) cell_ = std::max(cell_, e.start_radius);
  if (!(cell_ > 0)) cell_ = 1;
  std::vector<std::pair<long long, int>> keyed;
  for (size_t v = 0; v < layer_points.size(); ++v) {
    const Vec3 q = layer_points[v] / cell_;
    keyed.push_back({cell_key(std::llround(std::floor(q.x())), std::llround(std::floor(q.y())), std::llround(std::floor(q.z()))),
                     static_cast<int>(v)});
  }
  std::sort(keyed.begin(), keyed.end());
  for (const auto& [key, v] : keyed) {
    cell_key_.push_back(key);
    points_.push_back(layer_points[v]);
  }
  if (points_.empty()) return;
  std::vector<std::array<long long, 3>> cells(points_.size());
  std::array<long long, 3> hi{};
  for (size_t v = 0; v < points_.size(); ++v) {
    const Vec3 q = points_[v] / cell_;
    for (int a = 0; a < 3; ++a) cells[v][a] = std::llround(std::floor(q[a]));
    for (int a = 0; a < 3; ++a) {
      grid_lo_[a] = v == 0 ? cells[v][a] : std::min(grid_lo_[a], cells[v][a]);
      hi[a] = v == 0 ? cells[v][a] : std::max(hi[a], cells[v][a]);
    }
  }
  for (int a = 0; a < 3; ++a) grid_n_[a] = hi[a] - grid_lo_[a] + 1;
  constexpr long long kMostCells = 1 << 22;  // 16 MB of starts at most; beyond, search the keys
  if (grid_n_[0] > kMostCells || grid_n_[1] > kMostCells || grid_n_[2] > kMostCells ||
      grid_n_[0] * grid_n_[1] * grid_n_[2] > kMostCells) {
    grid_n_ = {0, 0, 0};
    return;
  }
  cell_start_.assign(grid_n_[0] * grid_n_[1] * grid_n_[2] + 1, 0);
  for (const auto& c : cells) ++cell_start_[((c[0] - grid_lo_[0]) * grid_n_[1] + (c[1] - grid_lo_[1])) * grid_n_[2] + (c[2] - grid_lo_[2]) + 1];
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
}

std::pair<int, int> TubeClearance::column(long long x, long long y, long long z_lo, long long z_hi) const {
  if (cell_start_.empty()) {
    const auto first = std::lower_bound(cell_key_.begin(), cell_key_.end(), cell_key(x, y, z_lo));
    const auto last = std::upper_bound(first, cell_key_.end(), cell_key(x, y, z_hi));
    return {static_cast<int>(first - cell_key_.begin()), static_cast<int>(last - cell_key_.begin())};
  }
  // Cells outside the box hold no point: the clipped column holds the same points, in the same order.
  x -= grid_lo_[0], y -= grid_lo_[1];
  z_lo = std::max(z_lo - grid_lo_[2], 0LL), z_hi = std::min(z_hi - grid_lo_[2], grid_n_[2] - 1);
  if (x < 0 || x >= grid_n_[0] || y < 0 || y >= grid_n_[1] || z_lo > z_hi) return {0, 0};
  const long long base = (x * grid_n_[1] + y) * grid_n_[2];
  return {cell_start_[base + z_lo], cell_start_[base + z_hi + 1]};
}

double TubeClearance::station_radius(const TubeLayout& layout, int component) const {
  return station_radius_[component] * layout.stations[component].scale;
}

Vec3 TubeClearance::station_centre(const TubeLayout& layout, int component) const {
  const auto& t = layout.stations[component].translate;
  return Vec3(t[0], t[1], t[2]);
}

TubeEnds TubeClearance::ends(const TubeLayout& layout, int tube) const {
  const RestEnds& r = rest_[tube];
  const LayerTransform& layer = layout.layers[tube % N_];
  const LayerTransform& station = layout.stations[tube / N_];
  TubeEnds e;
  e.start = apply_layer_transform(layer, centre_, r.start);
  e.start_direction = layer_rotation(layer) * r.start_direction;
  e.start_radius = layer.scale * r.start_radius;
  e.end = apply_layer_transform(station, Vec3::Zero(), r.end);
  e.end_direction = layer_rotation(station) * r.end_direction;
  e.end_radius = station.scale * r.end_radius;
  return e;
}

SampledTube TubeClearance::sample(const TubeLayout& layout, int tube, const std::vector<Vec3>& control) const {
  const TubeEnds e = ends(layout, tube);
  SampledTube t;
  t.component = tube / N_;
  t.layer = tube % N_;
  t.start = e.start;
  t.end = e.end;
  // Samples closer than a third of the thinner end along the control polygon (a bound on the curve's length).
  double polygon = 0;
  for (size_t j = 1; j < control.size(); ++j) polygon += (control[j] - control[j - 1]).norm();
  const double thin = std::max(std::min(e.start_radius, e.end_radius), 1e-9);
  const int n = std::clamp(static_cast<int>(std::ceil(3 * polygon / thin)), 24, 96);
  t.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  t.hi = -t.lo;
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    t.point.push_back(bezier_point(control, s));
    t.radius.push_back(e.start_radius + (e.end_radius - e.start_radius) * smoothstep(s));
    t.lo = t.lo.cwiseMin(t.point.back() - Vec3::Constant(t.radius.back()));
    t.hi = t.hi.cwiseMax(t.point.back() + Vec3::Constant(t.radius.back()));
  }
  const double spacing = spacing_ * layout.layers[t.layer].scale;
  t.start_zone = 2 * e.start_radius + 2 * spacing;
  t.start_direction = e.start_direction;
  t.start_radius = e.start_radius;
  t.spacing = spacing;
  const double rho = station_radius(layout, t.component);
  t.end_zone = std::max(0.0, rho - (e.end - station_centre(layout, t.component)).norm()) + 2 * e.end_radius;
  return t;
}

double TubeClearance::layer_distance(const TubeLayout& layout, int layer, const Vec3& p, double reach, Vec3* away) const {
  return layer_distance(layout.layers[layer], layer_rotation(layout.layers[layer]), p, reach, away);
}

double TubeClearance::layer_distance(const LayerTransform& T, const Eigen::Matrix3d& R, const Vec3& p, double reach,
                                     Vec3* away) const {
  const Vec3 b = centre_ + R.transpose() * (p - centre_ - Vec3(T.translate[0], T.translate[1], T.translate[2])) / T.scale;
  const double reach_b = reach / T.scale + spacing_;
  const Vec3 lo = (b - Vec3::Constant(reach_b)) / cell_, hi = (b + Vec3::Constant(reach_b)) / cell_;
  double best = reach_b * reach_b;
  int nearest = -1;
  for (long long x = std::llround(std::floor(lo.x())); x <= std::llround(std::floor(hi.x())); ++x)
    for (long long y = std::llround(std::floor(lo.y())); y <= std::llround(std::floor(hi.y())); ++y) {
      const auto [first, last] = column(x, y, std::llround(std::floor(lo.z())), std::llround(std::floor(hi.z())));
      for (int v = first; v < last; ++v) {
        const double d2 = (points_[v] - b).squaredNorm();
        if (d2 < best) best = d2, nearest = v;
      }
    }
  if (nearest < 0) return std::numeric_limits<double>::infinity();
  const Vec3 d = b - points_[nearest];
  if (away) *away = d.norm() > 0 ? Vec3(R * d.normalized()) : Vec3(R * Vec3::UnitZ());
  return T.scale * (d.norm() - spacing_);
}

double TubeClearance::violation(const TubeLayout& layout, const SampledTube& t, const std::vector<SampledTube>& others,
                                double margin, std::vector<Vec3>* gradient) const {
  const int n = static_cast<int>(t.point.size());
  if (gradient) gradient->assign(n, Vec3::Zero());
  double sum = 0;
  // A shortfall `a` at sample k, growing the distance along unit `u` clears it.
  auto hinge = [&](int k, double a, const Vec3& u) {
    const double w = a / t.radius[k];
    sum += w * w;
    if (gradient) (*gradient)[k] -= (2 * w / t.radius[k]) * u;
  };
  const int stations = static_cast<int>(layout.stations.size());
  std::vector<Eigen::Matrix3d> rotation(N_);
  for (int l = 0; l < N_; ++l) rotation[l] = layer_rotation(layout.layers[l]);
  for (int k = 0; k < n; ++k) {
    const Vec3& p = t.point[k];
    const double r = t.radius[k], m = margin * r;
    const bool near_start = (p - t.start).norm() < t.start_zone, near_end = (p - t.end).norm() < t.end_zone;
    for (int i = 0; i < stations; ++i) {
      if (i == t.component && near_end) continue;
      const Vec3 d = p - station_centre(layout, i);
      const double q = station_radius(layout, i) + r + m, dn = d.norm();
      if (dn < q) hinge(k, q - dn, dn > 0 ? Vec3(d / dn) : Vec3::UnitZ());
    }
    for (int l = 0; l < N_; ++l) {
      // Near its opening, a tube must rise above the opening's plane and draw away from its
      // layer as it rises (by half its height h: a straight tube is sqrt(h^2 + r0^2) from the rim).
      double q = r + m;
      if (l == t.layer && near_start) {
        const double h = (p - t.start).dot(t.start_direction);
        if (h < 0) hinge(k, -h, t.start_direction);
        q = std::min(q, 0.5 * std::max(h, 0.0));
      }
      Vec3 away;
      const double d = layer_distance(layout.layers[l], rotation[l], p, q, &away);
      if (d < q) hinge(k, q - d, away);
    }
    for (const SampledTube& o : others) {
      if (boxes_apart(t, o, m)) continue;
      for (size_t j = 0; j < o.point.size(); ++j) {
        const Vec3 d = p - o.point[j];
        const double q = r + o.radius[j] + m;
        if (d.squaredNorm() >= q * q) continue;
        if (o.component == t.component && near_end && (o.point[j] - o.end).norm() < o.end_zone) continue;
        if (o.layer == t.layer && near_start && (o.point[j] - o.start).norm() < o.start_zone) continue;
        const double dn = d.norm();
        hinge(k, q - dn, dn > 0 ? Vec3(d / dn) : Vec3::UnitZ());
      }
    }
  }
  // Itself: samples more than half a turn round the tube apart along it must stay apart.
  std::vector<double> along(n, 0.0);
  for (int k = 1; k < n; ++k) along[k] = along[k - 1] + (t.point[k] - t.point[k - 1]).norm();
  for (int k = 0; k < n; ++k)
    for (int j = k + 1; j < n; ++j) {
      const double q = (1 + margin) * (t.radius[k] + t.radius[j]);
      if (along[j] - along[k] < std::numbers::pi * std::max(t.radius[k], t.radius[j])) continue;
      const Vec3 d = t.point[k] - t.point[j];
      const double dn = d.norm();
      if (dn >= q) continue;
      const Vec3 u = dn > 0 ? Vec3(d / dn) : Vec3::UnitZ();
      hinge(k, 0.5 * (q - dn), u);
      hinge(j, 0.5 * (q - dn), -u);
    }
  // Bends: the second difference across the path, |a| ~ step^2 / (radius of curvature).
  for (int k = 1; k + 1 < n; ++k) {
    const Vec3 chord = t.point[k + 1] - t.point[k - 1];
    if (chord.norm() == 0) continue;
    const Vec3 tangent = chord.normalized(), a = t.point[k + 1] - 2 * t.point[k] + t.point[k - 1];
    const Vec3 across = a - a.dot(tangent) * tangent;
    const double step = 0.5 * chord.norm(), limit = step * step / ((margin > 0 ? kBendRadii : kTouchBendRadii) * t.radius[k]);
    const double excess = across.norm() - limit;
    if (excess <= 0) continue;
    const double w = excess / t.radius[k];
    sum += w * w;
    if (gradient) {
      const Vec3 g = (2 * w / t.radius[k]) * across.normalized();
      (*gradient)[k + 1] += g;
      (*gradient)[k - 1] += g;
      (*gradient)[k] -= 2 * g;
    }
  }
  return sum;
}

}  // namespace bcs
