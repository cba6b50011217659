// joint.cpp: joints and the servos on them: angle and rate reads (a hinge's angle cached per
// pose), motors, efforts, stops and the inertia an axis moves, and the World's joint builders.
#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "world_ode.hpp"

namespace playful::physics {

double Joint::position(int axis) const {
  const OdeJoint& j = ode_joint(*this);
  switch (kind_) {
    case JointKind::hinge: {
      // the angle depends only on the two bodies' orientations (axis and reference are fixed at
      // creation): recompute it only when one of them has changed
      double key[8] = {};
      std::memcpy(key, dBodyGetQuaternion(j.bodies[0]), 4 * sizeof(double));
      if (j.bodies[1]) std::memcpy(key + 4, dBodyGetQuaternion(j.bodies[1]), 4 * sizeof(double));
      if (std::memcmp(key, j.hinge_key, sizeof key) != 0) {
        std::memcpy(j.hinge_key, key, sizeof key);
        j.hinge_angle = dJointGetHingeAngle(j.id);
      }
      return j.hinge_angle;
    }
    case JointKind::universal:
      return axis == 0 ? dJointGetUniversalAngle1(j.id) : dJointGetUniversalAngle2(j.id);
    case JointKind::slider:
      return dJointGetSliderPosition(j.id);
    default:
      throw std::invalid_argument("joint position: ball and fixed joints have none");
  }
}

double Joint::velocity(int axis) const {
  const dJointID id = ode_joint(*this).id;
  switch (kind_) {
    case JointKind::hinge:
      return dJointGetHingeAngleRate(id);
    case JointKind::universal:
      return axis == 0 ? dJointGetUniversalAngle1Rate(id) : dJointGetUniversalAngle2Rate(id);
    case JointKind::slider:
      return dJointGetSliderPositionRate(id);
    default:
      throw std::invalid_argument("joint velocity: ball and fixed joints have none");
  }
}

namespace {
// sets an ode joint parameter on an axis (the second axis' parameters are one group further)
void set_param(dJointID j, JointKind kind, int axis, int param, double value) {
  const int p = param + (axis == 1 ? dParamGroup : 0);
  switch (kind) {
    case JointKind::hinge:
      dJointSetHingeParam(j, p, value);
      break;
    case JointKind::universal:
      dJointSetUniversalParam(j, p, value);
      break;
    case JointKind::slider:
      dJointSetSliderParam(j, p, value);
      break;
    default:
      throw std::invalid_argument("joint parameter: ball and fixed joints have no axis");
  }
}
}  // namespace

void Joint::set_motor(int axis, double velocity, double max_force) {
  const dJointID id = ode_joint(*this).id;
  set_param(id, kind_, axis, dParamVel, velocity);
  set_param(id, kind_, axis, dParamFMax, max_force);
}

void Joint::add_effort(int axis, double effort) {
  const dJointID id = ode_joint(*this).id;
  switch (kind_) {
    case JointKind::hinge:
      dJointAddHingeTorque(id, effort);
      break;
    case JointKind::universal:
      if (axis == 0)
        dJointAddUniversalTorques(id, effort, 0);
      else
        dJointAddUniversalTorques(id, 0, effort);
      break;
    case JointKind::slider:
      dJointAddSliderForce(id, effort);
      break;
    default:
      throw std::invalid_argument("joint effort: ball and fixed joints have no axis");
  }
}

namespace {
// a body's moment of inertia about the line through `point` along the unit vector `axis`. Its
// tensor is diagonal in the body frame (one centred shape), so the quadratic form gives the bits
// of the sum over all nine entries, in any order
double inertia_about(dBodyID b, const Vec3& point, const Vec3& axis) {
  dMass m;
  dBodyGetMass(b, &m);
  // the body-frame tensor turned into the world frame along the axis: a' R I R' a
  const Vec3 local = rotate(transpose(from_ode(dBodyGetRotation(b))), axis);
  const double about_centre = quadratic_form(from_ode(m.I), local);
  // parallel axes: the centre's squared distance from the line
  const Vec3 d = sub(vec(dBodyGetPosition(b)), point);
  const double along = dot(d, axis);
  return about_centre + m.mass * std::max(0.0, dot(d, d) - along * along);
}
}  // namespace

double Joint::axis_inertia(int axis) const {
  const dJointID id = ode_joint(*this).id;
  // the two bodies' resistance to relative motion on the axis, in series (the world is rigid)
  dVector3 a{0, 0, 0, 0};
  dVector3 p{0, 0, 0, 0};
  switch (kind_) {
    case JointKind::hinge:
      dJointGetHingeAxis(id, a);
      dJointGetHingeAnchor(id, p);
      break;
    case JointKind::universal:
      if (axis == 0)
        dJointGetUniversalAxis1(id, a);
      else
        dJointGetUniversalAxis2(id, a);
      dJointGetUniversalAnchor(id, p);
      break;
    case JointKind::slider:
      dJointGetSliderAxis(id, a);
      break;
    default:
      throw std::invalid_argument("joint inertia: ball and fixed joints have no axis");
  }
  double inverse = 0;
  for (int i = 0; i < 2; ++i) {
    dBodyID b = dJointGetBody(id, i);
    if (!b) continue;
    if (kind_ == JointKind::slider) {
      dMass m;
      dBodyGetMass(b, &m);
      inverse += 1.0 / m.mass;
    } else {
      inverse += 1.0 / inertia_about(b, vec(p), vec(a));
    }
  }
  return inverse > 0 ? 1.0 / inverse : std::numeric_limits<double>::infinity();
}

void Joint::set_limits(int axis, double lo, double hi) {
  const dJointID id = ode_joint(*this).id;
  // ode ignores a low stop above the high one: set them in an order that is always valid
  set_param(id, kind_, axis, dParamLoStop, -dInfinity);
  set_param(id, kind_, axis, dParamHiStop, hi);
  set_param(id, kind_, axis, dParamLoStop, lo);
}

Joint& World::Impl::add_joint(dJointID joint, JointKind kind, const Body& a, const Body* b) {
  const dBodyID ba = ode_body(a);
  const dBodyID bb = b ? ode_body(*b) : nullptr;
  dJointAttach(joint, ba, bb);
  joints.push_back(std::make_unique<OdeJoint>(joint, kind, ba, bb));
  return *joints.back();
}

Joint& World::add_hinge(Body& a, Body* b, const Vec3& anchor, const Vec3& axis) {
  Joint& joint = impl_->add_joint(dJointCreateHinge(impl_->world, nullptr), JointKind::hinge, a, b);
  const dJointID j = ode_joint(joint).id;
  dJointSetHingeAnchor(j, anchor[0], anchor[1], anchor[2]);
  dJointSetHingeAxis(j, axis[0], axis[1], axis[2]);
  return joint;
}

Joint& World::add_universal(Body& a, Body* b, const Vec3& anchor, const Vec3& axis1,
                            const Vec3& axis2) {
  Joint& joint =
      impl_->add_joint(dJointCreateUniversal(impl_->world, nullptr), JointKind::universal, a, b);
  const dJointID j = ode_joint(joint).id;
  dJointSetUniversalAnchor(j, anchor[0], anchor[1], anchor[2]);
  dJointSetUniversalAxis1(j, axis1[0], axis1[1], axis1[2]);
  dJointSetUniversalAxis2(j, axis2[0], axis2[1], axis2[2]);
  return joint;
}

Joint& World::add_slider(Body& a, Body* b, const Vec3& axis) {
  Joint& joint =
      impl_->add_joint(dJointCreateSlider(impl_->world, nullptr), JointKind::slider, a, b);
  dJointSetSliderAxis(ode_joint(joint).id, axis[0], axis[1], axis[2]);
  return joint;
}

Joint& World::add_ball(Body& a, Body* b, const Vec3& anchor) {
  Joint& joint = impl_->add_joint(dJointCreateBall(impl_->world, nullptr), JointKind::ball, a, b);
  dJointSetBallAnchor(ode_joint(joint).id, anchor[0], anchor[1], anchor[2]);
  return joint;
}

Joint& World::add_fixed(Body& a, Body* b) {
  Joint& joint = impl_->add_joint(dJointCreateFixed(impl_->world, nullptr), JointKind::fixed, a, b);
  dJointSetFixed(ode_joint(joint).id);
  return joint;
}

void World::remove_joint(Joint& joint) {
  auto& joints = impl_->joints;
  auto it = std::find_if(joints.begin(), joints.end(),
                         [&](const std::unique_ptr<OdeJoint>& p) { return p.get() == &joint; });
  if (it == joints.end()) throw std::invalid_argument("remove_joint: not a joint of this world");
  for (const auto& s : impl_->servos)
    if (&s->joint() == &joint)
      throw std::invalid_argument("remove_joint: a servo still drives this joint");
  dJointDestroy(ode_joint(joint).id);
  joints.erase(it);
}

Servo& World::add_servo(Joint& joint, int axis, const ServoConfig& config) {
  config.validate();
  const int axes = joint.kind() == JointKind::universal                                      ? 2
                   : (joint.kind() == JointKind::hinge || joint.kind() == JointKind::slider) ? 1
                                                                                             : 0;
  if (axis < 0 || axis >= axes)
    throw std::invalid_argument("add_servo: axis " + std::to_string(axis) +
                                " does not exist on this joint");
  impl_->servos.push_back(
      std::unique_ptr<Servo>(new Servo(joint, axis, config, impl_->cfg.timestep)));
  return *impl_->servos.back();
}

}  // namespace playful::physics
