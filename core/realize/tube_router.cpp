#include "core/realize/tube_router.h"

#include <algorithm>
#include <cmath>

namespace bcs {

namespace {

constexpr int kViaPoints = 4;      // a routed tube's via points (degree elevation adds them)
constexpr int kSweeps = 4;         // rounds over the tubes being routed
constexpr int kSteps = 40;         // descent steps per tube and sweep
// A routed tube's straight runs out of its opening and into its hole, in its radii: the sweep
// fades the rims' shapes out over the first and last 30% of a tube, and a bend there folds a
// fat tube onto its layer (measured on the torus presets: runs of 0.5 radii left 18 to 78
// crossings, 1 radius 2 to 9, 1.25 none).
constexpr double kLeastRun = 1.25;
constexpr double kStationGap = 0.25;  // between a moved station's ball and others, in its radius

// Bernstein weights of degree `n` at t.
std::vector<double> bernstein(int n, double t) {
  std::vector<double> b(n + 1, 0.0);
  b[0] = 1;
  for (int d = 1; d <= n; ++d)
    for (int j = d; j >= 0; --j) b[j] = (j > 0 ? t * b[j - 1] : 0.0) + (j < d ? (1 - t) * b[j] : 0.0);
  return b;
}

// The path raised in degree until it has `vias` via points: the same curve, its straight
// runs made explicit (elevation keeps the second control point on the opening's normal).
void elevate(const TubeEnds& ends, TubePath& path, int vias) {
  std::vector<Vec3> p = tube_control_points(ends, path);
  while (static_cast<int>(p.size()) < vias + 4) {
    const int n = static_cast<int>(p.size()) - 1;
    std::vector<Vec3> q = {p[0]};
    for (int i = 1; i <= n; ++i) {
      const double a = static_cast<double>(i) / (n + 1);
      q.push_back(a * p[i - 1] + (1 - a) * p[i]);
    }
    q.push_back(p[n]);
    p = std::move(q);
  }
  path.leave = (p[1] - p[0]).norm();
  path.arrive = (p[p.size() - 1] - p[p.size() - 2]).norm();
  path.via.assign(p.begin() + 2, p.end() - 2);
}

// A path's gradient: per via point, and along its two straight runs.
struct PathGradient {
  std::vector<Vec3> via;
  double leave = 0, arrive = 0;
  double largest() const {
    double m = std::max(std::abs(leave), std::abs(arrive));
    for (const Vec3& x : via) m = std::max(m, x.norm());
    return m;
  }
};

struct Routing {
  const TubeClearance& c;
  TubeLayout& layout;
  std::vector<SampledTube> sampled;  // per tube, as the layout now has it

