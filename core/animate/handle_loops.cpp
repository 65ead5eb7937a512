#include "core/animate/handle_loops.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <queue>
#include <set>

#include "core/animate/cylinder_parametrisation.h"
#include "core/animate/handle_inflation.h"
#include "core/animate/loop_band.h"
#include "core/common/error.h"
#include "core/realize/layer_placement.h"

#include "core/animate/region_patch.h"
#include "core/mesh/short_loops.h"
#include "core/mesh/topology.h"
#include "core/realize/edge_distances.h"

namespace bcs {

namespace {

constexpr int kWindings = 6;            // lifted copies of the band: winding -2 .. 3
constexpr double kClearancePenalty = 100;  // edge lengths at a ramification point, times 1 + this
constexpr int kTighteningRounds = 3;       // each shortens the loop within a band round the last

// The shortest loop homotopic to `loop` inside a band round it, by `cost` per cover halfedge,
// run the same way round; `loop` itself where no band round it is a cylinder. The band is
// unfolded (cylinder_parametrisation.h): a vertex's lifts are its windings across the cut,
// and a loop round the band once is a path from a cut vertex to its next winding (every loop
// round the band meets the cut, which joins the band's two sides).
std::vector<int> tightened(const BranchedCover& cover, const SurfaceMesh& base, const std::vector<int>& loop,
                           const std::vector<double>& cost, const std::vector<double>& length, double radius) {
  const SurfaceMesh& m = cover.mesh;
  const std::vector<int> vertices = loop_vertices(m, loop);
  double total = 0;
  for (int h : loop) total += length[h];
  // The band handle inflation would grow first (handle_inflation.h), shrunk until it fits;
  // distances only as far as it reaches.
  double width = std::max(std::min(kDefaultBandWidthShare * total, kMaxAutomaticRegionSize * radius),
                          2 * kMinAutomaticRings * total / static_cast<double>(loop.size()));
  const std::vector<double> distance = edge_distances(m, length, vertices, 0.5 * width);
  LoopBand band = loop_band(cover, base, vertices, distance, width);
  for (int tries = 0; !band.problem.empty() && tries < 10; ++tries) band = loop_band(cover, base, vertices, distance, width *= 0.8);
  if (!band.problem.empty()) return loop;
  const SurfaceMesh& b = band.patch.mesh;
  std::optional<CylinderParametrisation> chart;
  try {
    chart.emplace(b, Factorise::in_steps);
  } catch (const CoverError&) {
    return loop;
  }
  const auto& shift = chart->corner_shift();
  const auto winding = [&](int ph) {  // the winding a band halfedge adds
    const int f = SurfaceMesh::face_of(ph), c = SurfaceMesh::corner_of(ph);
    return shift[f][(c + 1) % 3] - shift[f][c];
  };
  std::vector<int> band_halfedge(m.num_halfedges(), -1);
  for (size_t j = 0; j < band.patch.face.size(); ++j)
    for (int c = 0; c < 3; ++c) band_halfedge[3 * band.patch.face[j] + c] = 3 * static_cast<int>(j) + c;
  int turns = 0;
  for (int h : loop) turns += band_halfedge[h] >= 0 ? winding(band_halfedge[h]) : 0;
  if (turns != 1 && turns != -1) return loop;
  const int n = b.num_vertices();
  // Each vertex's steps, walked as often as the cut has vertices: the halfedges leaving it,
  // then (as -2 - q) the boundary halfedges q entering it, walked backwards.
  std::vector<int> first(n + 1, 0), steps(b.num_halfedges() + n);
  for (int h = 0; h < b.num_halfedges(); ++h) {
    ++first[b.tail(h) + 1];
    if (b.twin(h) < 0) ++first[b.head(h) + 1];
  }
  for (int v = 0; v < n; ++v) first[v + 1] += first[v];
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (int h = 0; h < b.num_halfedges(); ++h) {
    steps[fill[b.tail(h)]++] = h;
    if (b.twin(h) < 0) steps[fill[b.head(h)]++] = -2 - h;
  }
  std::vector<int> best;
  double best_cost = 0;
  for (int h : loop) best_cost += cost[h];
  for (int p : chart->cut()) {
    std::vector<double> d(n * kWindings, std::numeric_limits<double>::infinity());
    std::vector<int> from(n * kWindings, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    const int start = p * kWindings + 2, goal = p * kWindings + 3;
    d[start] = 0;
    heap.push({0.0, start});
    while (!heap.empty()) {
      const auto [dv, s] = heap.top();
      heap.pop();
      if (dv > d[s] || s == goal || dv >= best_cost) continue;
      const int v = s / kWindings, k = s % kWindings;
      for (int i = first[v]; i < first[v + 1]; ++i) {
        const bool forward = steps[i] >= 0;
        const int ph = forward ? steps[i] : -2 - steps[i];
        const int kk = k + (forward ? winding(ph) : -winding(ph));
        if (kk < 0 || kk >= kWindings) continue;
        const int t = (forward ? b.head(ph) : b.tail(ph)) * kWindings + kk;
        const double dt = dv + cost[3 * band.patch.face[SurfaceMesh::face_of(ph)] + SurfaceMesh::corner_of(ph)];
        if (dt < d[t]) d[t] = dt, from[t] = steps[i], heap.push({dt, t});
      }
    }
    if (!(d[goal] < best_cost)) continue;
    std::vector<int> path;
    for (int s = goal; s != start;) {
      const int ph = from[s];
      if (ph >= 0) {
        path.push_back(3 * band.patch.face[SurfaceMesh::face_of(ph)] + SurfaceMesh::corner_of(ph));
        s = b.tail(ph) * kWindings + (s % kWindings - winding(ph));
      } else {
        const int q = -2 - ph;  // walked from head(q) to tail(q): the cover's twin of q
        path.push_back(m.twin(3 * band.patch.face[SurfaceMesh::face_of(q)] + SurfaceMesh::corner_of(q)));
        s = b.head(q) * kWindings + (s % kWindings + winding(q));
      }
    }
    std::reverse(path.begin(), path.end());
    const std::vector<int> on = loop_vertices(m, path);
    if (std::set<int>(on.begin(), on.end()).size() != on.size()) continue;  // not simple
    best = std::move(path);
    best_cost = d[goal];
  }
  if (best.empty()) return loop;
  if (turns < 0) {
    std::vector<int> reversed;
    for (auto it = best.rbegin(); it != best.rend(); ++it) reversed.push_back(m.twin(*it));
    best.swap(reversed);
  }
  return best;
}

}  // namespace

std::vector<std::vector<int>> cover_handle_loops(const BranchedCover& cover, const SurfaceMesh& base) {
  int count = 0;
  const std::vector<int> component = face_components(cover.mesh, &count);
  std::vector<std::vector<int>> faces(count);
  for (int f = 0; f < cover.mesh.num_faces(); ++f) faces[component[f]].push_back(f);
  std::vector<char> ramified(cover.mesh.num_vertices(), 0);
  for (const Ramification& r : cover.ramification)
    if (r.e > 1)
      for (int v : r.cover_vertices) ramified[v] = 1;
  const std::vector<double> plain = cover_halfedge_lengths(cover, base);
  const double radius = bounds_of(base.positions()).radius;
  std::vector<std::vector<int>> loops;
  for (const std::vector<int>& part : faces) {
    const RegionPatch patch = region_patch(cover, base, part);
    const SurfaceMesh& m = patch.mesh;
    if (m.euler_characteristic() == 2) continue;
    std::vector<double> length = halfedge_lengths(m);
    double mean = 0;
    for (double l : length) mean += l / static_cast<double>(length.size());
    std::vector<int> points;
    for (int v = 0; v < m.num_vertices(); ++v)
      if (ramified[patch.vertex[v]]) points.push_back(v);
    int root = 0;
    if (!points.empty()) {
      const std::vector<double> d = edge_distances(m, length, points);
      const double clear = kLoopClearanceRings * mean;
      for (int h = 0; h < m.num_halfedges(); ++h)
        length[h] *= 1 + kClearancePenalty * std::max(0.0, 1 - std::min(d[m.tail(h)], d[m.head(h)]) / clear);
      for (int v = 1; v < m.num_vertices(); ++v)
        if (d[v] > d[root]) root = v;
    }
    std::vector<double> cost(cover.mesh.num_halfedges(), 0);
    for (int h = 0; h < m.num_halfedges(); ++h) cost[3 * patch.face[SurfaceMesh::face_of(h)] + SurfaceMesh::corner_of(h)] = length[h];
    for (const std::vector<int>& loop : shortest_primal_loops(m, length, root)) {
      std::vector<int> on_cover;
      for (int h : loop) on_cover.push_back(3 * patch.face[SurfaceMesh::face_of(h)] + SurfaceMesh::corner_of(h));
      for (int r = 0; r < kTighteningRounds; ++r) on_cover = tightened(cover, base, on_cover, cost, plain, radius);
      loops.push_back(std::move(on_cover));
    }
  }
  return loops;
}

std::vector<int> loop_vertices(const SurfaceMesh& mesh, const std::vector<int>& loop) {
  std::vector<int> out;
  out.reserve(loop.size());
  for (int h : loop) out.push_back(mesh.tail(h));
  return out;
}

}  // namespace bcs
