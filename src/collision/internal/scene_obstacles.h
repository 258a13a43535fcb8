#pragma once
// Bullet shapes for the scene's [[obstacle]] entries and its walls (docs/scene-format.md). All are
// static: a plane (btStaticPlaneShape, solid behind its normal), a box (btBoxShape, margin 0), a
// sphere (btSphereShape, whose margin is its radius), a triangle mesh from OBJ/STL
// (btBvhTriangleMeshShape over a btTriangleMesh; coordinates in µm plus `offset`), and the
// static objects of a .bullet file moved by `offset`.
#include "collision/internal/obstacle_set.h"
#include "scene/scene.h"

namespace filosim {

/// Throws InputError for unreadable mesh or .bullet files.
void add_scene_obstacle(ObstacleSet& set, const ObstacleSpec& spec);

/// The six faces of the domain box as planes facing into the domain (`walls = true`).
void add_domain_walls(ObstacleSet& set, const Vec3& domain_min_um, const Vec3& domain_max_um);

}  // namespace filosim
