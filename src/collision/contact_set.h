#pragma once
// The contacts a time step makes rows of (docs/architecture.md, "Contacts"): contact.h defines
// one record, this which records a step has, so that one module defines both.
//
// Detection on the free positions sees a pair only while its surfaces are within the alarm
// distance, and a body's free motion alone can carry a pressed patch far beyond it: without its
// contact forces a quasi-static body relaxes in one step to its shape without the contact and
// springs back into its partner by its whole indentation. So the pairs found at the step's
// start, on the last step's corrected positions, are held (every pair the free motion can carry
// out of sight was close there), and each held pair that detection at the free positions does
// not report again is measured there by the same routines, whatever its distance
// (ProximityLayer::measure; a mesh obstacle's face keeps its plane).
//
// A held pair with a filopodium whose normal, so measured, points against its normal at the
// start keeps the start's linearisation instead (ProximityLayer::carry): the start's normal and
// the points' weights, its gap measured along that normal at the free positions. A filopodium's
// free motion, under its tip force and without the bodies it touches, can carry a capsule
// deeper into a body than the body is thick there, or past an edge; measured again, its pairs
// with the triangles on either side then push it both ways, and the step has no solution short
// of unbounded forces (the two-cell paper scene compressed to 36 frames at h = 0.02 s: two rows
// of one segment with normals 0.86 and −0.92 along x, 4.3·10⁵ pN·s each). Pairs whose normal
// kept its side are measured again like every other: carrying all of a filopodium's pairs gave
// up the measured geometry where nothing flips, for more sweeps where filopodia slide along
// each other and an unconverged step where pinned filopodia of physical mass hit a body.
//
// A filopodium whose mass floor is lowered (solver.filopodium_min_damping_ratio, by default)
// moves so much farther in its free motion, its root not held, that the free positions say
// nothing of where it can go: pinched between two bodies, it was thrown out of the three-cell
// paper scene at step 1261, and a paper filopodium at h = 0.02 s flew micrometres in its free
// motion into pairs that then carried 1.2·10⁵ pN. So its contacts are the pairs held at the
// step's start, each in its start's linearisation (carry_all_pairs_of); the detection at the
// free positions leaves it out. That sees every contact the step can make while
// its final motion stays within the alarm distance, as at the paper's step (0.2 µm in the
// first step of a paper tip force from rest).
//
// Of the pairs against one obstacle plane one row is kept (internal/coplanar_rows.h), and of
// the pairs between two surfaces each triangle's nearest (internal/nearest_pairs.h).
//
//   ContactSet contacts(make_scene_proximity(scene, geometry));
//   each step: layer().set_positions(...) at the start; hold();
//              free motion; layer().set_positions(...) at the free positions;
//              one row per record of measure().
#include <memory>
#include <span>
#include <vector>

#include "collision/contact.h"
#include "collision/proximity_layer.h"

namespace filosim {

class ContactSet {
 public:
  /// Takes the layer (not null) that detects; its component ids are the contacts'.
  explicit ContactSet(std::unique_ptr<ProximityLayer> layer);

  ProximityLayer& layer() { return *layer_; }
  const ProximityLayer& layer() const { return *layer_; }

  /// Every held pair with this component (a filopodium) keeps its start's linearisation, its
  /// normal turned or not, and its pairs are left out of the detection at the free positions.
  void carry_all_pairs_of(int component);
  /// Whether carry_all_pairs_of(component) was called.
  bool carries_all_pairs_of(int component) const;

  /// Holds the pairs within the alarm distance at the layer's current positions (the step's
  /// start) for the next measure().
  void hold();
  /// The step's contacts at the layer's current positions (the free ones): the pairs detected
  /// there (none with an always carried component), then the held pairs not among them
  /// measured there, a held filopodium pair whose normal turned against its start's carried
  /// instead, the always carried ones' held pairs carried, each plane's and each triangle's rows
  /// reduced. Valid until the next call.
  const std::vector<Contact>& measure();

  /// The contacts the last hold() found.
  std::span<const Contact> held() const { return held_; }
  /// How many held pairs the last measure() measured again because detection missed them.
  int remeasured() const { return remeasured_; }
  /// How many held pairs with a filopodium the last measure() carried in their start's
  /// linearisation (those of a component always carried, and those whose normal had turned).
  int carried() const { return static_cast<int>(carried_.size()); }

 private:
  bool always_carried(const Contact& c) const;

  std::unique_ptr<ProximityLayer> layer_;
  std::vector<Contact> held_;
  std::vector<PrimitivePair> found_;  ///< sorted, scratch of measure()
  std::vector<Contact> missed_;
  std::vector<char> carried_components_;  ///< per component: carry_all_pairs_of() was called
  std::vector<Contact> held_filopodium_;  ///< the held pairs with a filopodium, by pair
  std::vector<std::size_t> turned_;       ///< scratch: contacts whose normal turned
  std::vector<Contact> starts_;           ///< scratch: their records at the start
  std::vector<Contact> carried_;          ///< scratch: those carried
  std::vector<Contact> contacts_;
  int remeasured_ = 0;
};

}  // namespace filosim
