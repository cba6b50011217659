// world_ode.hpp (internal to src/physics): the ODE-facing parts of World, Body and Joint that the
// public world.hpp leaves out. Every Body and Joint a World hands out is an OdeBody or OdeJoint
// carrying its ODE handle (reached by a static_cast, no indirection); World::Impl holds the ODE
// world, its collision spaces and everything the World owns. Also the conversions between ODE's
// arrays and the types of playful/math.hpp.
#pragma once

#include <ode/ode.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "playful/physics/world.hpp"

namespace playful::physics {

// the joint angle cache, the state hash and the checkpoints read ODE's reals as doubles
static_assert(sizeof(dReal) == sizeof(double), "playful needs ODE built in double precision");

/// the first three reals of an ODE vector as a Vec3
inline Vec3 vec(const dReal* v) { return {v[0], v[1], v[2]}; }

/// ODE's 3 x 4 matrix (rows padded to four, as dMatrix3) as a Mat3
inline Mat3 from_ode(const dReal* r) {
  Mat3 m{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) m[3 * i + j] = r[4 * i + j];
  return m;
}

/// a Mat3 as ODE's 3 x 4 matrix
inline void to_ode(const Mat3& m, dMatrix3 r) {
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) r[4 * i + j] = m[3 * i + j];
    r[4 * i + 3] = 0;
  }
}

