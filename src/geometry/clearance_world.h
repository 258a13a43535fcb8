#pragma once
// The bodies and filopodia placed so far, and what a new one would come too close to: the
// collision-free start (docs/scene-format.md). Gaps of at least contact_distance are kept between
// bodies of different cells, between a filopodium and the bodies of other cells, between
// filopodia, within a filopodium between capsules that are far apart along it, and, only when
// same-cell contacts are simulated (effects.collisions has "self"), between a filopodium and its
// own body beyond its root: without them nothing ever holds a filopodium off its own body.
#include <memory>
#include <optional>
#include <vector>

#include "common/types.h"
#include "geometry/clearance.h"
#include "geometry/obstacle_distance.h"
#include "geometry/surface.h"
#include "geometry/tet_locator.h"
#include "geometry/tet_mesh.h"

namespace filosim {

struct Conflict {
  enum class With { body, filopodium, itself, obstacle };
  With with = With::body;
  int cell = -1;        ///< 0-based index of the cell the obstacle belongs to; for With::obstacle
                        ///< the obstacle's index in the scene (scene.obstacles.size(): a wall)
  int filopodium = 0;   ///< its label, for With::filopodium
  double gap_um = 0.0;  ///< the gap found (negative: interpenetration; −∞: containment)
};

class ClearanceWorld {
 public:
  /// own_body: whether a filopodium is checked against its own body (effects.collisions "self").
  ClearanceWorld(double contact_distance_um, bool own_body)
      : contact_(contact_distance_um), own_body_(own_body) {}

  /// What the body of a new cell (rest mesh and its surface) would conflict with: the bodies
  /// and filopodia added so far. Containment of either body in the other counts.
  std::optional<Conflict> body_conflict(const TetMesh& mesh, const Surface& surface) const;
  void add_body(int cell, const TetMesh& mesh, const Surface& surface);

  /// What a filopodium of cell `cell` (whose body was added) would conflict with.
  std::optional<Conflict> filopodium_conflict(int cell, const Mat3X& nodes, double radius) const;
  void add_filopodium(int cell, int label, const Mat3X& nodes, double radius);

  /// An obstacle that filopodia are kept clear of; `index` is what Conflict::cell reports.
  void add_obstacle(int index, const AnalyticObstacle& obstacle);

  double contact_distance() const { return contact_; }

 private:
  struct Body {
    int cell;
    TetMesh mesh;
    SurfaceIndex surface;
    std::unique_ptr<TetLocator> locator;  // refers to `mesh`, which never moves
  };
  struct Chain {
    int cell;
    int label;
    Mat3X nodes;
    double radius;
  };
  double contact_;
  bool own_body_;
  std::vector<std::unique_ptr<Body>> bodies_;
  std::vector<Chain> chains_;
  std::vector<std::pair<int, AnalyticObstacle>> obstacles_;
};

}  // namespace filosim
