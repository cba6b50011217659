// world.cpp: the physics world over ODE: init reference counting, configuration, bodies, the one
// path that makes geoms, collision with per-pair materials, stepping with a per-world random
// state, divergence checks and scene export. Joints and servos are in joint.cpp, the state and
// checkpoints in world_state.cpp, the ODE-facing declarations in world_ode.hpp.
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <new>
#include <sstream>

#include "world_ode.hpp"

namespace playful::physics {

namespace {

// ode's init and close are process-wide: count the live worlds
std::mutex ode_mutex;
int ode_users = 0;

// the ode objects of the worlds a fault left half way through a step, never destroyed
struct FaultedWorld {
  dWorldID world;
  dSpaceID space;
  dSpaceID static_space;
  dJointGroupID contacts;
  dThreadingImplementationID threading;
};
// on the heap and never freed, so that the handles stay reachable after static destructors run
// (LeakSanitizer looks at exit)
std::vector<FaultedWorld>& faulted_worlds() {
  static auto* worlds = new std::vector<FaultedWorld>;
  return *worlds;
}

// ode's message as one line, thrown: ode aborts when its error or debug handler returns
[[noreturn]] void throw_ode_fault(const char* kind, int number, const char* format, va_list args) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, args);
  std::string what = std::string("ODE ") + kind + " " + std::to_string(number) + ": " + text;
  std::replace(what.begin(), what.end(), '\n', ' ');
  throw OdeFault(what);
}

void on_ode_error(int number, const char* format, va_list args) {
  throw_ode_fault("error", number, format, args);
}

void on_ode_debug(int number, const char* format, va_list args) {
  throw_ode_fault("internal error", number, format, args);
}

void acquire_ode() {
  std::lock_guard<std::mutex> lock(ode_mutex);
  if (ode_users++ == 0) dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
  // the handlers are process-wide too, and stay after dCloseODE
  dSetErrorHandler(&on_ode_error);
  dSetDebugHandler(&on_ode_debug);
}

void release_ode() {
  std::lock_guard<std::mutex> lock(ode_mutex);
  if (--ode_users == 0) dCloseODE();
}

// a check that v > lo (open at the bottom) and v <= hi
void check_open_range(const std::string& name, double v, double lo, double hi) {
  if (!(v > lo && v <= hi))
    throw InputError(name + ": " + format_real(v) + " is out of range (" + format_real(lo) + ", " +
                     format_real(hi) + "]");
}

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

// checks a spec's shape and surface before anything is built
void check_geom(const GeomSpec& spec, const std::string& what) {
  check_shape(spec.shape, what + ".shape");
  spec.material.validate();
}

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

}  // namespace

// ---------------------------------------------------------------------------------------------
// configuration

void WorldConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void WorldConfig::bind(ParamTable& table, const std::string& prefix) {
  table.real(prefix + ".gravity", gravity, {0, 100}, "m/s^2",
             "downward gravitational acceleration");
  table.real(prefix + ".timestep", timestep, {1e-4, 0.1}, "s", "physics step size");
  table.renamed(prefix + ".step", prefix + ".timestep");
  table.real(prefix + ".erp", erp, {0, 1}, "-", "global error reduction parameter of the joints");
  table.real(prefix + ".cfm", cfm, {0, 1}, "-", "global constraint force mixing (softness)");
  table.choice(prefix + ".stepper", stepper, {{"step", Stepper::step}, {"quick", Stepper::quick}},
               "ODE stepper: exact dense step or iterative quick step");
  table.integer(prefix + ".quick_iterations", quick_iterations, {1, 1000}, "-",
                "solver sweeps per quick step");
  table.real(prefix + ".quick_relaxation", quick_relaxation, Range::open(0, 2), "-",
             "successive over-relaxation factor of the quick step's sweeps (1: Gauss-Seidel)");
  table.integer(prefix + ".max_contacts", max_contacts, {1, 64}, "-",
                "contact points per colliding pair of shapes");
  table.real(prefix + ".max_speed", max_speed, Range::positive(1e9), "m/s",
             "a body faster than this counts as diverged");
  table.real(prefix + ".max_angular_speed", max_angular_speed, Range::positive(1e9), "rad/s",
             "a body spinning faster than this counts as diverged");
  table.real(prefix + ".bounce_velocity", bounce_velocity, {0, 100}, "m/s",
             "slower contacts do not bounce");
  table.real(prefix + ".overlap_tolerance", overlap_tolerance, {0, 1}, "m",
             "shapes interpenetrating deeper than this at the start are an error");
  table.flag(prefix + ".allow_overlap", allow_overlap,
             "true: a start with interpenetrating shapes is a warning, not an error");
}

