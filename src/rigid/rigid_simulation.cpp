#include "rigid/rigid_simulation.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "collision/scene_proximity.h"
#include "common/random.h"
#include "common/stopwatch.h"
#include "rigid/body_inertia.h"
#include "rigid/body_shape.h"
#include "rigid/capsule_chain.h"
#include "rigid/pair_filter.h"
#include "rigid/rigid_world.h"
#include "rigid/static_obstacles.h"
#include "rigid/trajectory_drive.h"
#include "sim/tip_force_schedule.h"
#include "sim/trajectory.h"

namespace filosim::rigid {
namespace {

Vec3 eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// A body whose convex hull lies farther above its surface than this is decomposed into convex
// pieces (body_shape.h): five contact distances of the paper scenes, a tenth of their
// roughness.
constexpr double kConcavityToleranceUm = 0.05;

// One cell body as a rigid body: its shape, mass properties and the nodes in its own frame.
struct RigidCell {
  BodyShape shape;
  std::unique_ptr<btRigidBody> body;
  Mat3X local_nodes;  ///< rest positions in the body frame
  std::optional<TrajectoryDrive> drive;
  std::vector<Eigen::Index> all_nodes;
  double physical_mass = 0.0;

  /// The nodes moved rigidly with the body [µm].
  Mat3X positions() const {
    const btTransform& t = body->getWorldTransform();
    Mat3 r;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) r(i, j) = t.getBasis()[i][j];
    }
    return (r * local_nodes).colwise() + eig(t.getOrigin());
  }
};

// Counts contact points closer than a threshold (the touching-at-rest test).
struct TouchCount : btCollisionWorld::ContactResultCallback {
  double threshold;
  int touching = 0;
  explicit TouchCount(double t) : threshold(t) {}
  btScalar addSingleResult(btManifoldPoint& p, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (p.getDistance() < threshold) ++touching;
    return 0;
  }
};

}  // namespace

struct RigidSimulation::Impl {
  Impl(const Scene& s, const Geometry& g);
  ~Impl();
  void build_cells();
  void build_chains(const std::vector<ChainLayout>& layouts);
  void exclude_touching_at_rest();
  void substep(double frame_start, double frame_end);
  void measure();
  double body_margin(int component) const;

  const Scene& scene;
  const Geometry& geometry;
  ComponentIndex index;
  RigidReport report;
  std::unique_ptr<PairFilter> filter;
  std::unique_ptr<RigidWorld> world;
  std::vector<RigidCell> cells;
  std::vector<std::unique_ptr<CapsuleChain>> chains;
  std::unique_ptr<StaticObstacles> obstacles;
  std::vector<TipForceSchedule> tip_forces;
  std::vector<Vec3> current_tip_forces;
  std::vector<btVector3> root_in_body;        ///< per filopodium: its rest root in its body's frame
  std::unique_ptr<ProximityLayer> proximity;  // null without collisions
  std::vector<Contact> measured;
  long step = 0;
  StepRecord record;
  MechanicsTotals totals;
};

RigidSimulation::Impl::Impl(const Scene& s, const Geometry& g)
    : scene(s), geometry(g), index(s, g), proximity(make_scene_proximity(s, g)) {
  std::vector<Kind> kinds;
  std::vector<int> cell_of;
  for (const CellGeometry& c : g.cells) {
    kinds.push_back(Kind::body);
    cell_of.push_back(c.label);
  }
  for (const FilopodiumGeometry& f : g.filopodia) {
    kinds.push_back(Kind::chain);
    cell_of.push_back(f.cell);
  }
  if (s.effects.collisions.obstacle) {
    const std::size_t n = s.obstacles.size() + (s.info.walls ? 1 : 0);
    kinds.insert(kinds.end(), n, Kind::obstacle);
    cell_of.insert(cell_of.end(), n, 0);
  }
  filter = std::make_unique<PairFilter>(s.effects.collisions, kinds, cell_of);
  std::vector<ChainLayout> layouts;
  for (const FilopodiumGeometry& f : g.filopodia) {
    layouts.push_back(chain_layout(f, s.material(f.material)));
  }
  report.scaling = rigid_scaling(s, layouts);
  world = std::make_unique<RigidWorld>(report.scaling.solver_iterations, *filter);
  build_cells();
  build_chains(layouts);
  if (s.effects.collisions.obstacle) {
    obstacles = std::make_unique<StaticObstacles>(world->world(), s, index.obstacle(0),
                                                  btBroadphaseProxy::StaticFilter,
                                                  btBroadphaseProxy::AllFilter);
  }
  exclude_touching_at_rest();
  report.excluded_pairs = filter->excluded_pairs();

  tip_forces = tip_force_schedules(s, g);  // the FEM engine's own schedules
  current_tip_forces.assign(g.filopodia.size(), Vec3::Zero());
}

