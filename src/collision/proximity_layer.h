#pragma once
// Proximity detection between capsule chains (filopodia), tet-body surfaces and static
// obstacles, on Bullet in double precision (docs/architecture.md, "Collision"). Each step the
// caller hands in the free positions, and detect() returns one Contact (contact.h, which states the
// sign and normal conventions) per pair of primitives whose surfaces are closer than the alarm
// distance, for exactly the pair classes switched on.
//
//   ProximityLayer layer({.alarm_distance_um = 0.3, .classes = classes});
//   const int body = layer.add_body(1, surface, mesh.rest_positions);
//   const int chain = layer.add_chain(1, 0.15, filopodium.rest_positions, {body, root_tet});
//   ...each step: layer.set_positions(body, x_body); layer.set_positions(chain, x_chain);
//   for (const Contact& c : layer.detect()) { ...one constraint row... }
//
// For Bullet users: add_collision_object() takes your own btCollisionObject (any convex shape,
// a static concave triangle mesh, a plane or a compound of those) and reports its contacts with
// the chains and surfaces as obstacle pairs.
//
// With no pair class on there is nothing to detect: the constructor refuses, so a caller builds
// no layer at all (scene_proximity.h returns none), and no Bullet object exists.
#include <memory>
#include <span>
#include <vector>

#include "collision/contact.h"
#include "collision/proximity_stats.h"
#include "geometry/surface.h"
#include "scene/scene.h"

// btCollisionObject's layout depends on btScalar: a caller must see Bullet in double precision,
// as the library does (bullet-float64, which ext::bullet passes on).
#ifndef BT_USE_DOUBLE_PRECISION
#error "filosim's collision layer uses Bullet in double precision: define BT_USE_DOUBLE_PRECISION"
#endif
class btCollisionObject;

namespace filosim {

struct ProximitySettings {
  double alarm_distance_um = 0.3;  ///< pairs closer than this are reported [µm], > 0
  CollisionClasses classes;        ///< the pair classes queried; at least one on
};

enum class ComponentKind { body, chain, obstacle };

/// Where a chain is rooted, for the root filter of its self pairs.
struct ChainRoot {
  int body = -1;  ///< component id of the chain's own body (added before), -1: none
  int tet = -1;   ///< the root's embedding tetrahedron (FilopodiumGeometry::root_embedding)
};

class ProximityLayer {
 public:
  /// Throws std::invalid_argument when no pair class is on or alarm_distance_um is not > 0.
  explicit ProximityLayer(const ProximitySettings& settings);
  ~ProximityLayer();
  ProximityLayer(const ProximityLayer&) = delete;
  ProximityLayer& operator=(const ProximityLayer&) = delete;

  /// A cell body: its boundary triangles over its 3×n node positions [µm]. Returns the id.
  int add_body(int cell, const Surface& surface, const Eigen::Ref<const Mat3X>& positions);
  /// A filopodium of `cell`: segments between its 3×(k+1) node positions (k >= 1) as capsules
  /// of radius_um (> 0). These positions are its rest shape for the self-pair filters.
  int add_chain(int cell, double radius_um, const Eigen::Ref<const Mat3X>& positions,
                ChainRoot root = {});
  /// An [[obstacle]] of the scene. Throws InputError for unreadable files.
  int add_obstacle(const ObstacleSpec& spec);
  /// The domain's six faces, facing inwards (`walls = true`).
  int add_walls(const Vec3& domain_min_um, const Vec3& domain_max_um);
  /// A caller's own Bullet object, not copied: it must outlive the layer. Its world transform
  /// is read at every detect() for convex shapes; triangles and planes are taken now.
  int add_collision_object(const btCollisionObject& object);
  // The obstacle additions throw std::invalid_argument when the obstacle class is off.

  /// New node positions of a body or chain, same shape as when added. Throws NumericalError
  /// for a NaN or infinite position (the stepper reports it), std::invalid_argument for a wrong
  /// shape or an obstacle.
  void set_positions(int component, const Eigen::Ref<const Mat3X>& positions);

  /// Refit, broadphase, narrowphase: every primitive pair of an enabled class closer than the
  /// alarm distance, in a deterministic order. The reference is valid until the next call.
  /// Pairs with a component c for which `without[c]` is nonzero (ids past its end: none) are
  /// not measured: a caller that would drop them (contact_set.h) saves their narrowphase, their
  /// broadphase and the refit of c's tree (done by the next detection that includes c).
  const std::vector<Contact>& detect(std::span<const char> without = {});
  /// The contacts of pairs measured before (at the step's start, say) at the current positions,
  /// whatever their distance now (no alarm filter), in the given order: by the routines of
  /// detect(), except against the face of a mesh obstacle. There the face's plane at the earlier
  /// point stays the obstacle's surface and the primitive's point moves with its earlier weights:
  /// a primitive sunk behind a face's rim belongs to the nearer side by contact.h's rule, and
  /// that side's pair need not be among these. Pairs that are no contact by contact.h's rules
  /// (two body triangles that do not face each other along their bisector) are left out. Throws
  /// std::out_of_range for a pair whose components or primitives the layer does not have. The
  /// contacts are appended to `out`.
  void measure(std::span<const Contact> earlier, std::vector<Contact>& out);
  /// The contacts of pairs measured before carried to the current positions in their earlier
  /// linearisation, in the given order: each side's point moves with its earlier weights (an
  /// obstacle's stays), the normal stays, and the gap is measured along it, whatever it is now.
  /// This is the row's own first-order model of the pair (contact_set.h says where it is
  /// used). Throws std::out_of_range as measure() does. Appended to `out`.
  void carry(std::span<const Contact> earlier, std::vector<Contact>& out) const;

  int component_count() const;
  ComponentKind kind(int component) const;
  int cell(int component) const;  ///< -1 for obstacles
  const ProximitySettings& settings() const;
  const ProximityStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace filosim