void Material::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void Material::bind(ParamTable& table, const std::string& prefix) {
  table.real(prefix + ".friction", friction, {0, 100}, "-", "Coulomb friction coefficient");
  table.real(prefix + ".stiffness", stiffness, Range::positive(1e9), "N/m",
             "contact spring stiffness");
  table.real(prefix + ".damping", damping, {0, 1e9}, "N s/m", "contact damping");
  table.real(prefix + ".bounce", bounce, {0, 1}, "-", "restitution of contacts");
  table.real(prefix + ".slip", slip, {0, 1}, "m/(N s)", "force-dependent slip of contacts");
  table.real(prefix + ".rolling", rolling, {0, 1}, "m",
             "rolling friction: the resisting torque is at most this x the normal force");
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
  m.rolling = a.rolling + b.rolling;
  return m;
}

// ---------------------------------------------------------------------------------------------
// bodies

Vec3 Body::position() const { return vec(dBodyGetPosition(ode_body(*this))); }

Pose Body::pose() const {
  const dBodyID b = ode_body(*this);
  return {vec(dBodyGetPosition(b)), from_ode(dBodyGetRotation(b))};
}

Vec3 Body::linear_velocity() const { return vec(dBodyGetLinearVel(ode_body(*this))); }

Vec3 Body::angular_velocity() const { return vec(dBodyGetAngularVel(ode_body(*this))); }

double Body::mass() const {
  dMass m;
  dBodyGetMass(ode_body(*this), &m);
  return m.mass;
}

void Body::set_pose(const Pose& pose) {
  const dBodyID b = ode_body(*this);
  dMatrix3 r;
  to_ode(pose.rotation, r);
  dBodySetPosition(b, pose.position[0], pose.position[1], pose.position[2]);
  dBodySetRotation(b, r);
}

void Body::set_velocity(const Vec3& linear, const Vec3& angular) {
  const dBodyID b = ode_body(*this);
  dBodySetLinearVel(b, linear[0], linear[1], linear[2]);
  dBodySetAngularVel(b, angular[0], angular[1], angular[2]);
}

void Body::add_force(const Vec3& f) { dBodyAddForce(ode_body(*this), f[0], f[1], f[2]); }

void Body::add_torque(const Vec3& t) { dBodyAddTorque(ode_body(*this), t[0], t[1], t[2]); }

Vec3 Body::to_world(const Vec3& local) const {
  dVector3 r;
  dBodyGetRelPointPos(ode_body(*this), local[0], local[1], local[2], r);
  return vec(r);
}

// ---------------------------------------------------------------------------------------------
// the world

World::Impl::Impl(const WorldConfig& config, std::uint64_t seed) : cfg(config) {
  cfg.validate();
  acquire_ode();
  world = dWorldCreate();
  threading = dThreadingAllocateSelfThreadedImplementation();
  if (!threading) {
    dWorldDestroy(world);
    release_ode();
    throw std::bad_alloc();
  }
  dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                       threading);
  // simple spaces: their collide allocates nothing (the hash space grows a vector every call), and
  // the quadratic bounding-box test is cheap for the few tens of geoms of a robot. The ground and
  // the static obstacles have a space of their own, collided only against the bounding box of the
  // dynamic space: the sublevel makes dSpaceCollide2 treat the dynamic space as one geom
  space = dSimpleSpaceCreate(nullptr);
  static_space = dSimpleSpaceCreate(nullptr);
  dSpaceSetSublevel(static_space, 1);
  contacts = dJointGroupCreate(0);
  dWorldSetGravity(world, 0, 0, -cfg.gravity);
  dWorldSetERP(world, cfg.erp);
  dWorldSetCFM(world, cfg.cfm);
  dWorldSetQuickStepNumIterations(world, cfg.quick_iterations);
  dWorldSetQuickStepW(world, cfg.quick_relaxation);
  dWorldSetAutoDisableFlag(world, 0);
  rand_state = static_cast<unsigned long>(seed);
  contact_buffer.resize(static_cast<std::size_t>(cfg.max_contacts));
}

World::Impl::~Impl() {
  servos.clear();
  joints.clear();
  body_list.clear();
  bodies.clear();
  if (faulted) {
    // ode left a step half way (a space locked, the step's jobs queued): destroying what it holds
    // would assert, so the handles are kept, reachable, until the process ends
    std::lock_guard<std::mutex> lock(ode_mutex);
    faulted_worlds().push_back({world, space, static_space, contacts, threading});
  } else {
    dJointGroupDestroy(contacts);
    dSpaceDestroy(space);
    dSpaceDestroy(static_space);
    dWorldDestroy(world);
    dThreadingFreeImplementation(threading);
  }
  geoms.clear();
  release_ode();
}

