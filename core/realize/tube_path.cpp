#include "core/realize/tube_path.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/common/error.h"

namespace bcs {

namespace {

// On the call's stack for the usual few control points (the router samples curves by the
// thousand; a copy on the heap per point was a large share of it).
Vec3 casteljau(const std::vector<Vec3>& control, double t) {
  constexpr size_t kSmall = 16;
  if (control.empty()) return Vec3::Zero();
  std::array<Vec3, kSmall> small;
  small[0] = control[0];  // (g++ 12 cannot see the copy below fills what is read)
  std::vector<Vec3> large;
  Vec3* p = small.data();
  if (control.size() <= kSmall) std::copy(control.begin(), control.end(), p);
  else large = control, p = large.data();
  for (size_t n = control.size(); n > 1; --n)
    for (size_t i = 0; i + 1 < n; ++i) p[i] = (1 - t) * p[i] + t * p[i + 1];
  return p[0];
}

// Unit tangent at t from the derivative's control points; a chord where it vanishes.
Vec3 bezier_tangent(const std::vector<Vec3>& control, double t) {
  if (control.size() >= 2) {
    std::vector<Vec3> d(control.size() - 1);
    for (size_t i = 0; i + 1 < control.size(); ++i) d[i] = control[i + 1] - control[i];
    const Vec3 v = casteljau(d, t);
    if (v.norm() > 1e-12) return v.normalized();
    const Vec3 chord = bezier_point(control, std::min(1.0, t + 1e-3)) - bezier_point(control, std::max(0.0, t - 1e-3));
    if (chord.norm() > 0) return chord.normalized();
  }
  return Vec3::UnitZ();
}

Vec3 any_perpendicular(const Vec3& t) {
  const Vec3 a = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return (a - a.dot(t) * t).normalized();
}

// Points evenly spaced by arc length along a polyline (ends kept).
std::vector<Vec3> resample(const std::vector<Vec3>& p, int n) {
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  std::vector<Vec3> out;
  size_t j = 0;
  for (int k = 0; k < n; ++k) {
    const double target = n == 1 ? 0 : s.back() * k / (n - 1);
    while (j + 2 < p.size() && s[j + 1] < target) ++j;
    const double span = s[j + 1] - s[j], a = span > 0 ? std::clamp((target - s[j]) / span, 0.0, 1.0) : 0.0;
    out.push_back((1 - a) * p[j] + a * p[j + 1]);
  }
  return out;
}

}  // namespace

Vec3 bezier_point(const std::vector<Vec3>& control, double t) {
  if (control.empty()) throw InternalError("a Bezier curve needs control points");
  return casteljau(control, t);
}

FramedCurve framed_bezier(const std::vector<Vec3>& control, int samples, const Vec3& first_normal) {
  samples = std::max(samples, 1);
  const int dense = 16 * samples;
  std::vector<double> t(dense + 1), len(dense + 1, 0.0);
  Vec3 prev = bezier_point(control, 0);
  for (int i = 0; i <= dense; ++i) {
    t[i] = static_cast<double>(i) / dense;
    const Vec3 p = bezier_point(control, t[i]);
    if (i > 0) len[i] = len[i - 1] + (p - prev).norm();
    prev = p;
  }
  FramedCurve c;
  size_t j = 0;
  for (int k = 0; k <= samples; ++k) {
    const double target = len.back() * k / samples;
    while (j + 2 < len.size() && len[j + 1] < target) ++j;
    const double span = len[j + 1] - len[j], a = span > 0 ? std::clamp((target - len[j]) / span, 0.0, 1.0) : 0.0;
    const double tk = (1 - a) * t[j] + a * t[j + 1];
    c.point.push_back(bezier_point(control, tk));
    c.tangent.push_back(bezier_tangent(control, tk));
    c.length.push_back(target);
  }
  Vec3 r = first_normal - first_normal.dot(c.tangent[0]) * c.tangent[0];
  r = r.norm() > 1e-9 ? r.normalized() : any_perpendicular(c.tangent[0]);
  for (int k = 0; k <= samples; ++k) {
    if (k > 0) {
      // Double reflection: across the bisector plane of the step, then of the tangents.
      const Vec3 v1 = c.point[k] - c.point[k - 1];
      const double c1 = v1.squaredNorm();
      Vec3 rl = r, tl = c.tangent[k - 1];
      if (c1 > 1e-24) {
        rl = r - (2 / c1) * v1.dot(r) * v1;
        tl = tl - (2 / c1) * v1.dot(tl) * v1;
      }
      const Vec3 v2 = c.tangent[k] - tl;
      const double c2 = v2.squaredNorm();
      r = c2 > 1e-24 ? Vec3(rl - (2 / c2) * v2.dot(rl) * v2) : rl;
      r = r - r.dot(c.tangent[k]) * c.tangent[k];
      r = r.norm() > 1e-9 ? r.normalized() : any_perpendicular(c.tangent[k]);
    }
    c.normal.push_back(r);
    c.binormal.push_back(c.tangent[k].cross(r));
  }
  return c;
}

std::vector<Vec3> filter_stroke(const std::vector<Vec3>& stroke, int max_points) {
  std::vector<Vec3> p;
  for (const Vec3& q : stroke)
    if (q.allFinite() && (p.empty() || (q - p.back()).norm() > 1e-9)) p.push_back(q);
  if (p.size() < 2 || max_points < 1) return {};
  p = resample(p, std::max<int>(16, static_cast<int>(p.size())));
  for (int pass = 0; pass < 4; ++pass) {
    std::vector<Vec3> q = p;
    for (size_t i = 1; i + 1 < p.size(); ++i) q[i] = 0.25 * (p[i - 1] + 2 * p[i] + p[i + 1]);
    p = std::move(q);
  }
  return resample(p, max_points);
}

std::vector<Vec3> unproject_stroke(const std::vector<std::array<double, 2>>& screen, double width, double height,
                                   const Eigen::Matrix4d& inverse_view_projection, const Vec3& through) {
  auto ray = [&](double nx, double ny, Vec3& origin, Vec3& direction) {
    const Eigen::Vector4d a = inverse_view_projection * Eigen::Vector4d(nx, ny, -1, 1);
    const Eigen::Vector4d b = inverse_view_projection * Eigen::Vector4d(nx, ny, 1, 1);
    origin = a.head<3>() / a.w();
    direction = b.head<3>() / b.w() - origin;
  };
  Vec3 o, view;
  ray(0, 0, o, view);
  std::vector<Vec3> out;
  for (const auto& s : screen) {
    Vec3 d;
    ray(2 * s[0] / width - 1, 1 - 2 * s[1] / height, o, d);
    const double denom = d.dot(view);
    if (std::abs(denom) < 1e-12) continue;
    out.push_back(o + ((through - o).dot(view) / denom) * d);
  }
  return out;
}

}  // namespace bcs
