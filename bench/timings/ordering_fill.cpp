// The stepped ordering against plain AMD (issue 12: no step over about 100 ms): for the two
// matrices a staged edit factorises, the surface Laplacian (real, on vertices, vertex 0
// dropped: the prescribed field's) and the connection Laplacian (complex, on faces: the
// smoothest field's), on tori and a real mesh refined by splitting every edge. Prints per
// ordering: the fill (entries of L), the factorisation work (sum of squared column counts),
// the longest unit of the ordering and of the analysis, and the times of the ordering, the
// analysis, the factorisation and 16 solves (the smoothest field's block iteration: 4
// right-hand sides each). Natively only. Times are the thread's CPU time, which a loaded
// machine disturbs less than wall time (still quote the load with them).
// The factorisation and solve times are the least of three runs.
// Usage: ordering_fill [faces=200000] [piece_size=20000] [only: a mesh name's start, "torus"
// or "genus2"] [matrix: "surface" or "connection"]; ORDERING_UNITS=1 prints each unit's time.
#include <algorithm>
#include <ctime>
#include <climits>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/field/face_frames.h"
#include "core/field/transport.h"
#include <Eigen/OrderingMethods>

#include "core/linalg/stepped_ldlt.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/primitives.h"
#include "core/mesh/split_edges.h"
#include "core/mesh/surface_mesh.h"

using namespace bcs;
using C = std::complex<double>;

