#include "core/realize/docking_station.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <queue>
#include <string>

#include "core/common/error.h"
#include "core/mesh/topology.h"
#include "core/realize/dirichlet_solver.h"
#include "core/realize/tube_chart.h"

namespace bcs {

namespace {

constexpr double kPi = std::numbers::pi;

Vec3 on_sphere(double lat, double lon) { return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)}; }

// Signed angle from a to b (2D), in (-pi, pi].
double turn(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

double wrap(double x, double period) { return x - period * std::round(x / period); }

struct Station {
  const BranchedCover& cover;
  FacePatch patch;                       // the station's cover faces
  std::vector<std::vector<int>> rims;    // patch vertices, by layer
};

// The continuous argument y of zeta = (z - a) / (z - b) on the station's vertices (not over a
// or b), defined modulo 2 pi N, and x = log |zeta| (-inf over a, +inf over b).
void continue_zeta(const Station& st, const std::vector<Eigen::Vector2d>& z, Eigen::Vector2d a, Eigen::Vector2d b,
                   std::vector<double>& x, std::vector<double>& y, std::vector<int>& pole) {
  const SurfaceMesh& m = st.patch.mesh;
  const int n = m.num_vertices(), N = st.cover.N;
  x.assign(n, 0);
  y.assign(n, std::numeric_limits<double>::quiet_NaN());
  pole.assign(n, 0);
  for (int v = 0; v < n; ++v) {
    const Eigen::Vector2d& p = z[v];
    pole[v] = (p - a).norm() == 0 ? -1 : (p - b).norm() == 0 ? 1 : 0;
    x[v] = pole[v] ? pole[v] * std::numeric_limits<double>::infinity() : std::log((p - a).norm() / (p - b).norm());
  }
  auto step = [&](int u, int w) { return turn(z[u] - a, z[w] - a) - turn(z[u] - b, z[w] - b); };
  std::queue<int> queue;
  for (int v = 0; v < n && queue.empty(); ++v)
    if (!pole[v]) {
      y[v] = std::arg(std::complex<double>((z[v] - a).x(), (z[v] - a).y()) / std::complex<double>((z[v] - b).x(), (z[v] - b).y()));
      queue.push(v);
    }
  while (!queue.empty()) {
    const int u = queue.front();
    queue.pop();
    for (int h : m.outgoing_halfedges(u)) {
      const int w = m.head(h);
      if (pole[w] || !std::isnan(y[w])) continue;
      y[w] = y[u] + step(u, w);
      queue.push(w);
    }
  }
  const double period = 2 * kPi * N;
  for (int h = 0; h < m.num_halfedges(); ++h) {
    const int u = m.tail(h), w = m.head(h);
    if (pole[u] || pole[w]) continue;
    if (std::isnan(y[u]) || std::abs(wrap(y[w] - y[u] - step(u, w), period)) > 1e-6)
      throw InternalError("docking station: the N-th root does not continue consistently across the station");
  }
}

// Circular mean of y (period 2 pi N) over a rim, and the largest distance from it.
std::pair<double, double> rim_spread(const std::vector<int>& rim, const std::vector<double>& y, int N) {
  std::complex<double> sum = 0;
  for (int v : rim) sum += std::polar(1.0, y[v] / N);
  const double mean = N * std::arg(sum);
  double spread = 0;
  for (int v : rim) spread = std::max(spread, std::abs(wrap(y[v] - mean, 2 * kPi * N)));
  return {mean, spread};
}

double signed_volume(const SurfaceMesh& m, const std::vector<Vec3>& p) {
  double vol = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const auto& t = m.triangle(f);
    vol += p[t[0]].dot(p[t[1]].cross(p[t[2]]));
  }
  return vol;
}

// The exact embedding of a two-member station (see the header).
std::vector<Vec3> exact_station(const Station& st, const SurfaceMesh& base, const TubeComponent& c) {
  const int N = st.cover.N;
  const FacePatch disk = extract_faces(base, c.station_faces);
  const std::vector<Eigen::Vector2d> chart = disk_chart(disk.mesh);
  std::vector<Eigen::Vector2d> z(st.patch.vertex.size());
  for (size_t v = 0; v < z.size(); ++v) z[v] = chart[disk.local_vertex[st.cover.base_vertex[st.patch.vertex[v]]]];
  const Eigen::Vector2d a = chart[disk.local_vertex[c.singular[0]]], b = chart[disk.local_vertex[c.singular[1]]];
  std::vector<double> x, y;
  std::vector<int> pole;
  continue_zeta(st, z, a, b, x, y, pole);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& rim : st.rims)
    for (int v : rim) lo = std::min(lo, x[v]), hi = std::max(hi, x[v]);
  const double psi = station_hole_half_angle(N), sigma = std::max(0.5 * (hi - lo), 1e-9) / std::asinh(std::tan(psi));
  auto place = [&](double flip) {
    const auto [mean, spread] = rim_spread(st.rims[0], y, N);
    const double A = std::clamp((psi - spread / N) / std::sin(std::min(spread, 0.5 * kPi)), -0.85 / N, 0.85 / N);
    std::vector<Vec3> p(z.size());
    for (size_t v = 0; v < z.size(); ++v) {
      const double lat = std::atan(std::sinh((x[v] - 0.5 * (lo + hi)) / sigma));
      const double yv = flip * (y[v] - mean);  // hole of layer 0 at longitude 0
      p[v] = on_sphere(lat, pole[v] ? 0.0 : yv / N + A * std::sin(yv));
    }
    return p;
  };
  std::vector<Vec3> p = place(1.0);
  if (signed_volume(st.patch.mesh, p) < 0) p = place(-1.0);  // normals outward
  // Holes follow each other around the equator by the monodromy (+-1 layer per 2 pi / N);
  // turning the sphere over (a rotation, so normals stay outward) puts layer l at 2 pi l / N.
  auto hole_longitude = [&](int l) {
    Vec3 s = Vec3::Zero();
    for (int v : st.rims[l]) s += p[v];
    return std::atan2(s.y(), s.x());
  };
  if (N > 2) {
    const int shift = static_cast<int>(std::lround(wrap(hole_longitude(1), 2 * kPi) * N / (2 * kPi)) + N) % N;
    if (shift == N - 1) {
      for (Vec3& q : p) q = Vec3(q.x(), -q.y(), -q.z());
    } else if (shift != 1) {
      throw InternalError("docking station: consecutive holes are " + std::to_string(shift) + " layers apart");
    }
  }
  return p;
}

