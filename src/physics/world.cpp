// world.cpp: the physics world over ODE: init reference counting, bodies, geoms, joints,
// collision with per-pair materials, stepping with a per-world random state, divergence checks,
// scene export and state hashing.
#include "playful/physics/world.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <sstream>

namespace playful::physics {

// the joint angle cache, the state hash and the checkpoints read ODE's reals as doubles
static_assert(sizeof(dReal) == sizeof(double), "playful needs ODE built in double precision");

namespace {

// ode's init and close are process-wide: count the live worlds
std::mutex ode_mutex;
int ode_users = 0;

void acquire_ode() {
  std::lock_guard<std::mutex> lock(ode_mutex);
  if (ode_users++ == 0) dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
}

void release_ode() {
  std::lock_guard<std::mutex> lock(ode_mutex);
  if (--ode_users == 0) dCloseODE();
}

// an inclusive range check with the project's message format
void check_range(const std::string& name, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))
    throw InputError(name + ": " + format_real(v) + " is out of range [" + format_real(lo) + ", " +
                     format_real(hi) + "]");
}

// a check that v > lo (open at the bottom) and v <= hi
void check_open_range(const std::string& name, double v, double lo, double hi) {
  if (!(v > lo && v <= hi))
    throw InputError(name + ": " + format_real(v) + " is out of range (" + format_real(lo) + ", " +
                     format_real(hi) + "]");
}

void to_ode(const Mat3& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m[static_cast<std::size_t>(i * 3 + j)];
    r[i * 4 + 3] = 0;
  }
}

Mat3 from_ode(const dReal* r) {
  Mat3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[static_cast<std::size_t>(i * 3 + j)] = r[i * 4 + j];
  return m;
}

Vec3 vec(const dReal* v) { return {v[0], v[1], v[2]}; }

void check_shape(const Shape& s, const std::string& what) {
  switch (s.kind) {
    case ShapeKind::box:
      for (double side : s.size) check_open_range(what + ".size", side, 0, 1e6);
      break;
    case ShapeKind::sphere:
      check_open_range(what + ".radius", s.size[0], 0, 1e6);
      break;
    case ShapeKind::capsule:
    case ShapeKind::cylinder:
      check_open_range(what + ".radius", s.size[0], 0, 1e6);
      check_open_range(what + ".length", s.size[1], 0, 1e6);
      break;
    case ShapeKind::plane:
      throw InputError(what + ": a plane cannot be a body or obstacle shape (use add_ground)");
  }
}

// fnv-1a 64 over raw bytes
void fnv(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
}

