#include "core/animate/cylinder_parametrisation.h"

#include <limits>
#include <string>

#include "core/animate/chart_weights.h"
#include "core/animate/region_patch.h"
#include "core/common/error.h"
#include "core/mesh/topology.h"
#include "core/realize/cotan_laplacian.h"
#include "core/realize/edge_distances.h"

namespace bcs {

namespace {

// The halfedge from a to b (-1 when they are not joined).
int halfedge_between(const SurfaceMesh& m, int a, int b) {
  for (int h : m.outgoing_halfedges(a))
    if (m.head(h) == b) return h;
  return -1;
}

// Clockwise about the tail: the previous outgoing halfedge, -1 at the boundary.
int rotate_cw(const SurfaceMesh& m, int h) { return m.twin(h) < 0 ? -1 : SurfaceMesh::next(m.twin(h)); }

}  // namespace

CylinderParametrisation::CylinderParametrisation(const SurfaceMesh& annulus, Factorise when) {
  const std::vector<std::vector<int>> loops = boundary_loops(annulus);
  if (loops.size() != 2)
    throw InternalError("CylinderParametrisation: the patch has " + std::to_string(loops.size()) + " boundary loops");
  if (const std::string problem = boundary_face_problem(annulus); !problem.empty())
    throw CoverError("the band cannot be unfolded onto a rectangle: " + problem);
  const std::vector<double> length = halfedge_lengths(annulus);
  const int n = annulus.num_vertices();
  on_loops_.assign(n, 0);
  for (const std::vector<int>& loop : loops)
    for (int h : loop) on_loops_[annulus.tail(h)] = 1;
  for (int h : loops[0]) loop_a_.push_back(annulus.tail(h));
  find_cut(annulus, length);
  shift_right_of_cut(annulus);
  set_boundary_values(annulus, loops);
  const std::vector<double> cot = positive_cotangents(annulus);
  set_jump(annulus, cot);
  const Eigen::SparseMatrix<double> K = cotan_laplacian(annulus, cot);
  solver_x_.emplace(K, on_loops_, when);
  std::vector<char> pinned(n, 0);
  pinned[cut_.front()] = 1;  // y is free up to a constant: y = 0 at the cut's start
  solver_y_.emplace(K, pinned, when);
  if (solver_x_->ready() && solver_y_->ready()) prepare(0);
}

// P: Dijkstra from loop A, then back from the nearest vertex of loop B. A shortest path from
// the set A meets A only at its start and B only at its end.
void CylinderParametrisation::find_cut(const SurfaceMesh& annulus, const std::vector<double>& length) {
  const std::vector<double> dist = edge_distances(annulus, length, loop_a_);
  std::vector<char> on_a(annulus.num_vertices(), 0);
  for (int v : loop_a_) on_a[v] = 1;
  int b = -1;
  for (int h = 0; h < annulus.num_halfedges(); ++h) {
    const int v = annulus.tail(h);
    if (annulus.is_boundary_halfedge(h) && !on_a[v] && (b < 0 || dist[v] < dist[b])) b = v;
  }
  std::vector<int> path{b};
  for (int v = b; dist[v] > 0;) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int h : annulus.outgoing_halfedges(v)) {
      const int p = SurfaceMesh::prev(h);  // p ends at v: its tail is a neighbour too
      for (const auto& [u, len] : {std::pair{annulus.head(h), length[h]}, std::pair{annulus.tail(p), length[p]}})
        if (dist[u] + len < best_d && dist[u] < dist[v]) {
          best_d = dist[u] + len;
          best = u;
        }
    }
    if (best < 0 || path.size() > static_cast<size_t>(annulus.num_vertices()))
      throw InternalError("CylinderParametrisation: no way back to the first boundary");
    path.push_back(v = best);
  }
  cut_.assign(path.rbegin(), path.rend());
}

