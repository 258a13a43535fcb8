#include "geometry/mesh_implicit.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <map>
#include <vector>

#include "common/error.h"
#include "geometry/tet_mesh_measures.h"

namespace filosim {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Domain = CGAL::Labeled_mesh_domain_3<Kernel>;
using Triangulation = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using Complex = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation>;
using Criteria = CGAL::Mesh_criteria_3<Triangulation>;
using Point = Kernel::Point_3;

// CGAL's size criteria bound the radii of Delaunay balls, which are circumradii of facets and
// cells: for a regular tetrahedron of edge a the circumradius is a·√6/4 and for an equilateral
// triangle a/√3. Refinement stops once every element is below its bound, so elements end up
// somewhat smaller than the bound; these factors were tuned so that the mean edge length comes
// out near mesh_size (tests/geometry/test_mesh_implicit.cpp measures it).
constexpr double kCellSizeFactor = 0.8;
constexpr double kFacetSizeFactor = 0.7;
constexpr double kPerturbBoundDeg = 10.0;
constexpr double kExudeBoundDeg = 12.0;

TetMesh to_tet_mesh(const Complex& c3t3) {
  std::map<Triangulation::Vertex_handle, int> index;
  std::vector<Vec3> points;
  std::vector<Eigen::Vector4i> cells;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    Eigen::Vector4i tet;
    for (int i = 0; i < 4; ++i) {
      const auto v = c->vertex(i);
      auto [it, inserted] = index.try_emplace(v, static_cast<int>(points.size()));
      if (inserted) {
        const Point& p = v->point().point();
        points.emplace_back(p.x(), p.y(), p.z());
      }
      tet[i] = it->second;
    }
    cells.push_back(tet);
  }
  Mat3X positions(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    positions.col(static_cast<Eigen::Index>(i)) = points[i];
  Mat4Xi tets(4, static_cast<Eigen::Index>(cells.size()));
  for (std::size_t i = 0; i < cells.size(); ++i) tets.col(static_cast<Eigen::Index>(i)) = cells[i];
  return canonical_tet_mesh(positions, tets);
}

}  // namespace

TetMesh mesh_implicit(const std::function<double(const Vec3&)>& level,
                      const ImplicitMeshSettings& s) {
  namespace params = CGAL::parameters;
  CGAL::Random rng(s.seed);
  const auto function = [&level](const Point& p) { return level(Vec3(p.x(), p.y(), p.z())); };
  const Point c(s.center_um.x(), s.center_um.y(), s.center_um.z());
  const Domain domain = Domain::create_implicit_mesh_domain(
      function, Kernel::Sphere_3(c, s.bounding_radius_um * s.bounding_radius_um),
      params::relative_error_bound = 1e-7, params::p_rng = &rng);
  const Criteria criteria(
      params::facet_angle = 25.0, params::facet_size = kFacetSizeFactor * s.mesh_size_um,
      params::facet_distance = s.facet_distance_um, params::cell_radius_edge_ratio = 2.0,
      params::cell_size = kCellSizeFactor * s.mesh_size_um);
  // Time limits would make the result depend on the machine's speed: none. Sliver bounds
  // (smallest dihedral angle, degrees) instead stop the optimisers: with CGAL's default
  // perturbation target (12°) the perturber can run for seconds on small bodies without getting
  // there (17 s on a 265-tet sphere), and unbounded exudation took 16 s at 0.5 µm without raising
  // the smallest angle above what a 12° bound gives in 0.1 s (tools/bench/bench_meshing).
  const Complex c3t3 = CGAL::make_mesh_3<Complex>(
      domain, criteria, params::manifold(), params::no_lloyd(), params::no_odt(),
      params::perturb(params::time_limit = 0.0, params::sliver_bound = kPerturbBoundDeg),
      params::exude(params::time_limit = 0.0, params::sliver_bound = kExudeBoundDeg));
  TetMesh mesh = to_tet_mesh(c3t3);
  if (mesh.tet_count() == 0) throw NumericalError("CGAL Mesh_3 produced no tetrahedra");
  return mesh;
}

}  // namespace filosim