double norm(const dReal* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

bool finite(const dReal* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// configuration

void WorldConfig::validate() const {
  check_range("world.gravity", gravity, 0, 100);
  check_range("world.step", step, 1e-4, 0.1);
  check_range("world.erp", erp, 0, 1);
  check_range("world.cfm", cfm, 0, 1);
  check_range("world.quick_iterations", quick_iterations, 1, 1000);
  check_range("world.quick_relaxation", quick_relaxation, 1e-3, 1.999);
  check_range("world.max_contacts", max_contacts, 1, 64);
  check_open_range("world.max_speed", max_speed, 0, 1e9);
  check_open_range("world.max_angular_speed", max_angular_speed, 0, 1e9);
}

void WorldConfig::bind(ParamTable& table, const std::string& prefix) {
  table.real(prefix + ".gravity", gravity, 0, 100, "m/s^2", "downward gravitational acceleration");
  table.real(prefix + ".step", step, 1e-4, 0.1, "s", "physics step size");
  table.real(prefix + ".erp", erp, 0, 1, "-", "global error reduction parameter of the joints");
  table.real(prefix + ".cfm", cfm, 0, 1, "-", "global constraint force mixing (softness)");
  table.choice(prefix + ".stepper", stepper, {{"step", Stepper::step}, {"quick", Stepper::quick}},
               "ODE stepper: exact dense step or iterative quick step");
  table.integer(prefix + ".quick_iterations", quick_iterations, 1, 1000, "-",
                "solver sweeps per quick step");
  table.real(prefix + ".quick_relaxation", quick_relaxation, 1e-3, 1.999, "-",
             "successive over-relaxation factor of the quick step's sweeps");
  table.integer(prefix + ".max_contacts", max_contacts, 1, 64, "-",
                "contact points per colliding pair of shapes");
  table.real(prefix + ".max_speed", max_speed, 1e-3, 1e9, "m/s",
             "a body faster than this counts as diverged");
  table.real(prefix + ".max_angular_speed", max_angular_speed, 1e-3, 1e9, "rad/s",
             "a body spinning faster than this counts as diverged");
}

void Material::validate() const {
  check_range("material.friction", friction, 0, 100);
  check_open_range("material.stiffness", stiffness, 0, 1e9);
  check_range("material.damping", damping, 0, 1e9);
  check_range("material.bounce", bounce, 0, 1);
  check_range("material.slip", slip, 0, 1);
}

void Material::bind(ParamTable& table, const std::string& prefix) {
  table.real(prefix + ".friction", friction, 0, 100, "-", "Coulomb friction coefficient");
  table.real(prefix + ".stiffness", stiffness, 1e-6, 1e9, "N/m", "contact spring stiffness");
  table.real(prefix + ".damping", damping, 0, 1e9, "N s/m", "contact damping");
  table.real(prefix + ".bounce", bounce, 0, 1, "-", "restitution of contacts");
  table.real(prefix + ".slip", slip, 0, 1, "m/(N s)", "force-dependent slip of contacts");
}

Material combine(const Material& a, const Material& b) {
  // springs and dampers in series: 1/k = 1/k1 + 1/k2
  auto series = [](double x, double y) { return x + y > 0 ? x * y / (x + y) : 0.0; };
  Material m;
  m.friction = std::sqrt(a.friction * b.friction);
  m.stiffness = series(a.stiffness, b.stiffness);
  m.damping = series(a.damping, b.damping);
  m.bounce = std::max(a.bounce, b.bounce);
  m.slip = a.slip + b.slip;
  return m;
}

// ---------------------------------------------------------------------------------------------
// bodies

Vec3 Body::position() const { return vec(dBodyGetPosition(id_)); }

Pose Body::pose() const { return {vec(dBodyGetPosition(id_)), from_ode(dBodyGetRotation(id_))}; }

Vec3 Body::linear_velocity() const { return vec(dBodyGetLinearVel(id_)); }

Vec3 Body::angular_velocity() const { return vec(dBodyGetAngularVel(id_)); }

double Body::mass() const {
  dMass m;
  dBodyGetMass(id_, &m);
  return m.mass;
}

void Body::set_pose(const Pose& pose) {
  dMatrix3 r;
  to_ode(pose.rotation, r);
  dBodySetPosition(id_, pose.position[0], pose.position[1], pose.position[2]);
  dBodySetRotation(id_, r);
}

void Body::set_velocity(const Vec3& linear, const Vec3& angular) {
  dBodySetLinearVel(id_, linear[0], linear[1], linear[2]);
  dBodySetAngularVel(id_, angular[0], angular[1], angular[2]);
}

void Body::add_force(const Vec3& f) { dBodyAddForce(id_, f[0], f[1], f[2]); }

void Body::add_torque(const Vec3& t) { dBodyAddTorque(id_, t[0], t[1], t[2]); }

Vec3 Body::to_world(const Vec3& local) const {
  dVector3 r;
  dBodyGetRelPointPos(id_, local[0], local[1], local[2], r);
  return vec(r);
}

// ---------------------------------------------------------------------------------------------
// joints

double Joint::position(int axis) const {
  switch (kind_) {
    case JointKind::hinge: {
      // the angle depends only on the two bodies' orientations (axis and reference are fixed at
      // creation): recompute it only when one of them has changed
      double key[8] = {};
      std::memcpy(key, dBodyGetQuaternion(bodies_[0]), 4 * sizeof(double));
      if (bodies_[1]) std::memcpy(key + 4, dBodyGetQuaternion(bodies_[1]), 4 * sizeof(double));
      if (std::memcmp(key, hinge_key_, sizeof key) != 0) {
        std::memcpy(hinge_key_, key, sizeof key);
        hinge_angle_ = dJointGetHingeAngle(id_);
      }
      return hinge_angle_;
    }
    case JointKind::universal:
      return axis == 0 ? dJointGetUniversalAngle1(id_) : dJointGetUniversalAngle2(id_);
    case JointKind::slider:
      return dJointGetSliderPosition(id_);
    default:
      throw std::invalid_argument("joint position: ball and fixed joints have none");
  }
}

double Joint::velocity(int axis) const {
  switch (kind_) {
    case JointKind::hinge:
      return dJointGetHingeAngleRate(id_);
    case JointKind::universal:
      return axis == 0 ? dJointGetUniversalAngle1Rate(id_) : dJointGetUniversalAngle2Rate(id_);
    case JointKind::slider:
      return dJointGetSliderPositionRate(id_);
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
  set_param(id_, kind_, axis, dParamVel, velocity);
  set_param(id_, kind_, axis, dParamFMax, max_force);
}

void Joint::add_effort(int axis, double effort) {
  switch (kind_) {
    case JointKind::hinge:
      dJointAddHingeTorque(id_, effort);
      break;
    case JointKind::universal:
      if (axis == 0)
        dJointAddUniversalTorques(id_, effort, 0);
      else
        dJointAddUniversalTorques(id_, 0, effort);
      break;
    case JointKind::slider:
      dJointAddSliderForce(id_, effort);
      break;
    default:
      throw std::invalid_argument("joint effort: ball and fixed joints have no axis");
  }
}

namespace {
// a body's moment of inertia about the line through `point` along the unit vector `axis`
double inertia_about(dBodyID b, const dVector3 point, const dVector3 axis) {
  dMass m;
  dBodyGetMass(b, &m);
  // the body-frame tensor turned into the world frame along the axis: a' R I R^T a
  const dReal* r = dBodyGetRotation(b);
  dVector3 local;
  dMultiply1_331(local, r, axis);
  double about_centre = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) about_centre += local[i] * m.I[i * 4 + j] * local[j];
  // parallel axes: the centre's squared distance from the line
  const dReal* c = dBodyGetPosition(b);
  const double d[3] = {c[0] - point[0], c[1] - point[1], c[2] - point[2]};
  const double along = d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2];
  const double dist2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - along * along;
  return about_centre + m.mass * std::max(0.0, dist2);
}
}  // namespace

double Joint::axis_inertia(int axis) const {
  // the two bodies' resistance to relative motion on the axis, in series (the world is rigid)
  dVector3 a{0, 0, 0, 0};
  dVector3 p{0, 0, 0, 0};
  switch (kind_) {
    case JointKind::hinge:
      dJointGetHingeAxis(id_, a);
      dJointGetHingeAnchor(id_, p);
      break;
    case JointKind::universal:
      if (axis == 0)
        dJointGetUniversalAxis1(id_, a);
      else
        dJointGetUniversalAxis2(id_, a);
      dJointGetUniversalAnchor(id_, p);
      break;
    case JointKind::slider:
      dJointGetSliderAxis(id_, a);
      break;
    default:
      throw std::invalid_argument("joint inertia: ball and fixed joints have no axis");
  }
  double inverse = 0;
  for (int i = 0; i < 2; ++i) {
    dBodyID b = dJointGetBody(id_, i);
    if (!b) continue;
    if (kind_ == JointKind::slider) {
      dMass m;
      dBodyGetMass(b, &m);
      inverse += 1.0 / m.mass;
    } else {
      inverse += 1.0 / inertia_about(b, p, a);
    }
  }
  return inverse > 0 ? 1.0 / inverse : std::numeric_limits<double>::infinity();
}

void Joint::set_limits(int axis, double lo, double hi) {
  // ode ignores a low stop above the high one: set them in an order that is always valid
  set_param(id_, kind_, axis, dParamLoStop, -dInfinity);
  set_param(id_, kind_, axis, dParamHiStop, hi);
  set_param(id_, kind_, axis, dParamLoStop, lo);
}

// ---------------------------------------------------------------------------------------------
// the world

/// What the world knows about each geom, found through dGeomGetData: its spec and its handle.
struct World::GeomInfo {
  GeomSpec spec;           ///< as added (shape kind plane for the ground)
  dxGeom* geom = nullptr;  ///< ode handle
};

/// Where a new geom goes: centred on a body (its main shape), fixed to a body at spec.offset, or
/// at spec.offset in the world (the ground plane has no pose).
enum class World::Mount { body_centre, body_offset, world };

World::World(const WorldConfig& config, std::uint64_t seed) : cfg_(config) {
  cfg_.validate();
  acquire_ode();
  world_ = dWorldCreate();
  // simple spaces: their collide allocates nothing (the hash space grows a vector every call), and
  // the quadratic bounding-box test is cheap for the few tens of geoms of a robot. The ground and
  // the static obstacles have a space of their own, collided only against the bounding box of the
  // dynamic space: the sublevel makes dSpaceCollide2 treat the dynamic space as one geom
  space_ = dSimpleSpaceCreate(nullptr);
  static_space_ = dSimpleSpaceCreate(nullptr);
  dSpaceSetSublevel(static_space_, 1);
  contacts_ = dJointGroupCreate(0);
  dWorldSetGravity(world_, 0, 0, -cfg_.gravity);
  dWorldSetERP(world_, cfg_.erp);
  dWorldSetCFM(world_, cfg_.cfm);
  dWorldSetQuickStepNumIterations(world_, cfg_.quick_iterations);
  dWorldSetQuickStepW(world_, cfg_.quick_relaxation);
  dWorldSetAutoDisableFlag(world_, 0);
  rand_state_ = static_cast<unsigned long>(seed);
  contact_buffer_.resize(static_cast<std::size_t>(cfg_.max_contacts) * sizeof(dContact));
}

World::~World() {
  servos_.clear();
  joints_.clear();
  bodies_.clear();
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);
  dSpaceDestroy(static_space_);
  dWorldDestroy(world_);
  geoms_.clear();
  release_ode();
}

