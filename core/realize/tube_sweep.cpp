#include "core/realize/tube_sweep.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "core/common/error.h"
#include <string>
#include "core/realize/tube_path.h"

namespace bcs {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kPathSamples = 128;
constexpr double kBlend = 0.3;  // share of the tube over which a rim's own shape fades out
constexpr double kRawBlend = 0.08;  // ... and over which its polygon gives way to its Fourier series

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

struct Rim {
  std::vector<double> theta;   // increasing, from the chart
  std::vector<Vec3> point;     // current positions
};

Rim rim_of(const TubeGeometry& g, int layer, const std::vector<int>& loop, const std::vector<Vec3>& positions) {
  Rim r;
  for (int v : loop) {
    r.theta.push_back(g.chart.theta[v]);
    r.point.push_back(positions[g.lift[layer][v]]);
  }
  return r;
}

void centre_and_area(const Rim& r, Vec3& centre, Vec3& area, double& radius) {
  centre = Vec3::Zero();
  for (const Vec3& p : r.point) centre += p;
  centre /= static_cast<double>(r.point.size());
  area = Vec3::Zero();
  radius = 0;
  for (size_t i = 0; i < r.point.size(); ++i) {
    area += 0.5 * (r.point[i] - centre).cross(r.point[(i + 1) % r.point.size()] - centre);
    radius += (r.point[i] - centre).norm() / r.point.size();
  }
}

// Radius and phase of the circle r e^{i (theta + phi)} that best fits the rim in the frame
// (origin, u, v), weighting each vertex by its share of the turn.
std::pair<double, double> fit_circle(const Rim& r, const Vec3& origin, const Vec3& u, const Vec3& v) {
  std::complex<double> fit = 0, mirrored = 0;
  const size_t n = r.point.size();
  for (size_t i = 0; i < n; ++i) {
    const double next = i + 1 < n ? r.theta[i + 1] : r.theta[0] + kTwoPi;
    const double prev = i > 0 ? r.theta[i - 1] : r.theta[n - 1] - kTwoPi;
    const double w = 0.5 * (next - prev) / kTwoPi;
    const std::complex<double> c((r.point[i] - origin).dot(u), (r.point[i] - origin).dot(v));
    fit += w * c * std::polar(1.0, -r.theta[i]);
    mirrored += w * c * std::polar(1.0, r.theta[i]);
  }
  if (std::abs(mirrored) > std::abs(fit) + 1e-12)
    throw InternalError("tube: a rim turns the wrong way round its tube (the layer or station is mirrored)");
  return {std::abs(fit), std::arg(fit)};
}

// The rim's offset from the circle at angle theta, interpolated between its vertices (so a
// point at s -> 0 lands on the rim's own edges).
Vec3 offset_at(const Rim& r, const std::vector<Vec3>& offset, double theta) {
  const size_t n = r.theta.size();
  const size_t k = std::upper_bound(r.theta.begin(), r.theta.end(), theta) - r.theta.begin();
  const size_t i = k == 0 ? n - 1 : k - 1, j = k < n ? k : 0;
  const double a = k == 0 ? r.theta[i] - kTwoPi : r.theta[i], b = k < n ? r.theta[k] : r.theta[0] + kTwoPi;
  const double t = b > a ? std::clamp((theta - a) / (b - a), 0.0, 1.0) : 0.0;
  return (1 - t) * offset[i] + t * offset[j];
}

// A rim's offsets from its circle as a short Fourier series in theta (up to kHarmonics): the
// tube's interior follows the rim's shape without the zigzag of its edges.
constexpr int kHarmonics = 8;
// cos(j theta), sin(j theta) for j = 1 .. kHarmonics: worked out once per vertex for both
// rims' series (the sines and cosines were most of a sweep's time).
struct Harmonics {
  std::array<double, 2 * kHarmonics> cs;
  explicit Harmonics(double theta) {
    for (int j = 1; j <= kHarmonics; ++j) cs[2 * j - 2] = std::cos(j * theta), cs[2 * j - 1] = std::sin(j * theta);
  }
};
struct Offsets {
  std::array<Vec3, 2 * kHarmonics + 1> c;  // mean, then cos j, sin j
  Vec3 at(const Harmonics& h) const {
    Vec3 out = c[0];
    for (int j = 1; j <= kHarmonics; ++j) out += h.cs[2 * j - 2] * c[2 * j - 1] + h.cs[2 * j - 1] * c[2 * j];
    return out;
  }
};

Offsets fourier_offsets(const Rim& r, const std::vector<Vec3>& offset) {
  Offsets o;
  o.c.fill(Vec3::Zero());
  const size_t n = r.theta.size();
  for (size_t i = 0; i < n; ++i) {
    const double next = i + 1 < n ? r.theta[i + 1] : r.theta[0] + kTwoPi;
    const double prev = i > 0 ? r.theta[i - 1] : r.theta[n - 1] - kTwoPi;
    const double w = 0.5 * (next - prev) / kTwoPi;
    o.c[0] += w * offset[i];
    for (int j = 1; j <= kHarmonics; ++j) {
      o.c[2 * j - 1] += 2 * w * std::cos(j * r.theta[i]) * offset[i];
      o.c[2 * j] += 2 * w * std::sin(j * r.theta[i]) * offset[i];
    }
  }
  return o;
}

// Per path sample: the tube's radius, from r0 to r1, but nowhere more than 0.85 of the path's
// radius of curvature there (so the circles never cross where the path bends), changing by
// at most half the arc length along the path, and at least a fifth of the thinner end.
std::vector<double> radius_profile(const FramedCurve& c, double r0, double r1) {
  const int n = static_cast<int>(c.point.size());
  std::vector<double> bend(n, std::numeric_limits<double>::infinity()), out(n);
  for (int k = 1; k + 1 < n; ++k) {
    const double kappa = (c.tangent[k + 1] - c.tangent[k - 1]).norm() / std::max(c.length[k + 1] - c.length[k - 1], 1e-12);
    if (kappa > 0) bend[k] = 0.85 / kappa;
  }
  const double floor = 0.2 * std::min(r0, r1);
  for (int k = 0; k < n; ++k) {
    double r = r0 + (r1 - r0) * smoothstep(0, 1, static_cast<double>(k) / (n - 1));
    for (int j = 0; j < n; ++j) r = std::min(r, bend[j] + 0.5 * std::abs(c.length[k] - c.length[j]));
    out[k] = std::max(r, floor);
  }
  return out;
}

}  // namespace