RigidSimulation::Impl::~Impl() {
  // Constraints and segments go before the bodies they hang on, all before the world.
  chains.clear();
  obstacles.reset();
  for (RigidCell& c : cells) world->world().removeRigidBody(c.body.get());
}

void RigidSimulation::Impl::build_cells() {
  const double margin = scene.solver.contact_distance_um;
  for (std::size_t i = 0; i < geometry.cells.size(); ++i) {
    const CellGeometry& g = geometry.cells[i];
    const double density = scene.material(scene.cells[i].material).density_mg_per_um3;
    const BodyInertia inertia = body_inertia(g.mesh);
    // The body frame: origin at the rest centroid (where the trajectory starts), axes the
    // principal axes of inertia, as Bullet expects of a rigid body's frame.
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = inertia.principal_axes;
    pose.translation() = g.rest_centroid_um;
    RigidCell cell;
    cell.shape = make_body_shape(g, pose.inverse(), margin, kConcavityToleranceUm);
    cell.local_nodes = pose.inverse() * g.mesh.rest_positions;
    cell.physical_mass = density * inertia.volume_um3;
    const double scale = report.scaling.mass_scale;
    btRigidBody::btRigidBodyConstructionInfo info(
        scale * cell.physical_mass, nullptr, cell.shape.shape.get(),
        bt(scale * density * inertia.principal_moments_um5));
    const Quat orientation(inertia.principal_axes);
    info.m_startWorldTransform = btTransform(
        btQuaternion(orientation.x(), orientation.y(), orientation.z(), orientation.w()),
        bt(g.rest_centroid_um));
    info.m_friction = 0.0;  // frictionless contacts, as the FEM engine's
    info.m_restitution = 0.0;
    cell.body = std::make_unique<btRigidBody>(info);
    cell.body->setActivationState(DISABLE_DEACTIVATION);
    cell.body->setUserIndex(index.body(static_cast<int>(i)));
    cell.body->setUserIndex2(-1);
    world->world().addRigidBody(cell.body.get(), btBroadphaseProxy::DefaultFilter,
                                btBroadphaseProxy::AllFilter);
    // A lag is closed within a frame (trajectory_drive.h says why not at once).
    cell.drive.emplace(*cell.body,
                       Trajectory(g.rest_centroid_um, scene.cells[i].trajectory.waypoints),
                       orientation, scene.info.steps_per_frame * scene.info.time_step_s);
    for (Eigen::Index n = 0; n < g.mesh.node_count(); ++n) cell.all_nodes.push_back(n);
    report.bodies.push_back({cell.shape.kind, static_cast<int>(cell.shape.pieces.size()),
                             cell.shape.hull_vertices, cell.shape.hull_concavity_um,
                             cell.shape.concavity_um, cell.physical_mass});
    cells.push_back(std::move(cell));
  }
}

void RigidSimulation::Impl::build_chains(const std::vector<ChainLayout>& layouts) {
  const ChainDynamics dynamics{report.scaling.mass_scale, report.scaling.substep_s};
  for (std::size_t f = 0; f < geometry.filopodia.size(); ++f) {
    const FilopodiumGeometry& fil = geometry.filopodia[f];
    chains.push_back(std::make_unique<CapsuleChain>(
        world->world(), fil, layouts[f], dynamics,
        *cells[static_cast<std::size_t>(fil.cell - 1)].body, index.filopodium(static_cast<int>(f)),
        btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter));
    report.chain_time_constants_s.push_back(1.0 / chains.back()->first_mode_rad_per_s());
    const btRigidBody& body = *cells[static_cast<std::size_t>(fil.cell - 1)].body;
    root_in_body.push_back(body.getWorldTransform().inverse() * bt(fil.rest_positions.col(0)));
  }
}

