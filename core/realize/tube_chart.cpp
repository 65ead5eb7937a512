#include "core/realize/tube_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "core/common/error.h"
#include "core/mesh/geometry.h"
#include "core/mesh/soup_edges.h"
#include "core/mesh/topology.h"
#include "core/realize/dirichlet_solver.h"
#include "core/realize/edge_distances.h"

namespace bcs {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Harmonic extension of `values` (rows of boundary vertices) into the interior.
Eigen::MatrixXd harmonic_interior(const SurfaceMesh& mesh, const std::vector<char>& fixed, const Eigen::MatrixXd& values) {
  const DirichletSolver solver(mean_value_laplacian(mesh), fixed);
  return solver.solve(values);
}

// Cumulative chord length along `path` (open), normalised to [0, 1].
std::vector<double> chord_parameters(const SurfaceMesh& m, const std::vector<int>& path, bool closed) {
  std::vector<double> t(path.size() + (closed ? 1 : 0), 0.0);
  for (size_t i = 1; i < t.size(); ++i)
    t[i] = t[i - 1] + (m.position(path[i % path.size()]) - m.position(path[i - 1])).norm();
  const double total = t.back() > 0 ? t.back() : 1.0;
  for (double& x : t) x /= total;
  if (closed) t.pop_back();
  return t;
}

// Shortest edge path from a vertex with from[v] to one with to[v], through vertices with
// neither flag (so it runs inside the patch): edge_distances with the steps onto other
// boundary vertices and out of targets made infinitely long, then walked back from the
// nearest target. Vertices from start to end; empty if none.
std::vector<int> interior_path(const SurfaceMesh& m, const std::vector<char>& from, const std::vector<char>& to) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> length = halfedge_lengths(m);
  for (int h = 0; h < m.num_halfedges(); ++h)
    if (to[m.tail(h)] || from[m.head(h)] || (m.is_boundary_vertex(m.head(h)) && !to[m.head(h)])) length[h] = inf;
  std::vector<int> sources;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (from[v]) sources.push_back(v);
  const std::vector<double> dist = edge_distances(m, length, sources);
  int end = -1;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (to[v] && dist[v] < inf && (end < 0 || dist[v] < dist[end])) end = v;
  if (end < 0) return {};
  std::vector<int> path = {end};
  while (!from[path.back()]) {
    const int w = path.back();
    int via = -1;  // a neighbour the shortest distance to w came through
    for (int h = 0; h < m.num_halfedges() && via < 0; ++h)
      if (m.head(h) == w && length[h] < inf && std::abs(dist[m.tail(h)] + length[h] - dist[w]) <= 1e-12 * (1 + dist[w]))
        via = m.tail(h);
    if (via < 0 || path.size() > static_cast<size_t>(m.num_vertices())) throw InternalError("annulus chart: the seam path broke off");
    path.push_back(via);
  }
  return {path.rbegin(), path.rend()};
}

struct CutOpen {
  SurfaceMesh disk;
  std::vector<int> original;  // per disk vertex: the annulus vertex
};

// The annulus cut open along `path` (its edges become boundary): corners are merged across
// every other interior edge, so path vertices get two copies.
CutOpen cut_open(const SurfaceMesh& m, const std::vector<int>& path) {
  std::vector<char> cut(m.num_edges(), 0);
  for (size_t i = 0; i + 1 < path.size(); ++i)
    for (int h : m.outgoing_halfedges(path[i]))
      if (m.head(h) == path[i + 1]) cut[m.edge(h)] = 1;
  UnionFind corners(m.num_halfedges());
  for (int h = 0; h < m.num_halfedges(); ++h) {
    const int t = m.twin(h);
    if (t < 0 || cut[m.edge(h)]) continue;
    corners.unite(h, SurfaceMesh::next(t));
    corners.unite(SurfaceMesh::next(h), t);
  }
  CutOpen out;
  std::vector<int> id(m.num_halfedges(), -1);
  std::vector<Vec3> positions;
  std::vector<std::array<int, 3>> triangles(m.num_faces());
  for (int h = 0; h < m.num_halfedges(); ++h) {
    int& c = id[corners.find(h)];
    if (c < 0) {
      c = static_cast<int>(positions.size());
      positions.push_back(m.position(m.tail(h)));
      out.original.push_back(m.tail(h));
    }
    triangles[SurfaceMesh::face_of(h)][SurfaceMesh::corner_of(h)] = c;
  }
  std::vector<int> twin = m.twins();
  for (int h = 0; h < m.num_halfedges(); ++h)
    if (twin[h] >= 0 && cut[m.edge(h)]) twin[h] = -1;
  out.disk = SurfaceMesh::from_gluing(std::move(positions), std::move(triangles), std::move(twin));
  return out;
}

}  // namespace

