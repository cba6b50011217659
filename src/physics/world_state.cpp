// world_state.cpp: the World's state for checkpoints: a hash of the bodies' state, the exact
// state (bodies as ODE holds them, servo targets, ODE's random state, the collision spaces' geom
// order) and its checked restore.
#include <algorithm>
#include <cmath>
#include <string>

#include "world_ode.hpp"

namespace playful::physics {

namespace {

// fnv-1a 64 over raw bytes
void fnv(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
}

}  // namespace

std::uint64_t World::state_hash() const {
  std::uint64_t h = 14695981039346656037ull;
  for (const auto& body : impl_->bodies) {
    const dBodyID b = body->id;
    const dReal* r = dBodyGetRotation(b);
    fnv(h, dBodyGetPosition(b), 3 * sizeof(dReal));
    for (int i = 0; i < 3; ++i) fnv(h, r + 4 * i, 3 * sizeof(dReal));
    fnv(h, dBodyGetLinearVel(b), 3 * sizeof(dReal));
    fnv(h, dBodyGetAngularVel(b), 3 * sizeof(dReal));
  }
  return h;
}

WorldState World::state() const {
  const Impl& w = *impl_;
  WorldState s;
  s.time = w.time;
  s.steps = w.steps;
  s.rand_state = w.rand_state;
  // bodies: position, ode's own quaternion and rotation matrix, velocities
  for (const auto& body : w.bodies) {
    const dBodyID b = body->id;
    BodyState bs;
    bs.name = body->name();
    std::copy_n(dBodyGetPosition(b), 3, bs.position.begin());
    std::copy_n(dBodyGetQuaternion(b), 4, bs.quaternion.begin());
    std::copy_n(dBodyGetRotation(b), 12, bs.rotation.begin());
    std::copy_n(dBodyGetLinearVel(b), 3, bs.linear_velocity.begin());
    std::copy_n(dBodyGetAngularVel(b), 3, bs.angular_velocity.begin());
    s.bodies.push_back(std::move(bs));
  }
  for (const auto& servo : w.servos) s.servo_targets.push_back(servo->target());
  // the spaces' geom order decides the order of collisions and so of the contact rows: the
  // dynamic space's, then the static space's
  for (dSpaceID space : {w.space, w.static_space}) {
    const int count = dSpaceGetNumGeoms(space);
    for (int i = 0; i < count; ++i) {
      dGeomID g = dSpaceGetGeom(space, i);
      const auto it =
          std::find_if(w.geoms.begin(), w.geoms.end(),
                       [g](const std::unique_ptr<GeomInfo>& info) { return info->geom == g; });
      s.geom_order.push_back(static_cast<int>(it - w.geoms.begin()));
    }
  }
  return s;
}

void World::restore(const WorldState& s) {
  Impl& w = *impl_;
  const auto& bodies = w.bodies;
  const auto& servos = w.servos;
  const auto& geoms = w.geoms;
  // check everything before changing anything
  auto fail = [](const std::string& what) { throw InputError("world state: " + what); };
  if (w.faulted)
    fail("ODE failed inside this world's step at t = " + format_real(w.time) +
         " s, and it cannot take a state again (a new world can)");
  if (s.bodies.size() != bodies.size())
    fail(std::to_string(s.bodies.size()) + " bodies, the world has " +
         std::to_string(bodies.size()));
  if (s.servo_targets.size() != servos.size())
    fail(std::to_string(s.servo_targets.size()) + " servo targets, the world has " +
         std::to_string(servos.size()) + " servos");
  if (s.geom_order.size() != geoms.size())
    fail(std::to_string(s.geom_order.size()) + " geoms, the world has " +
         std::to_string(geoms.size()));
  std::vector<char> seen(geoms.size(), 0);
  for (int i : s.geom_order) {
    if (i < 0 || static_cast<std::size_t>(i) >= geoms.size() || seen[static_cast<std::size_t>(i)])
      fail("geom order is not a permutation");
    seen[static_cast<std::size_t>(i)] = 1;
  }
  if (!(std::isfinite(s.time) && s.time >= 0))
    fail("time " + format_real(s.time) + " is not finite and >= 0");
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const BodyState& b = s.bodies[i];
    if (b.name != bodies[i]->name())
      fail("body " + std::to_string(i) + " is '" + b.name + "', the world's is '" +
           bodies[i]->name() + "'");
    if (!finite(b.position.data(), 3) || !finite(b.quaternion.data(), 4) ||
        !finite(b.rotation.data(), 12) || !finite(b.linear_velocity.data(), 3) ||
        !finite(b.angular_velocity.data(), 3))
      fail("body '" + b.name + "' has a value that is not finite");
    const double qq = b.quaternion[0] * b.quaternion[0] + b.quaternion[1] * b.quaternion[1] +
                      b.quaternion[2] * b.quaternion[2] + b.quaternion[3] * b.quaternion[3];
    if (std::abs(qq - 1) > 1e-6)
      fail("body '" + b.name + "' has a quaternion that is not of unit length");
    // absurd values that are finite: far beyond any run, or faster than the world lets a body be
    for (double p : b.position)
      if (std::abs(p) > kMaxRestoredPosition)
        fail("body '" + b.name + "' is at " + format_real(p) + " m, beyond " +
             format_real(kMaxRestoredPosition) + " m from the origin");
    for (std::size_t k = 0; k < 12; ++k)
      if (k % 4 != 3 && std::abs(b.rotation[k]) > 1 + 1e-5)
        fail("body '" + b.name + "' has a rotation entry " + format_real(b.rotation[k]) +
             " beyond 1");
    const double speed = norm(b.linear_velocity);
    if (speed > w.cfg.max_speed)
      fail("body '" + b.name + "' has linear speed " + format_real(speed) +
           " m/s beyond world.max_speed " + format_real(w.cfg.max_speed));
    const double spin = norm(b.angular_velocity);
    if (spin > w.cfg.max_angular_speed)
      fail("body '" + b.name + "' has angular speed " + format_real(spin) +
           " rad/s beyond world.max_angular_speed " + format_real(w.cfg.max_angular_speed));
  }
  for (double t : s.servo_targets)
    if (!(t >= -1 && t <= 1)) fail("servo target " + format_real(t) + " is not in [-1, 1]");