void RigidSimulation::Impl::exclude_touching_at_rest() {
  // Objects per cell; pairs within one cell that the classes allow and that touch now are
  // excluded for the whole run.
  std::map<int, std::vector<btCollisionObject*>> of_cell;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    of_cell[geometry.cells[i].label].push_back(cells[i].body.get());
  }
  for (std::size_t f = 0; f < chains.size(); ++f) {
    for (int s = 0; s < chains[f]->segment_count(); ++s) {
      of_cell[geometry.filopodia[f].cell].push_back(&chains[f]->segment(s));
    }
  }
  const double touch = scene.solver.contact_distance_um;
  for (auto& [cell, objects] : of_cell) {
    for (std::size_t a = 0; a < objects.size(); ++a) {
      for (std::size_t b = a + 1; b < objects.size(); ++b) {
        if (!filter->class_allows(*objects[a], *objects[b])) continue;
        TouchCount count(touch);
        world->world().contactPairTest(objects[a], objects[b], count);
        if (count.touching > 0) filter->exclude(*objects[a], *objects[b]);
      }
    }
  }
  // The broadphase made its pairs when the objects were added, before the exclusions: drop the
  // excluded ones (it asks the filter again only for pairs that newly overlap).
  btOverlappingPairCache& cache = *world->world().getPairCache();
  for (const auto& [a, b] : filter->excluded()) {
    cache.removeOverlappingPair(a->getBroadphaseHandle(), b->getBroadphaseHandle(),
                                world->world().getDispatcher());
  }
}

void RigidSimulation::Impl::substep(double frame_start, double frame_end) {
  const double dt = report.scaling.substep_s;
  for (RigidCell& c : cells) c.drive->drive(frame_start, frame_end, dt);
  for (std::size_t f = 0; f < chains.size(); ++f) {
    chains[f]->damp_relative_motion();
    chains[f]->apply_tip_force(current_tip_forces[f]);
  }
  world->step(dt);
}

double RigidSimulation::Impl::body_margin(int component) const {
  return filter->kind(component) == Kind::body ? scene.solver.contact_distance_um : 0.0;
}

// The penetration measurement: the FEM engine's proximity detection on the rigidly moved
// meshes and the chains' centrelines.
void RigidSimulation::Impl::measure() {
  measured.clear();
  if (!proximity) return;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    proximity->set_positions(index.body(static_cast<int>(c)), cells[c].positions());
  }
  for (std::size_t k = 0; k < chains.size(); ++k) {
    proximity->set_positions(index.filopodium(static_cast<int>(k)), chains[k]->node_positions());
  }
  measured = proximity->detect();
  for (const Contact& c : measured) {
    record.max_penetration_um = std::max(record.max_penetration_um, -c.gap_um);
  }
}

RigidSimulation::RigidSimulation(const Scene& scene, const Geometry& geometry)
    : impl_(std::make_unique<Impl>(scene, geometry)) {}
RigidSimulation::~RigidSimulation() = default;