World::GeomInfo& World::info_of(dxGeom* g) { return *static_cast<GeomInfo*>(dGeomGetData(g)); }

namespace {

// a geom of `shape` in `space`
dGeomID make_geom(const Shape& shape, dSpaceID space) {
  switch (shape.kind) {
    case ShapeKind::box:
      return dCreateBox(space, shape.size[0], shape.size[1], shape.size[2]);
    case ShapeKind::sphere:
      return dCreateSphere(space, shape.size[0]);
    case ShapeKind::capsule:
      return dCreateCapsule(space, shape.size[0], shape.size[1]);
    case ShapeKind::cylinder:
      return dCreateCylinder(space, shape.size[0], shape.size[1]);
    case ShapeKind::plane:
      return dCreatePlane(space, 0, 0, 1, 0);
  }
  throw InputError("shape: unknown kind");
}

// checks a spec's shape and surface before anything is built
void check_geom(const GeomSpec& spec, const std::string& what) {
  check_shape(spec.shape, what + ".shape");
  spec.material.validate();
}

}  // namespace

void World::create_geom(const GeomSpec& spec, dxBody* body, Mount mount) {
  // the bodies' geoms share one space, the ground and the static obstacles another
  auto info = std::make_unique<GeomInfo>(GeomInfo{spec, nullptr});
  dGeomID g = make_geom(spec.shape, body ? space_ : static_space_);
  info->geom = g;
  // collision filter bits (none when it does not collide)
  dGeomSetCategoryBits(g, spec.collides ? spec.category : 0u);
  dGeomSetCollideBits(g, spec.collides ? spec.mask : 0u);
  if (body) dGeomSetBody(g, body);
  const Vec3& p = spec.offset.position;
  dMatrix3 r;
  to_ode(spec.offset.rotation, r);
  if (mount == Mount::body_offset) {
    dGeomSetOffsetPosition(g, p[0], p[1], p[2]);
    dGeomSetOffsetRotation(g, r);
  } else if (mount == Mount::world && spec.shape.kind != ShapeKind::plane) {
    dGeomSetPosition(g, p[0], p[1], p[2]);
    dGeomSetRotation(g, r);
  }
  dGeomSetData(g, info.get());
  geoms_.push_back(std::move(info));
}