/// true when the n reals are all finite
inline bool finite(const dReal* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

/// A fault ODE reported through its error or debug handler: an internal assertion (its "ODE
/// INTERNAL ERROR"), a bad argument to one of its functions, a failed allocation. ODE aborts the
/// process when such a handler returns, so the handlers every World installs as it takes ODE's
/// init throw this instead, through ODE's own frames (libode is C++, built with unwind tables and
/// exceptions). World::step turns it into a DivergenceError. ODE's message handler stays its own:
/// a message is not fatal, ODE goes on after it (an LCP the dense stepper cannot solve exactly).
class OdeFault : public NumericalError {
 public:
  /// ODE's message, as "ODE <kind> <number>: <text>" on one line
  explicit OdeFault(const std::string& what) : NumericalError(what) {}
};

/// A Body as a World makes it: with its ODE body.
struct OdeBody final : Body {
  /// wraps the ODE body `body`
  OdeBody(dBodyID body, std::string name) : Body(std::move(name)), id(body) {}
  /// the categories touched in this step so far (World::step clears them first)
  std::uint32_t& touching() { return touching_; }
  dBodyID id;  ///< the ODE body
};

/// the ODE body of a body made by a World
inline dBodyID ode_body(const Body& body) { return static_cast<const OdeBody&>(body).id; }

/// A Joint as a World makes it: with its ODE joint and, for a hinge, its angle cache.
struct OdeJoint final : Joint {
  /// wraps the ODE joint `joint` between a and b (b null: the static world)
  OdeJoint(dJointID joint, JointKind kind, dBodyID a, dBodyID b)
      : Joint(kind), id(joint), bodies{a, b} {}
  dJointID id;        ///< the ODE joint
  dBodyID bodies[2];  ///< the attached bodies (b may be null: the static world)
  /// a hinge's last angle and the body orientations it was computed from (zeros, which no unit
  /// quaternion matches, before the first read): the servo and the sensor read the same pose, and
  /// ODE's angle costs a quaternion product and an atan2
  mutable double hinge_key[8] = {};
  mutable double hinge_angle = 0;  ///< the cached angle, rad
};

/// the World's part of a joint it made
inline const OdeJoint& ode_joint(const Joint& joint) { return static_cast<const OdeJoint&>(joint); }

/// What the world knows about each geom, found through dGeomGetData: its spec and its handle.
struct GeomInfo {
  GeomSpec spec;           ///< as added (shape kind plane for the ground)
  dGeomID geom = nullptr;  ///< the ODE geom
};

/// Where a new geom goes: centred on a body (its main shape), fixed to a body at spec.offset, or
/// at spec.offset in the world (the ground plane has no pose).
enum class Mount { body_centre, body_offset, world };

/// The World's state: RAII over ODE's init, world, spaces and contact group, and the owners of
/// every body, joint, servo and geom.
struct World::Impl {
  /// validates `config`, takes a reference on ODE's init and makes the world and its spaces
  Impl(const WorldConfig& config, std::uint64_t seed);
  /// destroys what it owns, then the ODE world and spaces, and releases ODE's init
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  /// the one way a geom is made: creates it from `spec` in the body space (body not null) or the
  /// static space, sets its collision filter, mounts it and registers it
  void create_geom(const GeomSpec& spec, dBodyID body, Mount mount);
  /// attaches an ODE joint of `kind` to a and b (null: the world) and registers it
  Joint& add_joint(dJointID joint, JointKind kind, const Body& a, const Body* b);
  /// the geom's GeomInfo
  static const GeomInfo& info_of(dGeomID g) {
    return *static_cast<const GeomInfo*>(dGeomGetData(g));
  }
  /// ODE's near callback: descends into spaces, then collides two geoms
  static void near_callback(void* data, dGeomID a, dGeomID b);
  /// the contacts of two geoms, filtered, with their combined material
  void collide(dGeomID a, dGeomID b);
  /// a shape for a message: its body's name, or a static shape's kind and place
  std::string describe(dGeomID g) const;
  /// throws DivergenceError when a body's state is not finite or too fast
  void check_divergence() const;
  /// what is wrong with a body's state: not finite, or faster than the speed bounds (with the
  /// speed and the bound); empty when nothing is
  std::string fault_of(const OdeBody& body) const;
  /// ODE stopped inside a step with `error`: counts the step, marks the world faulted and throws
  /// DivergenceError naming the time, the first body whose state is bad (if any) and ODE's
  /// message
  [[noreturn]] void fail_step(const OdeFault& error);

  WorldConfig cfg;           ///< the configuration, validated
  dWorldID world = nullptr;  ///< the ODE world
  /// the world's own self-threaded implementation of ODE's step jobs (ODE's global default would
  /// keep the jobs of a step a fault broke off, and run them in the next world's step)
  dThreadingImplementationID threading = nullptr;
  /// ODE failed inside a step (fail_step): the world neither steps nor restores again, and its ODE
  /// objects, which ODE left half way through the step, are never destroyed (that would assert)
  bool faulted = false;
  std::string fault;                                 ///< the faulted step's DivergenceError message
  std::string culprit;                               ///< the body it named (empty: none)
  dSpaceID space = nullptr;                          ///< the bodies' geoms
  dSpaceID static_space = nullptr;                   ///< the ground and static obstacles
  dJointGroupID contacts = nullptr;                  ///< this step's contact joints
  unsigned long rand_state = 0;                      ///< ODE's random state for this world
  double time = 0;                                   ///< simulated time, s
  std::uint64_t steps = 0;                           ///< physics steps taken
  int last_contacts = 0;                             ///< contact joints made in the last step
  bool has_ground = false;                           ///< add_ground was called
  std::vector<std::unique_ptr<OdeBody>> bodies;      ///< every body, in creation order
  std::vector<Body*> body_list;                      ///< the same, as World::bodies() shows them
  std::vector<std::unique_ptr<OdeJoint>> joints;     ///< every joint
  std::vector<std::unique_ptr<Servo>> servos;        ///< every servo, in creation order
  std::vector<std::function<void()>> hooks;          ///< step hooks, in the order added
  std::vector<std::unique_ptr<GeomInfo>> geoms;      ///< every geom, in creation order
  std::vector<std::pair<dBodyID, dBodyID>> ignored;  ///< pairs that never collide
  std::vector<std::pair<dBodyID, dBodyID>> joined_colliding;  ///< joined pairs that collide
  std::vector<dContact> contact_buffer;                       ///< max_contacts contacts, sized once
  std::vector<Overlap>* probe = nullptr;  ///< set by overlaps(): collide records, makes nothing
  double probe_tolerance = 0;             ///< the depth overlaps() reports from, m
};

/// the World's ODE-facing state (for code and tests of src/physics)
const World::Impl& impl_of(const World& world);

}  // namespace playful::physics