TubeGeometry tube_geometry(const BranchedCover& cover, const SurfaceMesh& base, const TubeComponent& c,
                           const std::vector<double>& s, const std::vector<double>& theta) {
  TubeGeometry g;
  g.annulus = extract_faces(base, c.tube_faces);
  if (const std::string why = patch_shape_problem(g.annulus.mesh, 0, 2); !why.empty())
    throw CoverError("a tube's region is not an annulus (" + why + "): refine the mesh around the singularities");
  for (int v : g.annulus.vertex) {
    g.chart.s.push_back(s[v]);
    g.chart.theta.push_back(theta[v]);
  }
  for (std::vector<int> loop : boundary_vertex_loops(g.annulus.mesh)) {
    std::sort(loop.begin(), loop.end(), [&](int x, int y) { return g.chart.theta[x] < g.chart.theta[y]; });
    bool at_zero = true, at_one = true;
    for (int v : loop) at_zero = at_zero && g.chart.s[v] == 0, at_one = at_one && g.chart.s[v] == 1;
    if (at_zero == at_one) throw CoverError("a tube's rim is not at one end of its chart: the annulus was not charted");
    (at_zero ? g.chart.outer_loop : g.chart.inner_loop) = std::move(loop);
  }
  if (g.chart.outer_loop.empty() || g.chart.inner_loop.empty())
    throw CoverError("a tube's annulus has its two rims at the same end of its chart");
  const SurfaceMesh& a = g.annulus.mesh;
  g.lift.assign(cover.N, std::vector<int>(a.num_vertices(), -1));
  g.interior.assign(cover.N, {});
  for (int l = 0; l < cover.N; ++l) {
    for (int f = 0; f < a.num_faces(); ++f) {
      const auto& lifted = cover.mesh.triangle(cover.cover_face(l, g.annulus.face[f]));
      for (int k = 0; k < 3; ++k) g.lift[l][a.triangle(f)[k]] = lifted[k];
    }
    for (int v = 0; v < a.num_vertices(); ++v)
      if (!a.is_boundary_vertex(v)) g.interior[l].push_back(g.lift[l][v]);
  }
  return g;
}

