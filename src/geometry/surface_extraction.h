#pragma once
// The boundary surface of a tetrahedral mesh: faces that belong to exactly one tetrahedron.
#include <functional>
#include <string>

#include "geometry/surface.h"
#include "geometry/tet_mesh.h"

namespace filosim {

/// The faces of exactly one tetrahedron, counter-clockwise seen from outside, in the order of
/// their tetrahedra (faces of one tetrahedron: opposite vertex 0, 1, 2, 3); the mesh's
/// tetrahedra are positively oriented.
Surface extract_surface(const TetMesh& mesh);

/// Why the mesh's boundary is not a closed, oriented 2-manifold, or "" if it is: a face shared
/// by more than two tetrahedra or twice with the same orientation (overlapping tetrahedra), a
/// boundary edge not shared by exactly two boundary triangles in opposite directions, or a
/// vertex where boundary sheets touch (its triangles do not form a single fan). The message
/// names nodes by `node_name` (default: "node <0-based index>") and tetrahedra by index.
std::string boundary_defect(const TetMesh& mesh, const Surface& surface,
                            const std::function<std::string(int)>& node_name = {});

/// For each mesh node, its position in surface.nodes, or −1 for an interior node.
std::vector<int> surface_index_of_nodes(const Surface& surface, Eigen::Index node_count);

}  // namespace filosim
