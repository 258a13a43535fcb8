// The layer a scene builds: none at all (not one Bullet allocation) when no pair class is on,
// otherwise the documented component ids, with obstacles only when their class is on.
#include <gtest/gtest.h>

#include <LinearMath/btAlignedAllocator.h>

#include <atomic>
#include <cstdlib>

#include "collision/scene_proximity.h"
#include "test_shapes.h"

namespace filosim {
namespace {

std::atomic<long> bullet_allocations{0};
void* counting_alloc(std::size_t size) {
  ++bullet_allocations;
  return std::malloc(size);
}
void counting_free(void* p) { std::free(p); }

// Counts every allocation Bullet makes (shapes, trees, solvers) while it lives.
class CountBulletAllocations {
 public:
  CountBulletAllocations() {
    bullet_allocations = 0;
    btAlignedAllocSetCustom(counting_alloc, counting_free);
  }
  ~CountBulletAllocations() { btAlignedAllocSetCustom(nullptr, nullptr); }
  long count() const { return bullet_allocations; }
};

struct SceneAndGeometry {
  Scene scene;
  Geometry geometry;
  SceneAndGeometry() {
    for (int label : {1, 2}) {
      const test::TestBody b = test::ellipsoid_body(1, Vec3(2, 2, 2), Vec3(4.5 * label, 0, 0));
      CellGeometry cell;
      cell.label = label;
      cell.mesh.rest_positions = b.positions;
      cell.surface = b.surface;
      geometry.cells.push_back(cell);
      FilopodiumGeometry f;
      f.label = label;
      f.cell = label;
      f.radius_um = 0.15;
      f.rest_positions = test::straight_chain(Vec3(4.5 * label, 0, 1.99), Vec3::UnitZ(), 6, 0.25);
      f.root_embedding.tet = 0;
      geometry.filopodia.push_back(f);
    }
    ObstacleSpec floor;
    floor.point_um = Vec3(0, 0, -2.1);
    scene.obstacles.push_back(floor);
    scene.info.walls = true;
    scene.info.domain_min_um = Vec3(-10, -10, -10);
    scene.info.domain_max_um = Vec3(20, 10, 10);
  }
};

TEST(SceneProximity, NoClassBuildsNothing) {
  SceneAndGeometry s;
  CountBulletAllocations counter;
  EXPECT_EQ(make_scene_proximity(s.scene, s.geometry), nullptr);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_THROW(ProximityLayer(ProximitySettings{0.3, {}}), std::invalid_argument);
}

TEST(SceneProximity, TheCounterSeesBulletAtWork) {
  // The check above can fail: a layer with a class on allocates through Bullet.
  SceneAndGeometry s;
  s.scene.effects.collisions.body_body = true;
  CountBulletAllocations counter;
  const auto layer = make_scene_proximity(s.scene, s.geometry);
  ASSERT_NE(layer, nullptr);
  EXPECT_GT(counter.count(), 0);
}

TEST(SceneProximity, ComponentIdsAndObstaclesOnlyWithTheirClass) {
  SceneAndGeometry s;
  s.scene.effects.collisions.self = true;
  auto layer = make_scene_proximity(s.scene, s.geometry);
  ASSERT_NE(layer, nullptr);
  ASSERT_EQ(layer->component_count(), 4);
  const ComponentIndex index(s.scene, s.geometry);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(layer->kind(index.body(i)), ComponentKind::body);
    EXPECT_EQ(layer->cell(index.body(i)), i + 1);
    EXPECT_EQ(layer->kind(index.filopodium(i)), ComponentKind::chain);
    EXPECT_EQ(layer->cell(index.filopodium(i)), i + 1);
    EXPECT_EQ(index.cell_of(index.filopodium(i)), i);
  }
  // Rooted: the root segments report nothing against their own bodies; the next segments are
  // within the alarm distance of the body but apart.
  for (const Contact& c : layer->detect()) {
    EXPECT_EQ(c.pair_class, PairClass::self);
    EXPECT_NE(c.b.primitive, 0);
    EXPECT_GT(c.gap_um, 0.0);
  }

  s.scene.effects.collisions.obstacle = true;
  layer = make_scene_proximity(s.scene, s.geometry);
  ASSERT_EQ(layer->component_count(), 6);  // + the floor + the walls
  EXPECT_EQ(layer->kind(4), ComponentKind::obstacle);
  EXPECT_EQ(layer->kind(5), ComponentKind::obstacle);
  int floor_contacts = 0;
  for (const Contact& c : layer->detect()) floor_contacts += c.b.component == 4;
  EXPECT_GT(floor_contacts, 0);
}

}  // namespace
}  // namespace filosim
