#include "core/realize/tube_layout.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "core/realize/layer_placement.h"

namespace bcs {

namespace {

constexpr double kPi = std::numbers::pi;

// The mean outward direction of the openings (the first one's when they cancel out).
Vec3 facing_direction(const std::vector<TubeEnds>& openings) {
  Vec3 m = Vec3::Zero();
  for (const TubeEnds& o : openings) m += o.start_direction;
  if (m.norm() < 0.3 * openings.size() && !openings.empty()) m = openings[0].start_direction;
  return m.norm() > 0 ? m.normalized() : Vec3::UnitX();
}

// The direction, across `m`, along which the openings spread most (z, or y, when they do not).
Vec3 spread_direction(const std::vector<TubeEnds>& openings, const Vec3& m) {
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  Vec3 mean = Vec3::Zero();
  for (const TubeEnds& o : openings) mean += o.start;
  if (!openings.empty()) mean /= static_cast<double>(openings.size());
  for (const TubeEnds& o : openings) {
    const Vec3 q = (o.start - mean) - (o.start - mean).dot(m) * m;
    cov += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Vec3 e = eig.eigenvectors().col(2);
  if (eig.eigenvalues()(2) < 1e-12) e = std::abs(m.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitY();
  e -= e.dot(m) * m;
  return e.normalized();
}

// Station heights pushed apart (symmetrically, keeping their order) until neighbours clear.
void separate_heights(std::vector<double>& z, const std::vector<double>& radius, double gap) {
  std::vector<int> order(z.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return z[a] < z[b]; });
  for (int pass = 0; pass < 100; ++pass) {
    bool moved = false;
    for (size_t i = 0; i + 1 < order.size(); ++i) {
      const int a = order[i], b = order[i + 1];
      const double deficit = radius[a] + radius[b] + gap - (z[b] - z[a]);
      if (deficit > 1e-12) {
        z[a] -= 0.5 * deficit;
        z[b] += 0.5 * deficit;
        moved = true;
      }
    }
    if (!moved) break;
  }
}

// Via points for a tube whose opening faces away from its station: round the layer's
// bounding sphere (centre c, radius rho) on an arc from the opening's normal n towards the
// station's direction t, every 40 degrees or less.
std::vector<Vec3> around_layer(const Vec3& c, double rho, const Vec3& n, const Vec3& t) {
  const double angle = std::acos(std::clamp(n.dot(t), -1.0, 1.0));
  if (angle < kPi / 3) return {};
  Vec3 axis = n.cross(t);
  if (axis.norm() < 1e-6) axis = n.cross(std::abs(n.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitY());
  axis.normalize();
  const int steps = static_cast<int>(std::ceil(angle / (kPi * 40 / 180)));
  std::vector<Vec3> out;
  for (int j = 1; j < steps; ++j)
    out.push_back(c + 1.6 * rho * (Eigen::AngleAxisd(angle * j / steps, axis) * n));
  return out;
}

}  // namespace

std::vector<Vec3> tube_control_points(const TubeEnds& ends, const TubePath& path) {
  const double span = (ends.end - ends.start).norm();
  const double leave = path.leave > 0 ? path.leave : span / 3, arrive = path.arrive > 0 ? path.arrive : span / 3;
  std::vector<Vec3> control = {ends.start, ends.start + leave * ends.start_direction};
  control.insert(control.end(), path.via.begin(), path.via.end());
  control.push_back(ends.end - arrive * ends.end_direction);
  control.push_back(ends.end);
  return control;
}

TubeLayout default_tube_layout(const LayoutInput& in) {
  const int N = in.N, n = static_cast<int>(in.openings.size());
  const Bounds b = bounds_of(in.base_points);
  TubeLayout out;
  out.layers.assign(N, LayerTransform{});
  out.tubes.assign(static_cast<size_t>(n) * N, TubePath{});
  if (N == 1) return out;
  const Vec3 m = facing_direction(in.openings), e = spread_direction(in.openings, m);
  Eigen::Matrix3d from, to;
  from << m, e, m.cross(e);
  to << -Vec3::UnitX(), Vec3::UnitZ(), Vec3::UnitY();
  const Eigen::Matrix3d R0 = to * from.transpose();  // openings face -x, spread along z
  double inner = 0, half_width = 0;
  for (const Vec3& p : in.base_points) {
    const Vec3 q = R0 * (p - b.centre);
    inner = std::max(inner, -q.x());
    half_width = std::max(half_width, std::abs(q.y()));
  }
  std::vector<double> radius(n), height(n);
  double largest = 0;
  for (int i = 0; i < n; ++i) {
    radius[i] = 0.8 * in.openings[i].start_radius / std::sin(in.hole_half_angle);
    height[i] = (R0 * (in.openings[i].start - b.centre)).z();
    largest = std::max(largest, radius[i]);
  }
  double ring = inner + largest + std::max(2 * largest, 0.6 * b.radius);
  if (N >= 3) ring = std::max(ring, (half_width + 0.25 * b.radius) / std::sin(kPi / N));
  for (int l = 0; l < N; ++l) {
    const double a = 2 * kPi * l / N;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix() * R0;
    out.layers[l] = layer_transform_of(R, ring * Vec3(std::cos(a), std::sin(a), 0));
  }
  separate_heights(height, radius, 0.25 * largest);
  out.stations.resize(n);
  for (int i = 0; i < n; ++i) out.stations[i] = layer_transform_of(Eigen::Matrix3d::Identity(), b.centre + height[i] * Vec3::UnitZ(), radius[i]);
  for (int l = 0; l < N; ++l) {
    const Eigen::Matrix3d R = layer_rotation(out.layers[l]);
    const Vec3 c = b.centre + Vec3(out.layers[l].translate[0], out.layers[l].translate[1], out.layers[l].translate[2]);
    const double a = 2 * kPi * l / N;
    for (int i = 0; i < n; ++i) {
      const Vec3 hole = b.centre + height[i] * Vec3::UnitZ() + radius[i] * Vec3(std::cos(a), std::sin(a), 0);
      out.tubes[i * N + l].via = around_layer(c, b.radius, R * in.openings[i].start_direction, (hole - c).normalized());
    }
  }
  return out;
}

}  // namespace bcs
