#pragma once
// The filopodia of one cell at rest (docs/scene-format.md, [cell.filopodia] and
// [[cell.filopodium]]), placed without collisions against what is already in the scene.
#include <vector>

#include "geometry/cell_geometry.h"
#include "geometry/clearance_world.h"
#include "scene/scene.h"

namespace filosim {

/// How often one filopodium is redrawn (root, direction, bending plane) before the request is
/// declared impossible.
constexpr int kFilopodiumTries = 500;

/// The cell's filopodia, labelled from `first_label`: generated ones first, then explicit ones
/// (docs/outputs.md). Explicit ones are placed first, as their roots are fixed, and generated roots
/// keep min_spacing from them too. Each is checked against `world` (which holds the cell's own
/// body and everything of earlier cells) and added to it. Random numbers: filopodium i of the
/// cell draws its length, radius, bend, torsion and tip force once from
/// cell_stream.child("filopodium", i).child("shape") and try k's placement from
/// .child("try", k) (explicit ones from child("explicit_filopodium", j)), so a resampled
/// filopodium changes no other filopodium's numbers. Throws InputError naming the cell (and the
/// cell it collides with most often) when one cannot be placed in kFilopodiumTries tries.
std::vector<FilopodiumGeometry> place_filopodia(const Scene& scene, std::size_t cell_index,
                                                const CellGeometry& body, ClearanceWorld& world,
                                                int first_label);

}  // namespace filosim
