// A Bullet user outside the filosim tree, built only from the installed headers and package:
// its own box and ground plane against a filopodium chain, with the gaps checked against the
// closed form (the chain's axis runs 0.2 µm above the box and 0.5 µm above the ground).
#include <btBulletCollisionCommon.h>
#include <filosim/collision/proximity_layer.h>

#include <cmath>
#include <cstdio>

int main() {
  btBoxShape box(btVector3(2, 2, 1));
  box.setMargin(0.0);
  btCollisionObject block;
  block.setCollisionShape(&box);
  btTransform pose = btTransform::getIdentity();
  pose.setOrigin(btVector3(0, 0, -1));  // top face at z = 0
  block.setWorldTransform(pose);
  btStaticPlaneShape plane(btVector3(0, 0, 1), -0.3);  // z = −0.3, solid below
  btCollisionObject ground;
  ground.setCollisionShape(&plane);

  filosim::CollisionClasses classes;
  classes.obstacle = true;
  filosim::ProximityLayer layer({0.6, classes});
  filosim::Mat3X chain(3, 5);
  for (int i = 0; i < 5; ++i) chain.col(i) = filosim::Vec3(-1 + 0.5 * i, 0.3, 0.2);
  layer.add_chain(1, 0.15, chain);
  const int block_id = layer.add_collision_object(block);
  const int ground_id = layer.add_collision_object(ground);
  int good = 0, bad = 0;
  for (const filosim::Contact& c : layer.detect()) {
    const double expected = c.b.component == block_id ? 0.2 - 0.15 : 0.5 - 0.15;
    const bool ok = (c.b.component == block_id || c.b.component == ground_id) &&
                    std::abs(c.gap_um - expected) < 1e-9 && c.normal.z() < -0.999999;
    ok ? ++good : ++bad;
  }
  std::printf("%d contacts as expected, %d not (btScalar of %zu bytes)\n", good, bad,
              sizeof(btScalar));
  return good == 8 && bad == 0 ? 0 : 1;
}
