#include "collision/proximity_layer.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "collision/internal/broadphase.h"
#include "collision/internal/coplanar_rows.h"
#include "collision/internal/narrowphase.h"
#include "collision/internal/scene_obstacles.h"
#include "common/error.h"
#include "common/stopwatch.h"

namespace filosim {

struct ProximityLayer::Impl {
  ProximitySettings settings;
  ComponentList components;
  std::vector<PrimitivePair> candidates;
  std::vector<int> moved;  ///< scratch of refit()
  btDbvt traversal;        ///< only its stack is used, kept from detection to detection
  std::vector<Contact> contacts;
  /// The contacts of each run of kChunk candidates, in candidate order; kept from detection to
  /// detection, so that their storage is reused.
  std::vector<std::vector<Contact>> found;
  // One GJK solver per thread: a query keeps no state from one pair to the next (its simplex
  // is reset per pair), so which thread answers a pair does not change the answer.
  tbb::enumerable_thread_specific<GjkQuery> gjk;
  ProximityStats stats;

  double half_alarm() const { return 0.5 * settings.alarm_distance_um; }

  ProximityComponent& at(int id) {
    if (id < 0 || id >= static_cast<int>(components.size())) {
      throw std::out_of_range("no proximity component " + std::to_string(id));
    }
    return components[static_cast<std::size_t>(id)];
  }

  // The two components of an earlier pair; std::out_of_range if the layer lacks either
  // primitive.
  std::pair<const ProximityComponent*, const ProximityComponent*> pair_of(const PrimitivePair& p) {
    const ProximityComponent& a = at(p.component_a);
    const ProximityComponent& b = at(p.component_b);
    if (!a.active || !b.active || p.primitive_a < 0 || p.primitive_a >= a.primitive_count() ||
        p.primitive_b < 0 || p.primitive_b >= b.primitive_count()) {
      throw std::out_of_range("no primitive pair (" + std::to_string(p.component_a) + ":" +
                              std::to_string(p.primitive_a) + ", " + std::to_string(p.component_b) +
                              ":" + std::to_string(p.primitive_b) + ") in the proximity layer");
    }
    return {&a, &b};
  }

  // Adds a component built in place by fill(c), which only runs when some enabled class
  // involves the component; nothing is kept if it throws.
  template <class Fill>
  int add(ComponentKind kind, int cell, const Fill& fill) {
    ProximityComponent& c = components.emplace_back();
    c.kind = kind;
    c.cell = cell;
    c.active = involved(settings.classes, kind);
    try {
      if (c.active) {
        fill(c);
        c.rebuild_tree(half_alarm());
      }
    } catch (...) {
      components.pop_back();
      throw;
    }
    return static_cast<int>(components.size()) - 1;
  }

  template <class Fill>
  int add_obstacle(const Fill& fill) {
    if (!settings.classes.obstacle) {
      throw std::invalid_argument("an obstacle was added while the obstacle pair class is off");
    }
    return add(ComponentKind::obstacle, -1, [&](ProximityComponent& c) {
      c.obstacle = std::make_unique<ObstacleSet>();
      fill(*c.obstacle);
    });
  }

