#pragma once
// The rest body of one cell: generated (sphere, ellipsoid, with roughness) or imported.
#include "common/error.h"
#include "common/random.h"
#include "geometry/cell_geometry.h"
#include "scene/scene.h"

namespace filosim {

/// The cell's stream, RandomStream(seed).child("cell", label): every random choice about the
/// cell derives from it, so adding a cell changes no other cell's numbers.
RandomStream cell_stream(const Scene& scene, const CellSpec& cell);

/// Where an error about the cell points: its table in the scene, or at least "cell[label]".
SourceLocation cell_location(const CellSpec& cell);
/// "cell 2 'name'" (just "cell 2" for an unnamed cell).
std::string cell_title(const CellSpec& cell);

/// The mesh, surface, rest volume and centroid and quality of the cell's body, whose rest
/// centroid is body.center (docs/scene-format.md: "initial centroid"), whatever the shape.
/// Generated shapes are meshed at body.mesh_size (generated_body_mesh) and moved by the small
/// offset (≲ the roughness amplitude / 10) between the rough shape's centroid and its centre;
/// imported meshes (body.file) are rotated by body.orientation about their centroid, then
/// moved. Throws InputError at the cell's table for an invalid body or an unreadable mesh file
/// (then the file's own location comes first).
CellGeometry build_cell_body(const Scene& scene, const CellSpec& cell);

/// A generated body's mesh as the mesher makes it, before centring: its boundary nodes lie on
/// the zero set of RadialBody(cell.body, cell_stream(scene, cell).child("roughness")).level.
TetMesh generated_body_mesh(const Scene& scene, const CellSpec& cell);

}  // namespace filosim