World::World(const WorldConfig& config, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(config, seed)) {}

World::~World() = default;

const World::Impl& impl_of(const World& world) { return *world.impl_; }

double World::time() const { return impl_->time; }

std::uint64_t World::steps() const { return impl_->steps; }

const WorldConfig& World::config() const { return impl_->cfg; }

int World::last_contacts() const { return impl_->last_contacts; }

const std::vector<Body*>& World::bodies() const { return impl_->body_list; }

// ---------------------------------------------------------------------------------------------
// geoms

void World::Impl::create_geom(const GeomSpec& spec, dBodyID body, Mount mount) {
  // the bodies' geoms share one space, the ground and the static obstacles another
  auto info = std::make_unique<GeomInfo>(GeomInfo{spec, nullptr});
  dGeomID g = make_geom(spec.shape, body ? space : static_space);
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
  geoms.push_back(std::move(info));
}

void World::add_ground(const Material& material) {
  material.validate();
  GeomSpec ground;
  ground.shape = {ShapeKind::plane, {0, 0, 0}};
  ground.material = material;
  ground.visible = false;
  ground.category = category::ground;
  ground.mask = category::all;
  impl_->create_geom(ground, nullptr, Mount::world);
  impl_->has_ground = true;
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
  dBodyID b = dBodyCreate(impl_->world);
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
  auto body = std::make_unique<OdeBody>(b, spec.name);
  // the ODE body knows its Body, for the contact flags
  dBodySetData(b, body.get());
  body->set_pose(spec.pose);
  impl_->create_geom(spec.geom, b, Mount::body_centre);
  impl_->body_list.push_back(body.get());
  impl_->bodies.push_back(std::move(body));
  return *impl_->bodies.back();
}

void World::add_geom(Body& body, const GeomSpec& spec) {
  check_geom(spec, "geom on '" + body.name() + "'");
  impl_->create_geom(spec, ode_body(body), Mount::body_offset);
}

void World::add_static(const GeomSpec& spec) {
  check_geom(spec, "static geom");
  impl_->create_geom(spec, nullptr, Mount::world);
}

void World::ignore_collision(const Body& a, const Body& b) {
  impl_->ignored.emplace_back(ode_body(a), ode_body(b));
}

void World::collide_joined(const Body& a, const Body& b) {
  impl_->joined_colliding.emplace_back(ode_body(a), ode_body(b));
}

// ---------------------------------------------------------------------------------------------
// collision and stepping

void World::Impl::near_callback(void* data, dGeomID a, dGeomID b) {
  // a static geom near the dynamic space: collide it with each dynamic geom
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    dSpaceCollide2(a, b, data, &World::Impl::near_callback);
    return;
  }
  static_cast<World::Impl*>(data)->collide(a, b);
}

void World::Impl::collide(dGeomID a, dGeomID b) {
  const GeomSpec& ia = info_of(a).spec;
  const GeomSpec& ib = info_of(b).spec;

  // filters: collision flags, categories both ways, same body, joined (unless the pair is one
  // that collides all the same), ignored
  if (!ia.collides || !ib.collides) return;
  if (!(ia.mask & ib.category) || !(ib.mask & ia.category)) return;
  dBodyID ba = dGeomGetBody(a);
  dBodyID bb = dGeomGetBody(b);
  if (ba == bb) return;
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact) &&
      std::none_of(joined_colliding.begin(), joined_colliding.end(), [&](const auto& pair) {
        return (pair.first == ba && pair.second == bb) || (pair.first == bb && pair.second == ba);
      }))
    return;
  for (const auto& [p, q] : ignored)
    if ((p == ba && q == bb) || (p == bb && q == ba)) return;

  // contact points into the preallocated buffer
  dContact* contact = contact_buffer.data();
  const int n = dCollide(a, b, cfg.max_contacts, &contact[0].geom, sizeof(dContact));
  if (n <= 0) return;
  // overlaps() asks only how deep the pair interpenetrates
  if (probe) {
    double depth = 0;
    for (int i = 0; i < n; ++i) depth = std::max(depth, contact[i].geom.depth);
    if (depth > probe_tolerance) probe->push_back({describe(a), describe(b), depth});
    return;
  }

  // the pair's surface: springs and dampers turned into erp and cfm for this step size
  const Material m = combine(ia.material, ib.material);
  const double h = cfg.timestep;
  const double denom = h * m.stiffness + m.damping;
  int mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
  if (m.bounce > 0) mode |= dContactBounce;
  if (m.slip > 0) mode |= dContactSlip1 | dContactSlip2;
  if (m.rolling > 0) mode |= dContactRolling;
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& s = contact[i].surface;
    s.mode = mode;
    s.mu = m.friction;
    s.soft_erp = h * m.stiffness / denom;
    s.soft_cfm = 1.0 / denom;
    s.bounce = m.bounce;
    s.bounce_vel = cfg.bounce_velocity;
    s.slip1 = m.slip;
    s.slip2 = m.slip;
    // rolling resistance about both axes in the contact plane; none about the normal
    s.rho = m.rolling;
    s.rho2 = m.rolling;
    s.rhoN = 0;
    dJointID c = dJointCreateContact(world, contacts, &contact[i]);
    dJointAttach(c, ba, bb);
  }
  last_contacts += n;
  // each body's flags: what it touched
  if (ba) static_cast<OdeBody*>(dBodyGetData(ba))->touching() |= ib.category;
  if (bb) static_cast<OdeBody*>(dBodyGetData(bb))->touching() |= ia.category;
}