FacePatch extract_faces(const SurfaceMesh& source, const std::vector<int>& faces) {
  FacePatch p;
  p.face = faces;
  p.local_vertex.assign(source.num_vertices(), -1);
  std::vector<int> local_face(source.num_faces(), -1);
  for (size_t i = 0; i < faces.size(); ++i) local_face[faces[i]] = static_cast<int>(i);
  std::vector<Vec3> positions;
  std::vector<std::array<int, 3>> triangles(faces.size());
  std::vector<int> twin(3 * faces.size(), -1);
  for (size_t i = 0; i < faces.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const int v = source.triangle(faces[i])[c];
      if (p.local_vertex[v] < 0) {
        p.local_vertex[v] = static_cast<int>(p.vertex.size());
        p.vertex.push_back(v);
        positions.push_back(source.position(v));
      }
      triangles[i][c] = p.local_vertex[v];
      const int t = source.twin(SurfaceMesh::halfedge(faces[i], c));
      if (t >= 0 && local_face[SurfaceMesh::face_of(t)] >= 0)
        twin[3 * i + c] = 3 * local_face[SurfaceMesh::face_of(t)] + SurfaceMesh::corner_of(t);
    }
  }
  p.mesh = SurfaceMesh::from_gluing(std::move(positions), std::move(triangles), std::move(twin));
  return p;
}

std::string patch_shape_problem(const SurfaceMesh& patch, int chi, int loops) {
  const std::vector<ComponentTopology> parts = component_topology(patch);
  if (parts.size() != 1) return std::to_string(parts.size()) + " pieces, 1 wanted";
  // A pinched vertex has corners outside the one fan its vertex halfedge reaches.
  std::vector<int> corners(patch.num_vertices(), 0);
  for (int h = 0; h < patch.num_halfedges(); ++h) ++corners[patch.tail(h)];
  for (int v = 0; v < patch.num_vertices(); ++v)
    if (static_cast<int>(patch.outgoing_halfedges(v).size()) != corners[v]) return "a pinched vertex";
  if (parts[0].boundary_loops != loops)
    return std::to_string(parts[0].boundary_loops) + " boundary loops, " + std::to_string(loops) + " wanted";
  if (parts[0].chi != chi) return "Euler characteristic " + std::to_string(parts[0].chi) + ", " + std::to_string(chi) + " wanted";
  return "";
}

std::vector<std::vector<int>> boundary_vertex_loops(const SurfaceMesh& patch) {
  std::vector<std::vector<int>> out;
  for (const std::vector<int>& loop : boundary_loops(patch)) {
    std::vector<int> vs;
    vs.reserve(loop.size());
    for (int h : loop) vs.push_back(patch.tail(h));
    out.push_back(std::move(vs));
  }
  return out;
}

Eigen::SparseMatrix<double> mean_value_laplacian(const SurfaceMesh& mesh) {
  std::vector<Eigen::Triplet<double>> w;
  w.reserve(12 * mesh.num_faces());
  auto add = [&](int a, int b, double x) {
    w.emplace_back(a, b, -x);
    w.emplace_back(b, a, -x);
    w.emplace_back(a, a, x);
    w.emplace_back(b, b, x);
  };
  for (int h = 0; h < mesh.num_halfedges(); ++h) {
    // The corner at tail(h) weighs both of its edges by tan(angle / 2) / length, halved for
    // the symmetric average of the two directions.
    const double angle = corner_angle(mesh, h);
    if (!(angle > 0))
      throw MeshError("face " + std::to_string(SurfaceMesh::face_of(h)) + " is degenerate: it has no mean value weights");
    const double t = 0.5 * std::tan(0.5 * angle);
    const int u = mesh.tail(h), v = mesh.head(h), o = mesh.tail(SurfaceMesh::prev(h));
    add(u, v, t / halfedge_vector(mesh, h).norm());
    add(u, o, t / halfedge_vector(mesh, SurfaceMesh::prev(h)).norm());
  }
  Eigen::SparseMatrix<double> K(mesh.num_vertices(), mesh.num_vertices());
  K.setFromTriplets(w.begin(), w.end());
  return K;
}

