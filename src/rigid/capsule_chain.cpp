#include "rigid/capsule_chain.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

namespace filosim::rigid {
namespace {

btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }
Quat eig(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }
btTransform transform(const Quat& q, const Vec3& origin) { return btTransform(bt(q), bt(origin)); }

// Bullet's own measure of how heavy a body is against a rotation about `axis` at a joint
// `arm` away from its centre of mass (btGeneric6DofSpring2Constraint's spring limit).
double rotational_mass(const btRigidBody& b, const btVector3& axis, const btVector3& arm) {
  return arm.length2() / b.getInvMass() + 1.0 / (b.getInvInertiaTensorWorld() * axis).length();
}

}  // namespace

double ChainLayout::bending_stiffness(int joint) const {
  return section.bending_rigidity_pn_um2() / bending_lengths_um[static_cast<std::size_t>(joint)];
}
double ChainLayout::torsion_stiffness(int joint) const {
  return section.torsional_rigidity_pn_um2() / joint_lengths_um[static_cast<std::size_t>(joint)];
}
double ChainLayout::length_um() const {
  double sum = 0.0;
  for (double l : segment_lengths_um) sum += l;
  return sum;
}

ChainLayout chain_layout(const FilopodiumGeometry& f, const Material& material) {
  ChainLayout out;
  out.section = circular_beam_section(f.radius_um, material.young_pa, material.poisson);
  out.radius_um = f.radius_um;
  out.density_mg_per_um3 = material.density_mg_per_um3;
  const Eigen::Index k = f.node_count() - 1;
  if (k < 1) throw std::invalid_argument("chain_layout: a filopodium needs two nodes");
  for (Eigen::Index j = 0; j < k; ++j) {
    out.segment_lengths_um.push_back(
        (f.rest_positions.col(j + 1) - f.rest_positions.col(j)).norm());
  }
  std::vector<double> arc(1, 0.0);  // s_j
  for (double l : out.segment_lengths_um) arc.push_back(arc.back() + l);
  const double length = arc.back();
  for (Eigen::Index j = 1; j < k; ++j) {
    const auto i = static_cast<std::size_t>(j);
    const double a = j == 1 ? 0.0 : 0.5 * (arc[i - 1] + arc[i]);
    const double b = j == k - 1 ? length : 0.5 * (arc[i] + arc[i + 1]);
    const double arm = length - arc[i];
    out.joint_lengths_um.push_back(b - a);
    out.bending_lengths_um.push_back((std::pow(length - a, 3) - std::pow(length - b, 3)) /
                                     (3.0 * arm * arm));
  }
  return out;
}

CapsuleChain::CapsuleChain(btDiscreteDynamicsWorld& world, const FilopodiumGeometry& f,
                           const ChainLayout& layout, const ChainDynamics& dynamics,
                           btRigidBody& body, int component, int collision_group,
                           int collision_mask)
    : world_(world), body_(body), layout_(layout), mass_scale_(dynamics.mass_scale) {
  const Eigen::Index k = f.node_count() - 1;
  const double area = layout.section.area_um2;
  for (Eigen::Index j = 0; j < k; ++j) {
    const Vec3 a = f.rest_positions.col(j), b = f.rest_positions.col(j + 1);
    const double l = layout.segment_lengths_um[static_cast<std::size_t>(j)];
    const Quat node = f.rest_rotations[static_cast<std::size_t>(j)];
    // The segment's x axis is its chord; its y and z axes are the node frame's, turned onto it.
    const Quat q = (Quat::FromTwoVectors(node * Vec3::UnitX(), (b - a) / l) * node).normalized();
    rest_segment_rotations_.push_back(q);
    rest_node_rotations_.push_back(node);
    auto shape = std::make_unique<btCapsuleShapeX>(f.radius_um, l);
    const double mass = mass_scale_ * layout.density_mg_per_um3 * area * l;
    btVector3 inertia;
    shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
    info.m_startWorldTransform = transform(q, 0.5 * (a + b));
    info.m_friction = 0.0;  // frictionless contacts, as the FEM engine's
    info.m_restitution = 0.0;
    auto segment = std::make_unique<btRigidBody>(info);
    segment->setActivationState(DISABLE_DEACTIVATION);
    segment->setUserIndex(component);
    segment->setUserIndex2(static_cast<int>(j));
    world.addRigidBody(segment.get(), collision_group, collision_mask);
    shapes_.push_back(std::move(shape));
    segments_.push_back(std::move(segment));
  }
  rest_node_rotations_.push_back(f.rest_rotations.back());

  // The root: fixed or hinged to the body at node 0.
  const btTransform root_frame = transform(rest_segment_rotations_[0], f.rest_positions.col(0));
  btRigidBody& first = *segments_[0];
  if (f.root == RootKind::clamped) {
    constraints_.push_back(std::make_unique<btFixedConstraint>(
        body, first, body.getWorldTransform().inverse() * root_frame,
        first.getWorldTransform().inverse() * root_frame));
  } else {
    constraints_.push_back(std::make_unique<btPoint2PointConstraint>(
        body, first, body.getWorldTransform().inverse() * root_frame.getOrigin(),
        first.getWorldTransform().inverse() * root_frame.getOrigin()));
  }
  world.addConstraint(constraints_.back().get(), true);

  for (Eigen::Index j = 1; j < k; ++j) {
    btRigidBody& a = *segments_[static_cast<std::size_t>(j - 1)];
    btRigidBody& b = *segments_[static_cast<std::size_t>(j)];
    const btTransform frame =
        transform(rest_segment_rotations_[static_cast<std::size_t>(j)], f.rest_positions.col(j));
    auto joint = std::make_unique<btGeneric6DofSpring2Constraint>(
        a, b, a.getWorldTransform().inverse() * frame, b.getWorldTransform().inverse() * frame,
        RO_XYZ);
    joint->setLinearLowerLimit(btVector3(0, 0, 0));
    joint->setLinearUpperLimit(btVector3(0, 0, 0));
    joint->setAngularLowerLimit(btVector3(1, 1, 1));  // lower > upper: free, only sprung
    joint->setAngularUpperLimit(btVector3(-1, -1, -1));
    const int joint_index = static_cast<int>(j - 1);
    for (int axis = 0; axis < 3; ++axis) {
      const double stiffness =
          axis == 0 ? layout.torsion_stiffness(joint_index) : layout.bending_stiffness(joint_index);
      const btVector3 w = frame.getBasis().getColumn(axis);
      const double ma = rotational_mass(a, w, frame.getOrigin() - a.getCenterOfMassPosition());
      const double mb = rotational_mass(b, w, frame.getOrigin() - b.getCenterOfMassPosition());
      const double m = ma * mb / (ma + mb);
      joint->enableSpring(3 + axis, true);
      // Not limited: the masses are scaled so that Bullet's sampling limit is never reached
      // (rigid_scaling.h), and a limited spring would silently be softer than the beam.
      joint->setStiffness(3 + axis, stiffness, false);
      joint->setDamping(3 + axis, 2.0 * std::sqrt(stiffness * m), true);
    }
    joint->setEquilibriumPoint();
    world.addConstraint(joint.get(), true);
    joints_.push_back(joint.get());
    constraints_.push_back(std::move(joint));
  }

  const double mu = mass_scale_ * layout.density_mg_per_um3 * area;
  const double length = layout.length_um();
  first_mode_ = 3.516 * std::sqrt(layout.section.bending_rigidity_pn_um2() /
                                  (mu * length * length * length * length));
  relative_factor_ = std::exp(-2.0 * first_mode_ * dynamics.substep_s);
}

