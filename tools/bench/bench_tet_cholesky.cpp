// Cost of a cell body's implicit step against its own sparse matrix–vector product, for balls
// of about 1k, 5k and 20k nodes (paper material and time step, core radius 0.3 R). Prints
// ratios to one product y = A x with the same free-node system A; asserts nothing.
//   cmake --build build/<you> --target bench_tet_cholesky && build/<you>/bin/bench_tet_cholesky
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <vector>

#include "common/random.h"
#include "cpu_time.h"
#include "mechanics/tet_body.h"
#include "mechanics/tet_core.h"
#include "mechanics/tet_test_materials.h"
#include "mechanics/tet_test_meshes.h"

namespace {

using namespace filosim;

void run(int n, double radius_um) {
  const TetMesh mesh = test::ball_mesh(n, radius_um);
  const std::clock_t setup_start = std::clock();
  TetBody body(mesh, test::paper_body_material(),
               {0.01, 0.01, select_core_nodes(mesh, 0.3 * radius_um)});
  const double setup = static_cast<double>(std::clock() - setup_start) / CLOCKS_PER_SEC;
  RandomStream random = RandomStream(4).child("bench_tet_cholesky");
  Mat3X v(3, mesh.node_count());
  for (Eigen::Index i = 0; i < v.size(); ++i) v.data()[i] = random.normal();
  body.set_velocities(v);
  body.free_motion();  // assembles A at a deformed state

  const SparseUpper& upper = body.system_matrix();
  const Eigen::SparseMatrix<double> lower = upper.transpose();
  Eigen::SparseMatrix<double> a = upper + lower;
  a.diagonal() = upper.diagonal();
  VecX x = VecX::Ones(a.cols()), y(a.rows());
  const int batch = std::max(10, static_cast<int>(2e7 / static_cast<double>(a.nonZeros())));
  const double spmv = bench::median_cpu_seconds(
      9, [&] { y.noalias() = a * x; }, batch);

  SparseCholesky cholesky;
  const double analyze = bench::median_cpu_seconds(3, [&] { cholesky.analyze(upper); });
  const double factor = bench::median_cpu_seconds(5, [&] { cholesky.factorize(upper); });
  MatX rhs = MatX::Ones(a.rows(), 1), out(a.rows(), 1);
  const double solve1 = bench::median_cpu_seconds(20, [&] { cholesky.solve(rhs, out); });
  MatX rhs32 = MatX::Ones(a.rows(), 32), out32(a.rows(), 32);
  const double solve32 = bench::median_cpu_seconds(5, [&] { cholesky.solve(rhs32, out32); });
  const double step = bench::median_cpu_seconds(5, [&] { body.free_motion(); });

  std::printf("%7ld %8ld %10ld %10.3g %8s %9.3g | %9.0f %9.0f %8.1f %10.1f %9.0f %9.0f\n",
              static_cast<long>(mesh.node_count()), static_cast<long>(a.rows()),
              static_cast<long>(a.nonZeros()), cholesky.factor_nonzeros(),
              cholesky.ordering().c_str(), spmv * 1e3, analyze / spmv, factor / spmv, solve1 / spmv,
              solve32 / spmv / 32, step / spmv, setup / spmv);
}

}  // namespace

int main() {
  // Single thread: the ratios describe the algorithms; parallelism in filosim is over bodies.
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  std::printf(
      "Ratios of CPU time to one sparse product y = A x of the same free-node system "
      "(1 TBB thread)\n");
  std::printf("%7s %8s %10s %10s %8s %9s | %9s %9s %8s %10s %9s %9s\n", "nodes", "dofs", "nnz(A)",
              "nnz(L)", "order", "SpMV[ms]", "analyse", "factor", "solve", "solve/rhs32", "step",
              "setup");
  run(5, 6.0);   // 1 331 nodes
  run(8, 6.0);   // 4 913 nodes
  run(13, 6.0);  // 19 683 nodes
  return 0;
}