namespace {

// Points of the ellipse (cos phi, b sin phi) at the given shares of its perimeter.
std::vector<Eigen::Vector2d> on_ellipse(double b, const std::vector<double>& share) {
  constexpr int kSamples = 1024;
  std::vector<double> arc(kSamples + 1, 0.0);
  auto at = [&](double phi) { return Eigen::Vector2d(std::cos(phi), b * std::sin(phi)); };
  for (int i = 1; i <= kSamples; ++i) arc[i] = arc[i - 1] + (at(kTwoPi * i / kSamples) - at(kTwoPi * (i - 1) / kSamples)).norm();
  std::vector<Eigen::Vector2d> out;
  for (double t : share) {
    const double target = t * arc.back();
    const size_t i = std::min<size_t>(std::upper_bound(arc.begin(), arc.end(), target) - arc.begin(), kSamples) - 1;
    const double span = arc[i + 1] - arc[i], a = span > 0 ? (target - arc[i]) / span : 0;
    out.push_back(at(kTwoPi * (i + a) / kSamples));
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector2d> disk_chart(const SurfaceMesh& disk) {
  if (const std::string why = patch_shape_problem(disk, 1, 1); !why.empty())
    throw CoverError("a docking station's region is not a disk (" + why + "): refine the mesh around the singularities");
  std::vector<int> loop = boundary_vertex_loops(disk)[0];
  // The rim's main directions (principal axes of its vertices).
  Vec3 mean = Vec3::Zero();
  for (int v : loop) mean += disk.position(v);
  mean /= static_cast<double>(loop.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int v : loop) cov += (disk.position(v) - mean) * (disk.position(v) - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Vec3 along = eig.eigenvectors().col(2), across = eig.eigenvectors().col(1);
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  size_t start = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec3 d = disk.position(loop[i]) - mean;
    if (d.dot(along) > hi[0]) start = i;
    lo[0] = std::min(lo[0], d.dot(along)), hi[0] = std::max(hi[0], d.dot(along));
    lo[1] = std::min(lo[1], d.dot(across)), hi[1] = std::max(hi[1], d.dot(across));
  }
  const double b = std::clamp((hi[1] - lo[1]) / std::max(hi[0] - lo[0], 1e-300), 0.15, 1.0);
  std::rotate(loop.begin(), loop.begin() + static_cast<std::ptrdiff_t>(start), loop.end());
  const std::vector<Eigen::Vector2d> rim = on_ellipse(b, chord_parameters(disk, loop, true));
  std::vector<char> fixed(disk.num_vertices(), 0);
  Eigen::MatrixXd values = Eigen::MatrixXd::Zero(disk.num_vertices(), 2);
  for (size_t i = 0; i < loop.size(); ++i) {
    fixed[loop[i]] = 1;
    values.row(loop[i]) = rim[i].transpose();
  }
  const Eigen::MatrixXd x = harmonic_interior(disk, fixed, values);
  std::vector<Eigen::Vector2d> out(disk.num_vertices());
  for (int v = 0; v < disk.num_vertices(); ++v) out[v] = x.row(v).transpose();
  return out;
}

namespace {

// The rectangle's boundary values along the cut-open disk's loop, which runs (disk on its
// left, so counter-clockwise in (theta, s)): the outer arc (s = 0, theta 0 -> 2 pi), the seam
// at theta = 2 pi (s 0 -> 1 along `path`), the inner arc (s = 1, theta 2 pi -> 0), the seam at
// theta = 0 (s 1 -> 0). Returns the loop and the two arcs by increasing theta (annulus ids).
struct RectangleLoop {
  std::vector<int> loop, outer_arc, inner_arc;
};
RectangleLoop rectangle_boundary(const SurfaceMesh& annulus, const CutOpen& c, const std::vector<char>& outer,
                                    const std::vector<int>& path, Eigen::MatrixXd& values) {
  std::vector<int> loop = boundary_vertex_loops(c.disk)[0];
  const int n = static_cast<int>(loop.size()), m = static_cast<int>(path.size()) - 1;
  auto orig = [&](int i) { return c.original[loop[((i % n) + n) % n]]; };
  int start = -1;
  for (int i = 0; i < n && start < 0; ++i)
    if (orig(i) == path[0] && outer[orig(i + 1)]) start = i;
  if (start < 0) throw InternalError("cut-open annulus: the outer arc was not found");
  std::rotate(loop.begin(), loop.begin() + start, loop.end());
  int a = 1;
  while (a < n && orig(a) != path[0]) ++a;
  const int b = a + m;
  int cc = b + 1;
  while (cc < n && orig(cc) != path[m]) ++cc;
  bool ok = cc + m == n;
  for (int j = 0; ok && j <= m; ++j) ok = orig(a + j) == path[j] && orig(cc + j) == path[m - j];
  if (!ok) throw InternalError("cut-open annulus: its boundary is not outer arc, seam, inner arc, seam");
  RectangleLoop r;
  for (int i = 0; i < a; ++i) r.outer_arc.push_back(c.original[loop[i]]);
  std::vector<int> inner_orig;  // as the loop runs: theta decreasing from 2 pi
  for (int i = b; i < cc; ++i) inner_orig.push_back(c.original[loop[i]]);
  const std::vector<double> to = chord_parameters(annulus, r.outer_arc, true), ti = chord_parameters(annulus, inner_orig, true),
                            ts = chord_parameters(annulus, path, false);
  for (int i = 0; i < a; ++i) values.row(loop[i]) << kTwoPi * to[i], 0.0;
  for (int j = 0; j <= m; ++j) {
    values.row(loop[a + j]) << kTwoPi, ts[j];
    values.row(loop[(cc + j) % n]) << 0.0, ts[m - j];
  }
  for (int j = 1; j < cc - b; ++j) values.row(loop[b + j]) << kTwoPi * (1 - ti[j]), 1.0;
  r.inner_arc.push_back(path[m]);
  for (int j = cc - b - 1; j >= 1; --j) r.inner_arc.push_back(inner_orig[j]);
  r.loop = std::move(loop);
  return r;
}

}  // namespace

AnnulusChart annulus_chart(const SurfaceMesh& annulus, const std::vector<char>& outer) {
  if (const std::string why = patch_shape_problem(annulus, 0, 2); !why.empty())
    throw CoverError("a tube's region is not an annulus (" + why + "): refine the mesh around the singularities");
  const int nv = annulus.num_vertices();
  std::vector<char> on_outer(nv, 0), on_inner(nv, 0);
  int outer_loops = 0;
  for (const std::vector<int>& loop : boundary_vertex_loops(annulus)) {
    const bool is_outer = outer[loop[0]] != 0;
    outer_loops += is_outer;
    for (int v : loop) (is_outer ? on_outer : on_inner)[v] = 1;
  }
  if (outer_loops != 1) throw InternalError("annulus chart: expected one outer loop, found " + std::to_string(outer_loops));
  const std::vector<int> path = interior_path(annulus, on_outer, on_inner);
  if (path.size() < 2) throw CoverError("a tube's region has no path across it: refine the mesh around the singularities");
  const CutOpen c = cut_open(annulus, path);
  if (const std::string why = patch_shape_problem(c.disk, 1, 1); !why.empty())
    throw InternalError("annulus chart: the cut-open annulus is not a disk (" + why + ")");
  Eigen::MatrixXd values = Eigen::MatrixXd::Zero(c.disk.num_vertices(), 2);
  RectangleLoop r = rectangle_boundary(annulus, c, on_outer, path, values);
  std::vector<char> fixed(c.disk.num_vertices(), 0);
  for (int v : r.loop) fixed[v] = 1;
  const Eigen::MatrixXd x = harmonic_interior(c.disk, fixed, values);
  AnnulusChart out;
  out.s.assign(nv, 0.0);
  out.theta.assign(nv, 0.0);
  for (int d = 0; d < c.disk.num_vertices(); ++d) {
    out.s[c.original[d]] = x(d, 1);
    out.theta[c.original[d]] = x(d, 0) >= kTwoPi ? 0.0 : x(d, 0);  // the seam is theta = 0
  }
  out.outer_loop = std::move(r.outer_arc);
  out.inner_loop = std::move(r.inner_arc);
  return out;
}

}  // namespace bcs