void World::add_ground(const Material& material) {
  material.validate();
  GeomSpec ground;
  ground.shape = {ShapeKind::plane, {0, 0, 0}};
  ground.material = material;
  ground.visible = false;
  ground.category = category::ground;
  ground.mask = category::all;
  create_geom(ground, nullptr, Mount::world);
  has_ground_ = true;
}

Body& World::add_body(const BodySpec& spec) {
  const std::string what = "body '" + spec.name + "'";
  check_geom(spec.geom, what + ".geom");
  check_open_range(what + ".mass", spec.mass, 0, 1e9);
  if (spec.geom.offset.position != Vec3{0, 0, 0} || spec.geom.offset.rotation != kIdentity3)
    throw InputError(what +
                     ".geom.offset: a body's main shape is centred on it (add_geom adds "
                     "a shape at an offset)");

  // body with the mass spread over its main shape
  dBodyID b = dBodyCreate(world_);
  dMass m;
  const Vec3& s = spec.geom.shape.size;
  switch (spec.geom.shape.kind) {
    case ShapeKind::box:
      dMassSetBoxTotal(&m, spec.mass, s[0], s[1], s[2]);
      break;
    case ShapeKind::sphere:
      dMassSetSphereTotal(&m, spec.mass, s[0]);
      break;
    case ShapeKind::capsule:
      dMassSetCapsuleTotal(&m, spec.mass, 3, s[0], s[1]);
      break;
    default:
      dMassSetCylinderTotal(&m, spec.mass, 3, s[0], s[1]);
      break;
  }
  dBodySetMass(b, &m);
  auto body = std::unique_ptr<Body>(new Body(b, spec.name));
  body->set_pose(spec.pose);
  create_geom(spec.geom, b, Mount::body_centre);
  bodies_.push_back(std::move(body));
  return *bodies_.back();
}