TubeEnds tube_ends(const TubeGeometry& g, int layer, const std::vector<Vec3>& positions) {
  TubeEnds e;
  Vec3 area;
  centre_and_area(rim_of(g, layer, g.chart.outer_loop, positions), e.start, area, e.start_radius);
  e.start_direction = area.norm() > 0 ? area.normalized() : Vec3::UnitZ();
  centre_and_area(rim_of(g, layer, g.chart.inner_loop, positions), e.end, area, e.end_radius);
  e.end_direction = area.norm() > 0 ? area.normalized() : Vec3::UnitZ();
  return e;
}

void sweep_tube(const TubeGeometry& g, int layer, const std::vector<Vec3>& control, std::vector<Vec3>& positions) {
  const FramedCurve c = framed_bezier(control, kPathSamples, Vec3::UnitZ());
  const Rim outer = rim_of(g, layer, g.chart.outer_loop, positions), inner = rim_of(g, layer, g.chart.inner_loop, positions);
  // (Plain names, not structured bindings: clang 14 cannot capture those in the lambda.)
  const std::pair<double, double> start = fit_circle(outer, c.point.front(), c.normal.front(), c.binormal.front());
  const std::pair<double, double> end = fit_circle(inner, c.point.back(), c.normal.back(), c.binormal.back());
  const double phi0 = start.second, dphi = std::remainder(end.second - start.second, kTwoPi);
  const std::vector<double> radius = radius_profile(c, start.first, end.first);
  // The ideal tube at (s, theta): a point of the circle at arc length s.
  auto ideal = [&](double s, double theta) {
    const double q = std::clamp(s, 0.0, 1.0) * kPathSamples;
    const int i = std::min(static_cast<int>(q), kPathSamples - 1);
    const double a = q - i;
    const Vec3 p = (1 - a) * c.point[i] + a * c.point[i + 1];
    const Vec3 u = ((1 - a) * c.normal[i] + a * c.normal[i + 1]).normalized();
    const Vec3 t = ((1 - a) * c.tangent[i] + a * c.tangent[i + 1]).normalized();
    const Vec3 v = t.cross(u);
    const double r = (1 - a) * radius[i] + a * radius[i + 1], phi = theta + phi0 + dphi * s;
    return Vec3(p + r * (std::cos(phi) * u + std::sin(phi) * v));
  };
  std::vector<Vec3> outer_offset, inner_offset;
  for (size_t k = 0; k < outer.point.size(); ++k) outer_offset.push_back(outer.point[k] - ideal(0, outer.theta[k]));
  for (size_t k = 0; k < inner.point.size(); ++k) inner_offset.push_back(inner.point[k] - ideal(1, inner.theta[k]));
  const Offsets from = fourier_offsets(outer, outer_offset), to = fourier_offsets(inner, inner_offset);
  const SurfaceMesh& a = g.annulus.mesh;
  for (int v = 0; v < a.num_vertices(); ++v) {
    if (a.is_boundary_vertex(v)) continue;
    const double s = g.chart.s[v], theta = g.chart.theta[v];
    // Within the first ring of either end the rim's own polygon takes over from its series.
    const double raw_from = std::clamp(1 - s / kRawBlend, 0.0, 1.0), raw_to = std::clamp(1 - (1 - s) / kRawBlend, 0.0, 1.0);
    const Harmonics h(theta);
    const Vec3 d_from = raw_from * offset_at(outer, outer_offset, theta) + (1 - raw_from) * from.at(h);
    const Vec3 d_to = raw_to * offset_at(inner, inner_offset, theta) + (1 - raw_to) * to.at(h);
    positions[g.lift[layer][v]] = ideal(s, theta) + (1 - smoothstep(0, kBlend, s)) * d_from + smoothstep(1 - kBlend, 1, s) * d_to;
  }
}

}  // namespace bcs
