#include "render/tet_locator.h"

#include <algorithm>
#include <cmath>

namespace filosim {
namespace {

constexpr double kInsideTolerance = 1e-12;

}  // namespace

TetLocator::TetLocator(const TetMesh& mesh) : mesh_(&mesh) {
  const Eigen::Index m = mesh.tet_count();
  inverse_edges_.resize(static_cast<std::size_t>(m));
  if (m == 0) return;
  const Vec3 lo = mesh.rest_positions.rowwise().minCoeff();
  const Vec3 hi = mesh.rest_positions.rowwise().maxCoeff();
  double volume = 0.0;
  for (Eigen::Index t = 0; t < m; ++t) {
    const Vec3 x0 = mesh.rest_positions.col(mesh.tets(0, t));
    Mat3 edges;
    for (int i = 0; i < 3; ++i) edges.col(i) = mesh.rest_positions.col(mesh.tets(i + 1, t)) - x0;
    inverse_edges_[t] = edges.inverse();
    volume += std::abs(edges.determinant()) / 6.0;
  }
  // About one tetrahedron's size per cell keeps both the lists and the cells few.
  cell_size_ = std::max(std::cbrt(6.0 * volume / static_cast<double>(m)), 1e-9);
  origin_ = lo;
  for (int a = 0; a < 3; ++a) {
    dims_[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / cell_size_)));
  }
  const std::int64_t cells = std::int64_t{dims_.x()} * dims_.y() * dims_.z();
  // Two passes (count, then fill) build the CSR lists without per-cell vectors.
  std::vector<std::int32_t> count(static_cast<std::size_t>(cells) + 1, 0);
  const auto for_each_cell = [&](Eigen::Index t, auto&& f) {
    Vec3 tlo = Vec3::Constant(INFINITY), thi = Vec3::Constant(-INFINITY);
    for (int i = 0; i < 4; ++i) {
      tlo = tlo.cwiseMin(mesh.rest_positions.col(mesh.tets(i, t)));
      thi = thi.cwiseMax(mesh.rest_positions.col(mesh.tets(i, t)));
    }
    Vec3i a, b;
    for (int d = 0; d < 3; ++d) {
      a[d] = std::clamp(static_cast<int>(std::floor((tlo[d] - origin_[d]) / cell_size_)), 0,
                        dims_[d] - 1);
      b[d] = std::clamp(static_cast<int>(std::floor((thi[d] - origin_[d]) / cell_size_)), 0,
                        dims_[d] - 1);
    }
    for (int k = a.z(); k <= b.z(); ++k)
      for (int j = a.y(); j <= b.y(); ++j)
        for (int i = a.x(); i <= b.x(); ++i) f((std::int64_t{k} * dims_.y() + j) * dims_.x() + i);
  };
  for (Eigen::Index t = 0; t < m; ++t) for_each_cell(t, [&](std::int64_t c) { ++count[c + 1]; });
  for (std::int64_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  cell_start_ = count;
  cell_tets_.resize(static_cast<std::size_t>(count[cells]));
  for (Eigen::Index t = 0; t < m; ++t) {
    for_each_cell(t,
                  [&](std::int64_t c) { cell_tets_[count[c]++] = static_cast<std::int32_t>(t); });
  }
}

std::int64_t TetLocator::cell_of(const Vec3& p) const {
  std::int64_t index = 0;
  for (int d = 2; d >= 0; --d) {
    const double u = (p[d] - origin_[d]) / cell_size_;
    const double last = static_cast<double>(dims_[d] - 1);
    // Outside the grid by more than a rounding: no tetrahedron can hold p. Points just outside
    // go to the nearest cell, whose tetrahedra decide.
    if (!(u >= -1e-9) || !(u <= last + 1.0 + 1e-9)) return -1;
    index = index * dims_[d] + static_cast<std::int64_t>(std::clamp(std::floor(u), 0.0, last));
  }
  return index;
}

TetEmbedding TetLocator::locate(const Vec3& p) const {
  const std::int64_t c = inverse_edges_.empty() ? -1 : cell_of(p);
  if (c < 0) return {};
  for (std::int32_t i = cell_start_[c]; i < cell_start_[c + 1]; ++i) {
    const std::int32_t t = cell_tets_[i];
    const Vec3 b = inverse_edges_[t] * (p - mesh_->rest_positions.col(mesh_->tets(0, t)));
    const double b0 = 1.0 - b.sum();
    if (b.minCoeff() >= -kInsideTolerance && b0 >= -kInsideTolerance) {
      return {t, Vec4(b0, b.x(), b.y(), b.z())};
    }
  }
  return {};
}

}  // namespace filosim