// Rims on circles around their holes, the interior harmonic (see the header). Each rim is a
// copy of the disk's rim: its vertices go round their circle at the angle of their base
// vertex in the disk's chart (untwisted rims fold the least, measured against turning rim l
// by l times 0.5 .. 3 radians).
std::vector<Vec3> harmonic_station(const Station& st, const SurfaceMesh& base, const TubeComponent& c) {
  const SurfaceMesh& m = st.patch.mesh;
  const int N = st.cover.N;
  const double psi = station_hole_half_angle(N);
  const FacePatch disk = extract_faces(base, c.station_faces);
  const std::vector<Eigen::Vector2d> chart = disk_chart(disk.mesh);
  std::vector<char> fixed(m.num_vertices(), 0);
  Eigen::MatrixXd values = Eigen::MatrixXd::Zero(m.num_vertices(), 3);
  for (int l = 0; l < N; ++l) {
    const double alpha = 2 * kPi * l / N;
    const Vec3 d(std::cos(alpha), std::sin(alpha), 0), u(0, 0, 1), w = d.cross(u);
    for (int v : st.rims[l]) {
      const Eigen::Vector2d& z = chart[disk.local_vertex[st.cover.base_vertex[st.patch.vertex[v]]]];
      const double phi = -std::atan2(z.y(), z.x());  // clockwise seen from outside: normals outward
      values.row(v) = (std::cos(psi) * d + std::sin(psi) * (std::cos(phi) * u + std::sin(phi) * w)).transpose();
      fixed[v] = 1;
    }
  }
  const Eigen::MatrixXd x = DirichletSolver(mean_value_laplacian(m), fixed).solve(values);
  std::vector<Vec3> p(m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) p[v] = x.row(v).transpose();
  return p;
}

}  // namespace

double station_hole_half_angle(int N) { return std::min(40.0 * kPi / 180, 0.75 * kPi / std::max(N, 1)); }

StationShape docking_station(const BranchedCover& cover, const SurfaceMesh& base, const TubeComponent& c) {
  const int N = cover.N;
  StationShape shape;
  for (int l = 0; l < N; ++l)
    for (int f : c.station_faces) shape.faces.push_back(cover.cover_face(l, f));
  Station st{cover, extract_faces(cover.mesh, shape.faces), {}};
  const std::vector<ComponentTopology> topo = component_topology(st.patch.mesh);
  if (topo.size() != 1 || topo[0].boundary_loops != N)
    throw CoverError("a docking station has " + std::to_string(topo.size()) + " pieces and " +
                     std::to_string(topo.empty() ? 0 : topo[0].boundary_loops) + " rims, 1 and " + std::to_string(N) +
                     " wanted: its disk holds more than its component");
  shape.genus = topo[0].genus;
  st.rims.assign(N, {});
  for (const std::vector<int>& loop : boundary_loops(st.patch.mesh)) {
    const int l = cover.layer(shape.faces[SurfaceMesh::face_of(loop[0])]);
    for (int h : loop) st.rims[l].push_back(st.patch.mesh.tail(h));
  }
  for (int l = 0; l < N; ++l)
    if (st.rims[l].empty()) throw InternalError("docking station: layer " + std::to_string(l) + " has no rim");
  shape.exact = c.singular.size() == 2;
  shape.local = shape.exact ? exact_station(st, base, c) : harmonic_station(st, base, c);
  shape.vertices = st.patch.vertex;
  shape.holes.resize(N);
  for (int l = 0; l < N; ++l) {
    StationHole& hole = shape.holes[l];
    hole.layer = l;
    for (int v : st.rims[l]) {
      hole.rim.push_back(st.patch.vertex[v]);
      hole.centre += shape.local[v];
    }
    hole.centre /= static_cast<double>(st.rims[l].size());
    hole.normal = hole.centre.normalized();
  }
  return shape;
}

}  // namespace bcs
