#include "core/animate/disk_parametrisation.h"

#include <cmath>
#include <complex>
#include <numbers>

#include "core/animate/chart_weights.h"
#include "core/common/error.h"
#include "core/mesh/topology.h"
#include "core/realize/cotan_laplacian.h"
#include "core/realize/edge_distances.h"

namespace bcs {

DiskParametrisation::DiskParametrisation(const SurfaceMesh& disk, int centre, Factorise when) : centre_(centre) {
  const std::vector<std::vector<int>> loops = boundary_loops(disk);
  if (loops.size() != 1) throw InternalError("DiskParametrisation: the patch has " + std::to_string(loops.size()) + " boundary loops");
  const std::vector<double> length = halfedge_lengths(disk);
  double total = 0;
  for (int h : loops[0]) total += length[h];
  const int n = disk.num_vertices();
  values_.setZero(n, 2);
  std::vector<char> held(n, 0);
  double arc = 0;
  for (int h : loops[0]) {
    const int v = disk.tail(h);
    const double angle = 2 * std::numbers::pi * arc / total;
    values_.row(v) << std::cos(angle), std::sin(angle);
    held[v] = 1;
    boundary_.push_back(v);
    arc += length[h];
  }
  if (centre < 0 || centre >= n || held[centre])
    throw CoverError("the neighbourhood does not surround its centre: choose a larger size");
  solver_.emplace(cotan_laplacian(disk, positive_cotangents(disk)), held, when);
  if (solver_->ready()) finish();
}

bool DiskParametrisation::prepare(double budget_ms) {
  if (ready()) return true;
  if (!solver_->prepare(budget_ms)) return false;
  finish();
  return true;
}

void DiskParametrisation::finish() {
  const Eigen::MatrixXd x = solver_->solve(values_);
  const std::complex<double> a(x(centre_, 0), x(centre_, 1));
  uv_.resize(x.rows());
  for (Eigen::Index v = 0; v < x.rows(); ++v) {
    const std::complex<double> z(x(v, 0), x(v, 1)), w = (z - a) / (1.0 - std::conj(a) * z);
    uv_[v] = {w.real(), w.imag()};
  }
  uv_[centre_] = Eigen::Vector2d::Zero();  // exactly, whatever the rounding
}

const std::vector<Eigen::Vector2d>& DiskParametrisation::uv() const {
  if (!ready()) throw InternalError("DiskParametrisation::uv before prepare() finished");
  return uv_;
}

}  // namespace bcs