  // The trees of the components that moved, but for those left out: each reads and writes
  // only its own, so they are refitted in parallel. A left-out one stays dirty and is refitted
  // by the next detection that includes it.
  void refit(std::span<const char> without) {
    moved.clear();
    for (int i = 0; i < static_cast<int>(components.size()); ++i) {
      const ProximityComponent& c = components[static_cast<std::size_t>(i)];
      const bool changed = c.dirty || (c.obstacle && c.obstacle->follows_objects());
      if (c.active && changed && !left_out(without, i)) moved.push_back(i);
    }
    tbb::parallel_for(std::size_t{0}, moved.size(), [this](std::size_t k) {
      components[static_cast<std::size_t>(moved[k])].refit(half_alarm());
    });
  }
};

ProximityLayer::ProximityLayer(const ProximitySettings& settings) {
  if (!settings.classes.any()) {
    throw std::invalid_argument("no collision pair class is on: build no proximity layer");
  }
  if (!(settings.alarm_distance_um > 0.0)) {
    throw std::invalid_argument("the alarm distance must be > 0 µm");
  }
  impl_ = std::make_unique<Impl>();
  impl_->settings = settings;
}

ProximityLayer::~ProximityLayer() = default;

namespace {

// Candidates per task of the narrowphase: a few microseconds of work each.
constexpr std::size_t kChunk = 64;

// The alarm distance of measure(): beyond any scene, and finite, so that the squared cutoff
// GJK is given (the bound plus the shapes' margins, squared) stays an ordinary number.
constexpr double kAnyDistanceUm = 1e9;

// An earlier contact in its own linearisation at the current positions: each side's point moved
// with its weights (an obstacle's stays), the normal kept, the gap measured along it.
Contact carried(const Contact& earlier, const ProximityComponent& a, const ProximityComponent& b) {
  Contact c = earlier;
  for (auto [side, component] : {std::pair{&c.a, &a}, std::pair{&c.b, &b}}) {
    if (component->obstacle) continue;
    side->point_um = side->point_at(component->body ? component->body->positions
                                                    : component->chain->positions());
  }
  c.gap_um = c.normal.dot(c.b.point_um - c.a.point_um) - (c.a.radius_um + c.b.radius_um);
  c.used_epa = false;
  return c;
}

void require_finite(const Eigen::Ref<const Mat3X>& positions, const std::string& what) {
  // A NaN box overlaps nothing: contacts would vanish without a word.
  if (!positions.allFinite()) throw NumericalError(what + ": non-finite node positions");
}

}  // namespace

int ProximityLayer::add_body(int cell, const Surface& surface,
                             const Eigen::Ref<const Mat3X>& positions) {
  if (surface.triangles.size() > 0 &&
      (surface.triangles.minCoeff() < 0 || surface.triangles.maxCoeff() >= positions.cols())) {
    throw std::invalid_argument("a surface triangle refers to a node beyond the positions");
  }
  require_finite(positions, "the body of cell " + std::to_string(cell));
  return impl_->add(ComponentKind::body, cell, [&](ProximityComponent& c) {
    c.body = std::make_unique<SurfaceComponent>();
    c.body->triangles = surface.triangles;
    c.body->triangle_tet = surface.triangle_tet;
    c.body->positions = positions;
  });
}

int ProximityLayer::add_chain(int cell, double radius_um, const Eigen::Ref<const Mat3X>& positions,
                              ChainRoot root) {
  if (!(radius_um > 0.0) || positions.cols() < 2) {
    throw std::invalid_argument("a chain needs a radius > 0 and at least two nodes");
  }
  require_finite(positions, "a chain of cell " + std::to_string(cell));
  ProximityComponent* body = nullptr;
  if (root.body >= 0) {
    body = &impl_->at(root.body);
    if (body->kind != ComponentKind::body || body->cell != cell) {
      throw std::invalid_argument("a chain's root body must be a body of the chain's cell");
    }
  }
  const double alarm = impl_->settings.alarm_distance_um;
  const bool self = impl_->settings.classes.self;
  return impl_->add(ComponentKind::chain, cell, [&](ProximityComponent& c) {
    c.chain = std::make_unique<CapsuleChain>(radius_um, positions, alarm);
    if (body && self) c.chain->set_root(root.body, *body->body, body->tree, root.tet);
  });
}

int ProximityLayer::add_obstacle(const ObstacleSpec& spec) {
  return impl_->add_obstacle([&](ObstacleSet& set) { add_scene_obstacle(set, spec); });
}

int ProximityLayer::add_walls(const Vec3& domain_min_um, const Vec3& domain_max_um) {
  return impl_->add_obstacle(
      [&](ObstacleSet& set) { add_domain_walls(set, domain_min_um, domain_max_um); });
}

int ProximityLayer::add_collision_object(const btCollisionObject& object) {
  return impl_->add_obstacle([&](ObstacleSet& set) { set.add_object(object); });
}

void ProximityLayer::set_positions(int component, const Eigen::Ref<const Mat3X>& positions) {
  ProximityComponent& c = impl_->at(component);
  if (c.kind == ComponentKind::obstacle) {
    throw std::invalid_argument("obstacles are static: they take no positions");
  }
  if (!c.active) return;  // no enabled class involves it
  require_finite(positions, "proximity component " + std::to_string(component));
  const Mat3X& old = c.body ? c.body->positions : c.chain->positions();
  if (positions.cols() != old.cols()) {
    throw std::invalid_argument("component " + std::to_string(component) + " has " +
                                std::to_string(old.cols()) + " nodes, not " +
                                std::to_string(positions.cols()));
  }
  if (c.body) {
    c.body->positions = positions;
  } else {
    c.chain->set_positions(positions);
  }
  c.dirty = true;
}

const std::vector<Contact>& ProximityLayer::detect(std::span<const char> without) {
  Impl& m = *impl_;
  DetectionFigures f;
  const auto gjk_counts = [&m] {
    std::pair<long, long> calls{0, 0};
    for (const GjkQuery& q : m.gjk) {
      calls.first += q.gjk_calls();
      calls.second += q.epa_calls();
    }
    return calls;
  };
  const auto [gjk_before, epa_before] = gjk_counts();
  Stopwatch clock;
  m.refit(without);
  f.refit_s = clock.seconds();
  clock.restart();
  find_candidates(m.components, m.settings.classes, m.half_alarm(), without, m.traversal,
                  m.candidates);
  f.broadphase_s = clock.seconds();
  clock.restart();
  // The pairs in parallel, kept in candidate order: the same contacts for any thread count.
  // Most candidates are no contact, and most are rejected in a few bounds (separation.h): rather
  // than a whole Contact slot written per candidate, each chunk of candidates collects its own
  // contacts, concatenated in chunk order.
  const std::size_t chunks = (m.candidates.size() + kChunk - 1) / kChunk;
  if (m.found.size() < chunks) m.found.resize(chunks);
  tbb::parallel_for(std::size_t{0}, chunks, [&m](std::size_t k) {
    std::vector<Contact>& out = m.found[k];
    out.clear();
    GjkQuery& gjk = m.gjk.local();
    const std::size_t end = std::min(m.candidates.size(), (k + 1) * kChunk);
    for (std::size_t i = k * kChunk; i < end; ++i) {
      if (auto c = narrowphase(m.components, m.candidates[i], gjk, m.settings.alarm_distance_um)) {
        out.push_back(*c);
      }
    }
  });
  m.contacts.clear();
  for (std::size_t k = 0; k < chunks; ++k) {
    m.contacts.insert(m.contacts.end(), m.found[k].begin(), m.found[k].end());
  }
  keep_one_row_per_plane(m.contacts);
  f.narrowphase_s = clock.seconds();
  f.candidate_pairs = static_cast<long>(m.candidates.size());
  f.contacts = static_cast<long>(m.contacts.size());
  const auto [gjk_after, epa_after] = gjk_counts();
  f.gjk_calls = gjk_after - gjk_before;
  f.epa_calls = epa_after - epa_before;
  ++m.stats.detections;
  m.stats.last = f;
  m.stats.total += f;
  return m.contacts;
}

void ProximityLayer::measure(std::span<const Contact> earlier, std::vector<Contact>& out) {
  Impl& m = *impl_;
  for (const Contact& e : earlier) {
    const PrimitivePair p = e.primitives();
    const auto [a, b] = m.pair_of(p);
    if (b->obstacle && b->obstacle->is_face(p.primitive_b)) {
      out.push_back(carried(e, *a, *b));
    } else if (auto c = narrowphase(m.components, p, m.gjk.local(), kAnyDistanceUm)) {
      out.push_back(*c);
    }
  }
}

void ProximityLayer::carry(std::span<const Contact> earlier, std::vector<Contact>& out) const {
  for (const Contact& e : earlier) {
    const auto [a, b] = impl_->pair_of(e.primitives());
    out.push_back(carried(e, *a, *b));
  }
}

int ProximityLayer::component_count() const { return static_cast<int>(impl_->components.size()); }
ComponentKind ProximityLayer::kind(int component) const { return impl_->at(component).kind; }
int ProximityLayer::cell(int component) const { return impl_->at(component).cell; }
const ProximitySettings& ProximityLayer::settings() const { return impl_->settings; }
const ProximityStats& ProximityLayer::stats() const { return impl_->stats; }

}  // namespace filosim
