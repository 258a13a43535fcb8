// Cost of a cell body's warped compliance W = H Ã⁻¹ Hᵀ and correction Ã⁻¹ Hᵀ λ for rows shaped
// like the two-cell paper scene's (per body: 13 filopodium roots of 3 position rows over their
// tetrahedron's 4 nodes and 3 orientation rows over ~35 neighbouring nodes, plus contact rows
// over 3 nodes each: none, as before the bodies touch; 100; or 340 on one patch, two per surface
// node, as in body–body contact), on a ball of 1 331 nodes (the paper bodies have ~1 380).
// Prints ratios to one sparse product y = A x of the same free-node system; asserts nothing.
//   cmake --build build/release --target bench_compliance && build/release/bin/bench_compliance
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "common/random.h"
#include "cpu_time.h"
#include "mechanics/tet_body.h"
#include "mechanics/tet_core.h"
#include "mechanics/tet_test_materials.h"
#include "mechanics/tet_test_meshes.h"

namespace {

using namespace filosim;

// The `count` free nodes nearest to free node `centre` (itself first).
std::vector<Eigen::Index> nearest_free(const TetBody& body, const Mat3X& x, Eigen::Index centre,
                                       int count) {
  std::vector<std::pair<double, Eigen::Index>> by_distance;
  for (Eigen::Index i = 0; i < body.node_count(); ++i) {
    if (body.dof_index(i) >= 0) by_distance.emplace_back((x.col(i) - x.col(centre)).norm(), i);
  }
  std::partial_sort(by_distance.begin(), by_distance.begin() + count, by_distance.end());
  std::vector<Eigen::Index> out;
  for (int k = 0; k < count; ++k) out.push_back(by_distance[static_cast<std::size_t>(k)].second);
  std::sort(out.begin(), out.end());
  return out;
}

// One row over the given nodes' three DoFs each, with random coefficients.
void add_row(const TetBody& body, const std::vector<Eigen::Index>& nodes, RandomStream& random,
             std::vector<Eigen::Triplet<double>>& t, int& row) {
  for (const Eigen::Index node : nodes) {
    for (int d = 0; d < 3; ++d) t.emplace_back(row, body.dof_index(node) + d, random.normal());
  }
  ++row;
}

}  // namespace

int main() {
  // Single thread: the ratios describe the algorithms; parallelism in filosim is over bodies.
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const double radius = 6.0;
  const TetMesh mesh = test::ball_mesh(5, radius);
  TetBodySettings settings{0.01, 0.01, select_core_nodes(mesh, 0.3 * radius)};
  settings.compliance = ComplianceMode::warped;
  TetBody body(mesh, test::paper_body_material(), settings);
  RandomStream random = RandomStream(4).child("bench_compliance");
  Mat3X v(3, mesh.node_count());
  for (Eigen::Index i = 0; i < v.size(); ++i) v.data()[i] = 0.1 * random.normal();
  body.set_velocities(v);
  body.free_motion();  // rotations at a deformed state

  const std::vector<Eigen::Index> surface = test::boundary_nodes(mesh);
  const SparseUpper& upper = body.system_matrix();
  const Eigen::SparseMatrix<double> lower = upper.transpose();
  Eigen::SparseMatrix<double> a = upper + lower;
  a.diagonal() = upper.diagonal();
  VecX x = VecX::Ones(a.cols()), y(a.rows());
  const double spmv = bench::median_cpu_seconds(
      9, [&] { y.noalias() = a * x; }, 200);

  std::printf("Ratios of CPU time to one sparse product y = A x (1 TBB thread)\n");
  std::printf("%7s %8s %6s %9s | %11s %11s\n", "nodes", "contacts", "rows", "SpMV[ms]",
              "compliance", "correction");
  // The contacts' surface nodes by distance to one of them: c contacts take the c / 2 nearest.
  std::vector<std::pair<double, Eigen::Index>> by_distance;
  for (const Eigen::Index n : surface) {
    by_distance.emplace_back(
        (mesh.rest_positions.col(n) - mesh.rest_positions.col(surface[5])).norm(), n);
  }
  std::sort(by_distance.begin(), by_distance.end());
  // Roots alone (the steps before the bodies touch), with some contacts, and a body–body patch.
  for (const int contacts : {0, 100, 340}) {
    std::vector<Eigen::Triplet<double>> t;
    int rows = 0;
    for (int root = 0; root < 13; ++root) {
      const Eigen::Index at = surface[static_cast<std::size_t>(root * 37) % surface.size()];
      const std::vector<Eigen::Index> tet = nearest_free(body, mesh.rest_positions, at, 4);
      const std::vector<Eigen::Index> patch = nearest_free(body, mesh.rest_positions, at, 35);
      for (int k = 0; k < 3; ++k) add_row(body, tet, random, t, rows);
      for (int k = 0; k < 3; ++k) add_row(body, patch, random, t, rows);
    }
    for (int c = 0; c < contacts; ++c) {
      const Eigen::Index at = by_distance[static_cast<std::size_t>(c / 2)].second;
      add_row(body, nearest_free(body, mesh.rest_positions, at, 3), random, t, rows);
    }
    SparseRowMatrix h(rows, body.dof_count());
    h.setFromTriplets(t.begin(), t.end());
    VecX lambda(rows);
    for (Eigen::Index r = 0; r < rows; ++r) lambda[r] = random.normal();
    body.compliance(h);  // fills the cache, as the first contact step of a run does
    const double compliance = bench::median_cpu_seconds(
        9, [&] { body.compliance(h); }, 5);
    const VecX impulse = h.transpose() * lambda;
    const double correction = bench::median_cpu_seconds(
        9, [&] { body.apply_impulse(impulse); }, 5);
    std::printf("%7ld %8d %6d %9.3g | %11.1f %11.1f\n", static_cast<long>(mesh.node_count()),
                contacts, rows, spmv * 1e3, compliance / spmv, correction / spmv);
  }
  return 0;
}