std::string World::Impl::describe(dGeomID g) const {
  // a body's shape by the body's name, a static one by its kind and place
  if (dBodyID b = dGeomGetBody(g))
    return "'" + static_cast<OdeBody*>(dBodyGetData(b))->name() + "'";
  const GeomSpec& spec = info_of(g).spec;
  if (spec.shape.kind == ShapeKind::plane) return "the ground";
  static constexpr const char* kinds[] = {"box", "sphere", "capsule", "cylinder"};
  const auto kind = static_cast<std::size_t>(spec.shape.kind);
  const Vec3& at = spec.offset.position;
  char buf[128];
  std::snprintf(buf, sizeof buf, "a static %s at (%.3g, %.3g, %.3g) m",
                kind < 4 ? kinds[kind] : "shape", at[0], at[1], at[2]);
  return buf;
}

namespace {
// every geom in `space` and the spaces inside it, in the space's order
void geoms_of(dSpaceID space, std::vector<dGeomID>& out) {
  const int n = dSpaceGetNumGeoms(space);
  for (int i = 0; i < n; ++i) {
    dGeomID g = dSpaceGetGeom(space, i);
    if (dGeomIsSpace(g))
      geoms_of(reinterpret_cast<dSpaceID>(g), out);
    else
      out.push_back(g);
  }
}
}  // namespace

std::vector<Overlap> World::overlaps(double tolerance) const {
  // every pair of a dynamic geom with a dynamic or static one, collided as a step would but
  // recording instead of making contacts. Pair by pair, not through dSpaceCollide: that would
  // clean the spaces, whose order of geoms (and so of contacts) the next steps depend on
  Impl& w = *impl_;
  std::vector<dGeomID> dynamic, fixed;
  geoms_of(w.space, dynamic);
  geoms_of(w.static_space, fixed);
  std::vector<Overlap> found;
  w.probe = &found;
  w.probe_tolerance = tolerance;
  for (std::size_t i = 0; i < dynamic.size(); ++i) {
    for (std::size_t j = i + 1; j < dynamic.size(); ++j) w.collide(dynamic[i], dynamic[j]);
    for (dGeomID f : fixed) w.collide(f, dynamic[i]);
  }
  w.probe = nullptr;
  std::stable_sort(found.begin(), found.end(),
                   [](const Overlap& x, const Overlap& y) { return x.depth > y.depth; });
  return found;
}

std::vector<Overlap> World::check_start_overlaps() const {
  const double tolerance = impl_->cfg.overlap_tolerance;
  auto found = overlaps(tolerance);
  if (found.empty() || impl_->cfg.allow_overlap) return found;
  const Overlap& o = found.front();
  char depth[32];
  std::snprintf(depth, sizeof depth, "%.3f", o.depth);
  throw InputError(
      "the start: " + o.first + " and " + o.second + " interpenetrate " + depth +
      " m (world.overlap_tolerance " + format_real(tolerance) + " m" +
      (found.size() > 1 ? "; " + std::to_string(found.size() - 1) + " more pairs" : "") +
      "): a body built through a wall or through itself. Move it, or "
      "--set world.allow_overlap=true");
}

void World::add_step_hook(std::function<void()> hook) { impl_->hooks.push_back(std::move(hook)); }