void World::add_geom(Body& body, const GeomSpec& spec) {
  check_geom(spec, "geom on '" + body.name() + "'");
  create_geom(spec, body.id(), Mount::body_offset);
}

void World::add_static(const GeomSpec& spec) {
  check_geom(spec, "static geom");
  create_geom(spec, nullptr, Mount::world);
}

Joint& World::add_hinge(Body& a, Body* b, const Vec3& anchor, const Vec3& axis) {
  dJointID j = dJointCreateHinge(world_, nullptr);
  dJointAttach(j, a.id(), b ? b->id() : nullptr);
  dJointSetHingeAnchor(j, anchor[0], anchor[1], anchor[2]);
  dJointSetHingeAxis(j, axis[0], axis[1], axis[2]);
  joints_.push_back(
      std::unique_ptr<Joint>(new Joint(j, JointKind::hinge, a.id(), b ? b->id() : nullptr)));
  return *joints_.back();
}

Joint& World::add_universal(Body& a, Body* b, const Vec3& anchor, const Vec3& axis1,
                            const Vec3& axis2) {
  dJointID j = dJointCreateUniversal(world_, nullptr);
  dJointAttach(j, a.id(), b ? b->id() : nullptr);
  dJointSetUniversalAnchor(j, anchor[0], anchor[1], anchor[2]);
  dJointSetUniversalAxis1(j, axis1[0], axis1[1], axis1[2]);
  dJointSetUniversalAxis2(j, axis2[0], axis2[1], axis2[2]);
  joints_.push_back(std::unique_ptr<Joint>(new Joint(j, JointKind::universal)));
  return *joints_.back();
}

Joint& World::add_slider(Body& a, Body* b, const Vec3& axis) {
  dJointID j = dJointCreateSlider(world_, nullptr);
  dJointAttach(j, a.id(), b ? b->id() : nullptr);
  dJointSetSliderAxis(j, axis[0], axis[1], axis[2]);
  joints_.push_back(std::unique_ptr<Joint>(new Joint(j, JointKind::slider)));
  return *joints_.back();
}