CapsuleChain::~CapsuleChain() {
  for (auto& c : constraints_) world_.removeConstraint(c.get());
  for (auto& s : segments_) world_.removeRigidBody(s.get());
}

void CapsuleChain::apply_tip_force(const Vec3& force_pn) {
  btRigidBody& last = *segments_.back();
  const double half = 0.5 * layout_.segment_lengths_um.back();
  const btVector3 arm = last.getWorldTransform().getBasis() * btVector3(half, 0, 0);
  last.applyForce(bt(force_pn), arm);
}

void CapsuleChain::damp_relative_motion() {
  const btVector3 v_body = body_.getLinearVelocity(), w_body = body_.getAngularVelocity();
  const btVector3 c_body = body_.getCenterOfMassPosition();
  for (auto& s : segments_) {
    const btVector3 carried = v_body + w_body.cross(s->getCenterOfMassPosition() - c_body);
    s->setLinearVelocity(carried + relative_factor_ * (s->getLinearVelocity() - carried));
    s->setAngularVelocity(w_body + relative_factor_ * (s->getAngularVelocity() - w_body));
  }
}

Mat3X CapsuleChain::node_positions() const {
  const std::size_t k = segments_.size();
  Mat3X out(3, static_cast<Eigen::Index>(k + 1));
  for (std::size_t j = 0; j < k; ++j) {
    const double half = 0.5 * layout_.segment_lengths_um[j];
    out.col(static_cast<Eigen::Index>(j)) =
        eig(segments_[j]->getWorldTransform() * btVector3(-half, 0, 0));
  }
  const double half = 0.5 * layout_.segment_lengths_um.back();
  out.col(static_cast<Eigen::Index>(k)) =
      eig(segments_.back()->getWorldTransform() * btVector3(half, 0, 0));
  return out;
}

std::vector<Quat> CapsuleChain::node_rotations() const {
  std::vector<Quat> out;
  for (std::size_t j = 0; j < rest_node_rotations_.size(); ++j) {
    const std::size_t s = std::min(j, segments_.size() - 1);
    const Quat now = eig(segments_[s]->getWorldTransform().getRotation());
    out.push_back(
        (now * rest_segment_rotations_[s].conjugate() * rest_node_rotations_[j]).normalized());
  }
  return out;
}

double CapsuleChain::spring_energy() const {
  double energy = 0.0;
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    joints_[j]->calculateTransforms();
    const int i = static_cast<int>(j);
    const double kt = layout_.torsion_stiffness(i), kb = layout_.bending_stiffness(i);
    const double x = joints_[j]->getAngle(0), y = joints_[j]->getAngle(1),
                 z = joints_[j]->getAngle(2);
    energy += 0.5 * (kt * x * x + kb * (y * y + z * z));
  }
  return energy;
}

double CapsuleChain::physical_kinetic_energy() const {
  double energy = 0.0;
  for (const auto& s : segments_) {
    const btVector3 v = s->getLinearVelocity(), w = s->getAngularVelocity();
    const btVector3 local_w = s->getWorldTransform().getBasis().transpose() * w;
    const btVector3 inertia = s->getLocalInertia();
    energy +=
        0.5 * (v.length2() / s->getInvMass() + local_w.x() * local_w.x() * inertia.x() +
               local_w.y() * local_w.y() * inertia.y() + local_w.z() * local_w.z() * inertia.z());
  }
  return energy / mass_scale_;
}

}  // namespace filosim::rigid