namespace {
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// Av Av^T as PrescribedFieldSolver builds it: the vertex-edge incidence, vertex 0 dropped.
Eigen::SparseMatrix<double> surface_laplacian(const SurfaceMesh& m) {
  std::vector<Eigen::Triplet<double>> t;
  for (int e = 0; e < m.num_edges(); ++e) {
    const int h = m.edge_halfedge(e);
    if (m.tail(h) > 0) t.emplace_back(m.tail(h) - 1, e, -1.0);
    if (m.head(h) > 0) t.emplace_back(m.head(h) - 1, e, 1.0);
  }
  Eigen::SparseMatrix<double> Av(m.num_vertices() - 1, m.num_edges());
  Av.setFromTriplets(t.begin(), t.end());
  return Av * Av.transpose();
}

Eigen::SparseMatrix<C> connection_laplacian(const SurfaceMesh& m) {
  const std::vector<double> tr = edge_transport(m, face_frames(m));
  std::vector<Eigen::Triplet<C>> t;
  std::vector<double> diag(m.num_faces(), 0.0);
  for (int e = 0; e < m.num_edges(); ++e) {
    const int h = m.edge_halfedge(e), f = SurfaceMesh::face_of(h), g = SurfaceMesh::face_of(m.twin(h));
    const C rho = std::polar(1.0, 4 * tr[e]);
    diag[f] += 1, diag[g] += 1;
    t.emplace_back(g, f, -rho), t.emplace_back(f, g, -std::conj(rho));
  }
  for (int f = 0; f < m.num_faces(); ++f) t.emplace_back(f, f, C(diag[f] + 1e-8, 0));
  Eigen::SparseMatrix<C> A(m.num_faces(), m.num_faces());
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// The factorisation's multiply-adds, sum over columns of (entries below the diagonal)^2, for
// the elimination order SteppedLDLT uses (computed again here: the bench's own etree walk).
template <class Scalar>
double factor_work(const Eigen::SparseMatrix<Scalar>& A, OrderingOptions options) {
  using Permutation = SteppedOrdering::Permutation;
  Permutation Pinv;
  if (A.rows() <= options.dissect_above) {
    Eigen::AMDOrdering<int> amd;
    amd(A, Pinv);
  } else {
    SteppedOrdering o(A, options);
    while (!o.step(1e9)) {
    }
    std::printf("  %d pieces, %d vertices in separators\n", o.pieces(), o.separator_size());
    Pinv = o.order();
  }
  const Permutation P = Pinv.inverse();
  Eigen::SparseMatrix<Scalar> U(A.rows(), A.cols());
  U.template selfadjointView<Eigen::Upper>() = A.template selfadjointView<Eigen::Lower>().twistedBy(P);
  const int n = static_cast<int>(A.rows());
  std::vector<int> parent(n, -1), flag(n, -1), count(n, 0);
  for (int k = 0; k < n; ++k) {
    flag[k] = k;
    for (typename Eigen::SparseMatrix<Scalar>::InnerIterator it(U, k); it; ++it)
      for (int i = static_cast<int>(it.row()); i < k && flag[i] != k; i = parent[i]) {
        if (parent[i] == -1) parent[i] = k;
        ++count[i];
        flag[i] = k;
      }
  }
  double work = 0;
  for (int c : count) work += static_cast<double>(c) * c;
  return work;
}

// One ordering of one matrix: stepped with zero budgets, so each call runs one unit.
template <class Scalar>
void measure(const char* mesh, const char* matrix, const Eigen::SparseMatrix<Scalar>& A, OrderingOptions options,
             const char* ordering) {
  SteppedLDLT<Scalar> s(A, options);
  double order_ms = 0, analyse_ms = 0, factor_ms = 0, longest_order = 0, longest_analysis = 0;
  int order_units = 0, analysis_units = 0;
  while (!s.done()) {
    const bool before_analysis = s.progress() < 0.05;
    const bool analysing = !before_analysis && s.nonzeros() == 0;
    const double t0 = cpu_ms();
    s.step(analysing || before_analysis ? 0.0 : 1e9);
    const double ms = cpu_ms() - t0;
    if (before_analysis && std::getenv("ORDERING_UNITS")) std::printf("  ordering unit %d: %.1f ms\n", order_units, ms);
    if (before_analysis) order_ms += ms, longest_order = std::max(longest_order, ms), ++order_units;
    else if (analysing) analyse_ms += ms, longest_analysis = std::max(longest_analysis, ms), ++analysis_units;
    else factor_ms += ms;
  }
  using Block = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Block b = Block::Random(A.rows(), 4);
  // The least of three runs (a loaded machine only ever adds time): the factorisation again
  // on the same analysis, and the 16 solves.
  double solve_ms = 1e300, check = 0;
  for (int run = 0; run < 3; ++run) {
    if (run > 0) {
      const double t0 = cpu_ms();
      s.refactorise(A);
      factor_ms = std::min(factor_ms, cpu_ms() - t0);
    }
    const double t0 = cpu_ms();
    for (int i = 0; i < 16; ++i) check += std::abs(s.solve(b)(0, 0));
    solve_ms = std::min(solve_ms, cpu_ms() - t0);
  }
  const Block x = s.solve(b);
  const double residual = (A * x - b).norm() / b.norm();
  const double work = factor_work(A, options);
  std::printf("%-22s %-10s %-9s n %7d  fill %9lld  work %.3g  order %6.1f ms (%3d units, longest %5.1f)  analyse %5.1f ms "
              "(%4d, longest %4.1f)  factor %7.1f ms  16 solves %6.1f ms  total %7.1f ms  residual %.1e%s\n",
              mesh, matrix, ordering, static_cast<int>(A.rows()), s.nonzeros(), work, order_ms, order_units, longest_order,
              analyse_ms, analysis_units, longest_analysis, factor_ms, solve_ms,
              order_ms + analyse_ms + factor_ms + solve_ms, residual, check > 0 ? "" : " ?");
}

SurfaceMesh refined(const SurfaceMesh& m, int times) {
  SurfaceMesh r = m;
  for (int i = 0; i < times; ++i) {
    std::vector<int> all(r.num_edges());
    for (int e = 0; e < r.num_edges(); ++e) all[e] = e;
    r = SurfaceMesh::from_soup(split_edges(r, all).soup);
  }
  return r;
}
}  // namespace

int main(int argc, char** argv) {
  const int faces = argc > 1 ? std::atoi(argv[1]) : 200000;
  OrderingOptions stepped;
  if (argc > 2) stepped.piece_size = std::atoi(argv[2]);
  stepped.dissect_above = 0;  // dissect whatever the size, to compare
  OrderingOptions plain;
  plain.dissect_above = INT_MAX;
  std::vector<std::pair<std::string, SurfaceMesh>> meshes;
  meshes.emplace_back("torus " + std::to_string(faces), SurfaceMesh::from_soup(make_primitive("torus", faces)));
  const SurfaceMesh eight = SurfaceMesh::from_soup(read_mesh(std::string(BCS_TEST_DATA_DIR) + "/genus2_eight.off"));
  int times = 0;
  while (eight.num_faces() << (2 * (times + 1)) <= faces * 1.2) ++times;
  meshes.emplace_back("genus2_eight x" + std::to_string(1 << (2 * times)), refined(eight, times));
  const std::string only = argc > 3 ? argv[3] : "", matrix = argc > 4 ? argv[4] : "";
  for (const auto& [name, mesh] : meshes) {
    if (name.rfind(only, 0) != 0) continue;
    if (matrix.empty() || matrix == "surface") {
      const auto L = surface_laplacian(mesh);
      measure(name.c_str(), "surface", L, plain, "AMD");
      measure(name.c_str(), "surface", L, stepped, "stepped");
    }
    if (matrix.empty() || matrix == "connection") {
      const auto A = connection_laplacian(mesh);
      measure(name.c_str(), "connection", A, plain, "AMD");
      measure(name.c_str(), "connection", A, stepped, "stepped");
    }
  }
}