Joint& World::add_ball(Body& a, Body* b, const Vec3& anchor) {
  dJointID j = dJointCreateBall(world_, nullptr);
  dJointAttach(j, a.id(), b ? b->id() : nullptr);
  dJointSetBallAnchor(j, anchor[0], anchor[1], anchor[2]);
  joints_.push_back(std::unique_ptr<Joint>(new Joint(j, JointKind::ball)));
  return *joints_.back();
}

Joint& World::add_fixed(Body& a, Body* b) {
  dJointID j = dJointCreateFixed(world_, nullptr);
  dJointAttach(j, a.id(), b ? b->id() : nullptr);
  dJointSetFixed(j);
  joints_.push_back(std::unique_ptr<Joint>(new Joint(j, JointKind::fixed)));
  return *joints_.back();
}

void World::remove_joint(Joint& joint) {
  auto it = std::find_if(joints_.begin(), joints_.end(),
                         [&](const std::unique_ptr<Joint>& p) { return p.get() == &joint; });
  if (it == joints_.end()) throw std::invalid_argument("remove_joint: not a joint of this world");
  for (const auto& s : servos_)
    if (&s->joint() == &joint)
      throw std::invalid_argument("remove_joint: a servo still drives this joint");
  dJointDestroy(joint.id());
  joints_.erase(it);
}

Servo& World::add_servo(Joint& joint, int axis, const ServoConfig& config) {
  config.validate();
  const int axes = joint.kind() == JointKind::universal                                      ? 2
                   : (joint.kind() == JointKind::hinge || joint.kind() == JointKind::slider) ? 1
                                                                                             : 0;
  if (axis < 0 || axis >= axes)
    throw std::invalid_argument("add_servo: axis " + std::to_string(axis) +
                                " does not exist on this joint");
  servos_.push_back(std::unique_ptr<Servo>(new Servo(joint, axis, config, cfg_.step)));
  return *servos_.back();
}

void World::ignore_collision(const Body& a, const Body& b) {
  ignored_.emplace_back(a.id(), b.id());
}

void World::near_callback(void* data, dxGeom* a, dxGeom* b) {
  // a static geom near the dynamic space: collide it with each dynamic geom
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    dSpaceCollide2(a, b, data, &World::near_callback);
    return;
  }
  static_cast<World*>(data)->collide(a, b);
}

void World::collide(dxGeom* a, dxGeom* b) {
  const GeomInfo& ia = info_of(a);
  const GeomInfo& ib = info_of(b);

  // filters: collision flags, categories both ways, same body, joined, ignored
  if (!ia.spec.collides || !ib.spec.collides) return;
  if (!(ia.spec.mask & ib.spec.category) || !(ib.spec.mask & ia.spec.category)) return;
  dBodyID ba = dGeomGetBody(a);
  dBodyID bb = dGeomGetBody(b);
  if (ba == bb) return;
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  for (const auto& [p, q] : ignored_)
    if ((p == ba && q == bb) || (p == bb && q == ba)) return;

  // contact points into the preallocated buffer
  auto* contact = reinterpret_cast<dContact*>(contact_buffer_.data());
  const int n = dCollide(a, b, cfg_.max_contacts, &contact[0].geom, sizeof(dContact));
  if (n <= 0) return;

  // the pair's surface: springs and dampers turned into erp and cfm for this step size
  const Material m = combine(ia.spec.material, ib.spec.material);
  const double h = cfg_.step;
  const double denom = h * m.stiffness + m.damping;
  int mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
  if (m.bounce > 0) mode |= dContactBounce;
  if (m.slip > 0) mode |= dContactSlip1 | dContactSlip2;
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& s = contact[i].surface;
    s.mode = mode;
    s.mu = m.friction;
    s.soft_erp = h * m.stiffness / denom;
    s.soft_cfm = 1.0 / denom;
    s.bounce = m.bounce;
    s.bounce_vel = 0.01;
    s.slip1 = m.slip;
    s.slip2 = m.slip;
    dJointID c = dJointCreateContact(world_, contacts_, &contact[i]);
    dJointAttach(c, ba, bb);
  }
  last_contacts_ += n;
}