  // bodies: the setters move the geoms; then ode's quaternion and matrix are overwritten exactly
  // (dBodySetQuaternion normalises again, which may change the last bit)
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const BodyState& b = s.bodies[i];
    const dBodyID id = bodies[i]->id;
    dBodySetPosition(id, b.position[0], b.position[1], b.position[2]);
    dQuaternion q = {b.quaternion[0], b.quaternion[1], b.quaternion[2], b.quaternion[3]};
    dBodySetQuaternion(id, q);
    std::copy_n(b.quaternion.begin(), 4, const_cast<dReal*>(dBodyGetQuaternion(id)));
    std::copy_n(b.rotation.begin(), 12, const_cast<dReal*>(dBodyGetRotation(id)));
    dBodySetLinearVel(id, b.linear_velocity[0], b.linear_velocity[1], b.linear_velocity[2]);
    dBodySetAngularVel(id, b.angular_velocity[0], b.angular_velocity[1], b.angular_velocity[2]);
    dBodySetForce(id, 0, 0, 0);
    dBodySetTorque(id, 0, 0, 0);
  }
  for (std::size_t i = 0; i < servos.size(); ++i) servos[i]->set_target(s.servo_targets[i]);
  // the spaces' order: re-adding puts a geom first, so re-add from the last to the first
  for (auto it = s.geom_order.rbegin(); it != s.geom_order.rend(); ++it) {
    dGeomID g = geoms[static_cast<std::size_t>(*it)]->geom;
    dSpaceID space = dGeomGetSpace(g);
    dSpaceRemove(space, g);
    dSpaceAdd(space, g);
  }
  w.time = s.time;
  w.steps = s.steps;
  w.rand_state = static_cast<unsigned long>(s.rand_state);
}

}  // namespace playful::physics