// corner_shift = 1 at the cut's vertices of the faces on its right: at an inner vertex of P
// the faces counter-clockwise from the step back to the step forward; at its ends, those on
// that side as far as the boundary.
void CylinderParametrisation::shift_right_of_cut(const SurfaceMesh& annulus) {
  shift_.assign(annulus.num_faces(), {0, 0, 0});
  const int m = static_cast<int>(cut_.size()) - 1;
  const auto mark = [&](int h) {
    const int f = SurfaceMesh::face_of(h);
    shift_[f][SurfaceMesh::corner_of(h)] = 1;  // corner_of(h) is the corner at h's tail, the cut vertex
  };
  for (int i = 0; i <= m; ++i) {
    const int v = cut_[i];
    const int forward = i < m ? halfedge_between(annulus, v, cut_[i + 1]) : -1;
    const int back = i > 0 ? halfedge_between(annulus, v, cut_[i - 1]) : -1;
    if (i == 0) {
      for (int h = rotate_cw(annulus, forward); h >= 0; h = rotate_cw(annulus, h)) mark(h);
      continue;
    }
    int guard = 0;
    for (int h = back; h >= 0 && h != forward; h = annulus.rotate_ccw(h)) {
      mark(h);
      if (++guard > annulus.num_halfedges()) throw InternalError("CylinderParametrisation: the cut's fan does not close");
    }
  }
  // A face with corners on the cut on both of its sides cannot be unfolded.
  std::vector<char> on_cut(annulus.num_vertices(), 0);
  for (int v : cut_) on_cut[v] = 1;
  for (int f = 0; f < annulus.num_faces(); ++f) {
    int right = 0, cut_corners = 0;
    for (int c = 0; c < 3; ++c) {
      cut_corners += on_cut[annulus.triangle(f)[c]];
      right += shift_[f][c];
    }
    if (right > 0 && right < cut_corners)
      throw CoverError("the shortest cut across the band touches itself: choose a wider band");
  }
}

// x = 0 on loop A and 1 on loop B; the loops' vertices in increasing y from the cut's ends
// (against A's boundary direction and along B's: y increases to the left of x).
void CylinderParametrisation::set_boundary_values(const SurfaceMesh& annulus, const std::vector<std::vector<int>>& loops) {
  values_.setZero(annulus.num_vertices(), 2);
  const auto walk = [&](const std::vector<int>& loop, int start, int direction, double x, std::vector<int>& order) {
    const int k = static_cast<int>(loop.size());
    int i = 0;
    while (annulus.tail(loop[i]) != start) ++i;
    order.clear();
    for (int step = 0; step < k; ++step) {
      const int v = annulus.tail(loop[i]);
      order.push_back(v);
      values_(v, 0) = x;
      i = (i + direction + k) % k;
    }
  };
  walk(loops[0], cut_.front(), -1, 0.0, loop_a_);
  walk(loops[1], cut_.back(), +1, 1.0, loop_b_);
}

// The energy sum_h w_h (y_tail + s_tail - y_head - s_head)^2 / 2 with the corner shifts s:
// its gradient is K y minus this right-hand side.
void CylinderParametrisation::set_jump(const SurfaceMesh& annulus, const std::vector<double>& cot) {
  rhs_.setZero(annulus.num_vertices(), 2);
  for (int f = 0; f < annulus.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int d = shift_[f][c] - shift_[f][(c + 1) % 3];
      if (d == 0) continue;
      const int h = SurfaceMesh::halfedge(f, c);
      const double w = 0.5 * cot[h] * d;
      rhs_(annulus.head(h), 1) += w;
      rhs_(annulus.tail(h), 1) -= w;
    }
}

bool CylinderParametrisation::prepare(double budget_ms) {
  if (ready()) return true;
  if (!solver_x_->prepare(budget_ms) || !solver_y_->prepare(budget_ms)) return false;
  const Eigen::MatrixXd x = solver_x_->solve(values_, &rhs_), y = solver_y_->solve(values_, &rhs_);
  xy_.resize(x.rows());
  for (Eigen::Index v = 0; v < x.rows(); ++v) xy_[v] = {x(v, 0), y(v, 1)};
  return true;
}

double CylinderParametrisation::prepare_progress() const {
  return 0.5 * (solver_x_->prepare_progress() + solver_y_->prepare_progress());
}

const std::vector<Eigen::Vector2d>& CylinderParametrisation::xy() const {
  if (!ready()) throw InternalError("CylinderParametrisation::xy before prepare() finished");
  return xy_;
}

}  // namespace bcs