void World::add_step_hook(std::function<void()> hook) { hooks_.push_back(std::move(hook)); }

void World::step() {
  // this world's random state (ode's is global) in, for the solver's constraint shuffling
  dRandSetSeed(rand_state_);

  // servos
  for (const auto& s : servos_) s->update();
  for (const auto& hook : hooks_) hook();

  // collision and contacts
  last_contacts_ = 0;
  dSpaceCollide(space_, this, &World::near_callback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(static_space_), reinterpret_cast<dGeomID>(space_), this,
                 &World::near_callback);

  // integration
  if (cfg_.stepper == Stepper::step)
    dWorldStep(world_, cfg_.step);
  else
    dWorldQuickStep(world_, cfg_.step);
  dJointGroupEmpty(contacts_);
  rand_state_ = dRandGetSeed();
  time_ += cfg_.step;
  ++steps_;

  // divergence
  check_divergence();
}

void World::check_divergence() const {
  for (const auto& body : bodies_) {
    dBodyID b = body->id();
    const dReal* p = dBodyGetPosition(b);
    const dReal* r = dBodyGetRotation(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    const bool ok_values = finite(p, 3) && finite(r, 12) && finite(v, 3) && finite(w, 3);
    const double speed = ok_values ? norm(v) : 0;
    const double spin = ok_values ? norm(w) : 0;
    if (ok_values && speed <= cfg_.max_speed && spin <= cfg_.max_angular_speed) continue;

    // the message names the body, the time and what went wrong
    std::ostringstream os;
    os << "body '" << body->name() << "' diverged at t = " << time_ << " s: ";
    if (!ok_values)
      os << "its state is not finite";
    else if (speed > cfg_.max_speed)
      os << "linear speed " << speed << " m/s exceeds world.max_speed " << cfg_.max_speed;
    else
      os << "angular speed " << spin << " rad/s exceeds world.max_angular_speed "
         << cfg_.max_angular_speed;
    throw DivergenceError(os.str(), time_, body->name());
  }
}

void World::export_scene(Scene& scene) const {
  for (const auto& g : geoms_) {
    if (!g->spec.visible || g->spec.shape.kind == ShapeKind::plane) continue;
    SceneShape s;
    s.kind = g->spec.shape.kind;
    s.size = g->spec.shape.size;
    s.pose.position = vec(dGeomGetPosition(g->geom));
    s.pose.rotation = from_ode(dGeomGetRotation(g->geom));
    s.colour = g->spec.colour;
    s.group = g->spec.group;
    scene.shapes.push_back(s);
  }
  scene.has_ground = has_ground_;
}

std::uint64_t World::state_hash() const {
  std::uint64_t h = 14695981039346656037ull;
  for (const auto& body : bodies_) {
    dBodyID b = body->id();
    const dReal* r = dBodyGetRotation(b);
    fnv(h, dBodyGetPosition(b), 3 * sizeof(dReal));
    for (int i = 0; i < 3; ++i) fnv(h, r + 4 * i, 3 * sizeof(dReal));
    fnv(h, dBodyGetLinearVel(b), 3 * sizeof(dReal));
    fnv(h, dBodyGetAngularVel(b), 3 * sizeof(dReal));
  }
  return h;
}

// ---------------------------------------------------------------------------------------------
// checkpoints

WorldState World::state() const {
  WorldState s;
  s.time = time_;
  s.steps = steps_;
  s.rand_state = rand_state_;
  // bodies: position, ode's own quaternion and rotation matrix, velocities
  for (const auto& body : bodies_) {
    dBodyID b = body->id();
    BodyState bs;
    bs.name = body->name();
    std::copy_n(dBodyGetPosition(b), 3, bs.position.begin());
    std::copy_n(dBodyGetQuaternion(b), 4, bs.quaternion.begin());
    std::copy_n(dBodyGetRotation(b), 12, bs.rotation.begin());
    std::copy_n(dBodyGetLinearVel(b), 3, bs.linear_velocity.begin());
    std::copy_n(dBodyGetAngularVel(b), 3, bs.angular_velocity.begin());
    s.bodies.push_back(std::move(bs));
  }
  for (const auto& servo : servos_) s.servo_targets.push_back(servo->target());
  // the spaces' geom order decides the order of collisions and so of the contact rows: the
  // dynamic space's, then the static space's
  for (dxSpace* space : {space_, static_space_}) {
    const int count = dSpaceGetNumGeoms(space);
    for (int i = 0; i < count; ++i) {
      dGeomID g = dSpaceGetGeom(space, i);
      const auto it =
          std::find_if(geoms_.begin(), geoms_.end(),
                       [g](const std::unique_ptr<GeomInfo>& info) { return info->geom == g; });
      s.geom_order.push_back(static_cast<int>(it - geoms_.begin()));
    }
  }
  return s;
}

void World::restore(const WorldState& s) {
  // check everything before changing anything
  auto fail = [](const std::string& what) { throw InputError("world state: " + what); };
  if (s.bodies.size() != bodies_.size())
    fail(std::to_string(s.bodies.size()) + " bodies, the world has " +
         std::to_string(bodies_.size()));
  if (s.servo_targets.size() != servos_.size())
    fail(std::to_string(s.servo_targets.size()) + " servo targets, the world has " +
         std::to_string(servos_.size()) + " servos");
  if (s.geom_order.size() != geoms_.size())
    fail(std::to_string(s.geom_order.size()) + " geoms, the world has " +
         std::to_string(geoms_.size()));
  std::vector<char> seen(geoms_.size(), 0);
  for (int i : s.geom_order) {
    if (i < 0 || static_cast<std::size_t>(i) >= geoms_.size() || seen[static_cast<std::size_t>(i)])
      fail("geom order is not a permutation");
    seen[static_cast<std::size_t>(i)] = 1;
  }
  if (!(std::isfinite(s.time) && s.time >= 0))
    fail("time " + format_real(s.time) + " is not finite and >= 0");
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const BodyState& b = s.bodies[i];
    if (b.name != bodies_[i]->name())
      fail("body " + std::to_string(i) + " is '" + b.name + "', the world's is '" +
           bodies_[i]->name() + "'");
    if (!finite(b.position.data(), 3) || !finite(b.quaternion.data(), 4) ||
        !finite(b.rotation.data(), 12) || !finite(b.linear_velocity.data(), 3) ||
        !finite(b.angular_velocity.data(), 3))
      fail("body '" + b.name + "' has a value that is not finite");
    const double qq = b.quaternion[0] * b.quaternion[0] + b.quaternion[1] * b.quaternion[1] +
                      b.quaternion[2] * b.quaternion[2] + b.quaternion[3] * b.quaternion[3];
    if (std::abs(qq - 1) > 1e-6)
      fail("body '" + b.name + "' has a quaternion that is not of unit length");
  }
  for (double t : s.servo_targets)
    if (!(t >= -1 && t <= 1)) fail("servo target " + format_real(t) + " is not in [-1, 1]");

  // bodies: the setters move the geoms; then ode's quaternion and matrix are overwritten exactly
  // (dBodySetQuaternion normalises again, which may change the last bit)
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const BodyState& b = s.bodies[i];
    dBodyID id = bodies_[i]->id();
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
  for (std::size_t i = 0; i < servos_.size(); ++i) servos_[i]->set_target(s.servo_targets[i]);
  // the spaces' order: re-adding puts a geom first, so re-add from the last to the first
  for (auto it = s.geom_order.rbegin(); it != s.geom_order.rend(); ++it) {
    dGeomID g = geoms_[static_cast<std::size_t>(*it)]->geom;
    dSpaceID space = dGeomGetSpace(g);
    dSpaceRemove(space, g);
    dSpaceAdd(space, g);
  }
  time_ = s.time;
  steps_ = s.steps;
  rand_state_ = static_cast<unsigned long>(s.rand_state);
}

}  // namespace playful::physics