const StepRecord& RigidSimulation::step() {
  Impl& s = *impl_;
  ++s.step;
  const StepTime t{s.step, s.scene.info.steps_per_frame, s.scene.info.time_step_s};
  for (std::size_t f = 0; f < s.chains.size(); ++f) {
    s.current_tip_forces[f] = s.tip_forces[f].force_during_frame(t.frame_started_in());
  }
  s.record = StepRecord::at(t);
  const int spf = t.steps_per_frame;

  Stopwatch dynamics;
  const int substeps = s.report.scaling.substeps;
  const auto frame_time = [&](int k) {
    return (static_cast<double>(s.step - 1) + static_cast<double>(k) / substeps) / spf;
  };
  for (int k = 1; k <= substeps; ++k) s.substep(frame_time(k - 1), frame_time(k));
  const double ms_dynamics = 1e3 * dynamics.seconds();

  // Bullet's contacts after the last substep.
  const btCollisionDispatcher& d = s.world->dispatcher();
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = d.getManifoldByIndexInternal(m);
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      ++s.record.contact_rows;
      s.record.total_normal_force_pn +=
          manifold->getContactPoint(p).getAppliedImpulse() / s.report.scaling.substep_s;
    }
  }
  s.record.equality_rows = 0;
  for (const FilopodiumGeometry& f : s.geometry.filopodia) {
    s.record.equality_rows += f.root == RootKind::clamped ? 6 : 3;
  }
  // Bullet runs a fixed number of sweeps and judges no convergence: no residual to report.
  s.record.pgs_iterations = s.report.scaling.solver_iterations;
  s.record.pgs_residual_um = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t f = 0; f < s.chains.size(); ++f) {
    const RigidCell& cell = s.cells[static_cast<std::size_t>(s.geometry.filopodia[f].cell - 1)];
    const Vec3 root = eig(cell.body->getWorldTransform() * s.root_in_body[f]);
    s.record.max_attachment_error_um = std::max(
        s.record.max_attachment_error_um, (root - s.chains[f]->node_positions().col(0)).norm());
  }
  for (const RigidCell& c : s.cells) {
    const btVector3 v = c.body->getLinearVelocity();
    const btVector3 w =
        c.body->getWorldTransform().getBasis().transpose() * c.body->getAngularVelocity();
    const btVector3 inertia = c.body->getLocalInertia();
    s.record.kinetic_energy +=
        0.5 *
        (c.physical_mass * v.length2() +
         (w.x() * w.x() * inertia.x() + w.y() * w.y() * inertia.y() + w.z() * w.z() * inertia.z()) /
             s.report.scaling.mass_scale);
  }
  for (const auto& chain : s.chains) {
    s.record.kinetic_energy += chain->physical_kinetic_energy();
    s.record.elastic_energy += chain->spring_energy();
  }
  s.record.ms_dynamics = ms_dynamics;

  Stopwatch detection;
  s.measure();
  s.record.ms_detection = 1e3 * detection.seconds();
  s.totals.add(s.record, s.report.scaling.solver_iterations, static_cast<int>(s.cells.size()));
  return s.record;
}

const MechanicsTotals& RigidSimulation::totals() const { return impl_->totals; }

Frame RigidSimulation::frame(int index) const {
  const Impl& s = *impl_;
  Frame f;
  f.index = index;
  const StepTime t{s.step, s.scene.info.steps_per_frame, s.scene.info.time_step_s};
  f.time_s = t.time_s();
  for (const RigidCell& c : s.cells) {
    f.body_positions.push_back(c.positions());
    f.core_centers_um.push_back(c.drive->target(t.frame_time()));
  }
  for (std::size_t i = 0; i < s.chains.size(); ++i) {
    f.filopodium_positions.push_back(s.chains[i]->node_positions());
    f.filopodium_rotations.push_back(s.chains[i]->node_rotations());
    f.tip_forces_pn.push_back(s.tip_forces[i].force_reported_at(index));
  }
  return f;
}

std::vector<PairContacts> RigidSimulation::contact_pairs() const {
  const Impl& s = *impl_;
  std::map<std::pair<int, int>, PairContacts> pairs;
  const btCollisionDispatcher& d = s.world->dispatcher();
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = d.getManifoldByIndexInternal(m);
    if (manifold->getNumContacts() == 0) continue;
    int a = manifold->getBody0()->getUserIndex(), b = manifold->getBody1()->getUserIndex();
    // As contact.h orders sides: the smaller id first, an obstacle always second.
    if ((a > b && s.filter->kind(a) != Kind::obstacle) || s.filter->kind(a) == Kind::obstacle) {
      std::swap(a, b);
    }
    PairContacts& p = pairs[{a, b}];
    if (p.rows == 0) {
      p.pair_class = s.filter->pair_class(a, b);
      p.a = s.index.name(a);
      p.b = s.index.name(b);
      p.min_gap_um = INFINITY;
    }
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& point = manifold->getContactPoint(i);
      ++p.rows;
      p.total_force_pn += point.getAppliedImpulse() / s.report.scaling.substep_s;
      // Bullet's distance is between the shapes inflated by their margins; a body's hull
      // margin is not part of the cell.
      p.min_gap_um =
          std::min(p.min_gap_um, point.getDistance() + s.body_margin(a) + s.body_margin(b));
    }
  }
  std::vector<PairContacts> out;
  for (auto& [key, p] : pairs) out.push_back(std::move(p));
  return out;
}

const std::vector<Contact>& RigidSimulation::last_contacts() const { return impl_->measured; }

const std::vector<Eigen::Index>& RigidSimulation::core_nodes(int cell_index) const {
  return impl_->cells[static_cast<std::size_t>(cell_index)].all_nodes;
}

const RigidReport& RigidSimulation::report() const { return impl_->report; }

}  // namespace filosim::rigid