  SampledTube sample(int t) const {
    return c.sample(layout, t, tube_control_points(c.ends(layout, t), layout.tubes[t]));
  }
  std::vector<SampledTube> others(int t) const {
    std::vector<SampledTube> o;
    for (int u = 0; u < c.tubes(); ++u)
      if (u != t) o.push_back(sampled[u]);
    return o;
  }
  double shortfall(int t, const TubePath& path, const std::vector<SampledTube>& o, PathGradient& g) const;
  bool descend(int t);
};

// The tube's squared shortfalls with `path`, and their gradient.
double Routing::shortfall(int t, const TubePath& path, const std::vector<SampledTube>& o, PathGradient& g) const {
  const TubeEnds e = c.ends(layout, t);
  const std::vector<Vec3> control = tube_control_points(e, path);
  const SampledTube s = c.sample(layout, t, control);
  std::vector<Vec3> at;
  const double v = c.violation(layout, s, o, kClearMargin, &at);
  const int n = static_cast<int>(control.size()) - 1, m = static_cast<int>(s.point.size()) - 1;
  g.via.assign(path.via.size(), Vec3::Zero());
  g.leave = g.arrive = 0;
  for (int k = 0; k <= m; ++k) {
    const std::vector<double> b = bernstein(n, static_cast<double>(k) / m);
    for (size_t j = 0; j < path.via.size(); ++j) g.via[j] += b[j + 2] * at[k];
    g.leave += b[1] * at[k].dot(e.start_direction);
    g.arrive -= b[n - 1] * at[k].dot(e.end_direction);
  }
  return v;
}

// Moves tube t's via points and straight runs down its shortfall; true once it is clear.
bool Routing::descend(int t) {
  const std::vector<SampledTube> o = others(t);
  TubePath& path = layout.tubes[t];
  PathGradient g;
  double now = shortfall(t, path, o, g);
  if (now == 0) return true;
  const TubeEnds e = c.ends(layout, t);
  elevate(e, path, kViaPoints);
  path.leave = std::max(path.leave, kLeastRun * e.start_radius);
  path.arrive = std::max(path.arrive, kLeastRun * e.end_radius);
  now = shortfall(t, path, o, g);
  double step = 0.5 * std::min(e.start_radius, e.end_radius);
  const double least = 0.01 * step;
  for (int k = 0; k < kSteps && now > 0 && step > least; ++k) {
    const double largest = g.largest();
    if (largest == 0) break;
    TubePath next = path;
    const double a = step / largest;
    for (size_t j = 0; j < next.via.size(); ++j) next.via[j] -= a * g.via[j];
    next.leave = std::max(next.leave - a * g.leave, kLeastRun * e.start_radius);
    next.arrive = std::max(next.arrive - a * g.arrive, kLeastRun * e.end_radius);
    PathGradient g_next;
    const double v = shortfall(t, next, o, g_next);
    if (v < now) {
      path = std::move(next), now = v, g = std::move(g_next);
      step *= 1.3;
    } else {
      step *= 0.5;
    }
  }
  sampled[t] = sample(t);
  return now == 0;
}

}  // namespace

std::vector<int> tubes_not_clear(const TubeClearance& c, const TubeLayout& layout, double margin) {
  std::vector<SampledTube> s;
  for (int t = 0; t < c.tubes(); ++t) s.push_back(c.sample(layout, t, tube_control_points(c.ends(layout, t), layout.tubes[t])));
  std::vector<int> out;
  for (int t = 0; t < c.tubes(); ++t) {
    std::vector<SampledTube> o = s;
    o.erase(o.begin() + t);
    if (c.violation(layout, s[t], o, margin, nullptr) > 0) out.push_back(t);
  }
  return out;
}

RouteResult route_tubes(const TubeClearance& c, TubeLayout& layout, std::vector<int> which) {
  Routing r{c, layout, {}};
  for (int t = 0; t < c.tubes(); ++t) r.sampled.push_back(r.sample(t));
  RouteResult out;
  std::vector<char> routed(c.tubes(), 0);
  for (int sweep = 0; sweep < kSweeps; ++sweep) {
    // The tubes asked for, and every tube not clear now (the routed ones may have come to block it).
    const std::vector<int> blocked = tubes_not_clear(c, layout, kClearMargin);
    std::vector<int> now = which;
    for (int t : blocked)
      if (sweep > 0 || std::find(which.begin(), which.end(), t) == which.end()) now.push_back(t);
    std::sort(now.begin(), now.end());
    now.erase(std::unique(now.begin(), now.end()), now.end());
    bool all_clear = true;
    for (int t : now) {
      const TubePath before = layout.tubes[t];
      all_clear = r.descend(t) && all_clear;
      routed[t] = routed[t] || layout.tubes[t] != before;
    }
    if (all_clear) break;
    which.clear();
  }
  for (int t = 0; t < c.tubes(); ++t)
    if (routed[t]) out.routed.push_back(t);
  out.touching = tubes_not_clear(c, layout, 0);
  return out;
}

LayerTransform clamp_station(const TubeClearance& c, const TubeLayout& layout, int component, LayerTransform wanted) {
  TubeLayout at = layout;
  at.stations[component] = wanted;
  const double rho = c.station_radius(at, component), gap = kStationGap * rho;
  Vec3 p = c.station_centre(at, component);
  for (int pass = 0; pass < 30; ++pass) {
    bool moved = false;
    for (int i = 0; i < static_cast<int>(layout.stations.size()); ++i) {
      if (i == component) continue;
      const Vec3 d = p - c.station_centre(at, i);
      const double q = rho + c.station_radius(at, i) + gap, dn = d.norm();
      if (dn < q) p += (q - dn + 1e-9 * q) * (dn > 0 ? Vec3(d / dn) : Vec3::UnitZ()), moved = true;
    }
    for (int l = 0; l < c.N(); ++l) {
      Vec3 away;
      const double d = c.layer_distance(at, l, p, rho + gap, &away);
      if (d < rho + gap) p += (rho + gap - d + 1e-9 * rho) * away, moved = true;
    }
    if (!moved) break;
  }
  wanted.translate = {p.x(), p.y(), p.z()};
  return wanted;
}

}  // namespace bcs