void World::step() {
  Impl& w = *impl_;
  if (w.faulted) throw DivergenceError(w.fault, w.time, w.culprit);
  // this world's random state (ode's is global) in, for the solver's constraint shuffling
  dRandSetSeed(w.rand_state);

  // ode's fatal reports inside the step (an assertion on a state it cannot integrate) come as an
  // OdeFault, which ends the run as diverged
  try {
    // servos
    for (const auto& s : w.servos) s->update();
    for (const auto& hook : w.hooks) hook();

    // collision and contacts, the contact flags made anew
    w.last_contacts = 0;
    for (const auto& b : w.bodies) b->touching() = 0;
    dSpaceCollide(w.space, &w, &Impl::near_callback);
    dSpaceCollide2(reinterpret_cast<dGeomID>(w.static_space), reinterpret_cast<dGeomID>(w.space),
                   &w, &Impl::near_callback);

    // integration
    if (w.cfg.stepper == Stepper::step)
      dWorldStep(w.world, w.cfg.timestep);
    else
      dWorldQuickStep(w.world, w.cfg.timestep);
  } catch (const OdeFault& fault) {
    w.fail_step(fault);
  }
  dJointGroupEmpty(w.contacts);
  w.rand_state = dRandGetSeed();
  w.time += w.cfg.timestep;
  ++w.steps;

  // divergence
  w.check_divergence();
}

void World::Impl::check_divergence() const {
  for (const auto& body : bodies) {
    const dReal* p = dBodyGetPosition(body->id);
    const dReal* r = dBodyGetRotation(body->id);
    const dReal* v = dBodyGetLinearVel(body->id);
    const dReal* w = dBodyGetAngularVel(body->id);
    const bool ok_values = finite(p, 3) && finite(r, 12) && finite(v, 3) && finite(w, 3);
    const double speed = ok_values ? norm(vec(v)) : 0;
    const double spin = ok_values ? norm(vec(w)) : 0;
    if (ok_values && speed <= cfg.max_speed && spin <= cfg.max_angular_speed) continue;

    // the message names the body, the time and what went wrong
    std::ostringstream os;
    os << "body '" << body->name() << "' diverged at t = " << time << " s: " << fault_of(*body);
    throw DivergenceError(os.str(), time, body->name());
  }
}

std::string World::Impl::fault_of(const OdeBody& body) const {
  const dReal* p = dBodyGetPosition(body.id);
  const dReal* r = dBodyGetRotation(body.id);
  const dReal* v = dBodyGetLinearVel(body.id);
  const dReal* w = dBodyGetAngularVel(body.id);
  if (!(finite(p, 3) && finite(r, 12) && finite(v, 3) && finite(w, 3)))
    return "its state is not finite";
  std::ostringstream os;
  const double speed = norm(vec(v));
  const double spin = norm(vec(w));
  if (speed > cfg.max_speed)
    os << "linear speed " << speed << " m/s exceeds world.max_speed " << cfg.max_speed;
  else if (spin > cfg.max_angular_speed)
    os << "angular speed " << spin << " rad/s exceeds world.max_angular_speed "
       << cfg.max_angular_speed;
  return os.str();
}

void World::Impl::fail_step(const OdeFault& error) {
  // the step counts, as a step that diverged does; ode's objects are not touched again
  faulted = true;
  time += cfg.timestep;
  ++steps;
  // the first body whose state went bad is the one at fault; ode's message says the rest
  std::string reason;
  for (const auto& body : bodies) {
    reason = fault_of(*body);
    if (!reason.empty()) {
      culprit = body->name();
      break;
    }
  }
  std::ostringstream os;
  if (!culprit.empty())
    os << "body '" << culprit << "' diverged at t = " << time << " s: " << reason << "; ";
  else
    os << "the world diverged at t = " << time << " s: ";
  os << error.what();
  fault = os.str();
  throw DivergenceError(fault, time, culprit);
}

void World::export_scene(Scene& scene) const {
  for (const auto& g : impl_->geoms) {
    const GeomSpec& spec = g->spec;
    if (!spec.visible || spec.shape.kind == ShapeKind::plane) continue;
    SceneShape s;
    s.kind = spec.shape.kind;
    s.size = spec.shape.size;
    s.pose.position = vec(dGeomGetPosition(g->geom));
    s.pose.rotation = from_ode(dGeomGetRotation(g->geom));
    s.colour = spec.colour;
    s.group = spec.group;
    scene.shapes.push_back(s);
  }
  scene.has_ground = impl_->has_ground;
}

}  // namespace playful::physics
