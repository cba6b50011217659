// world.hpp: the physics world over ODE. Nothing of ODE shows here: the ODE-facing parts of World,
// Body and Joint are in src/physics/world_ode.hpp, so that a user's main and the other layers need
// no ODE header; only src/physics includes ODE.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "playful/params.hpp"
#include "playful/scene.hpp"

namespace playful::physics {

/// The numerical stepper: ODE's exact dense `dWorldStep` (cost grows with the cube of the
/// constraint rows) or the iterative `dWorldQuickStep` (linear cost, `quick_iterations` sweeps).
enum class Stepper { step, quick };

/// Parameters of the world. All SI units.
struct WorldConfig {
  double gravity = 9.81;             ///< downward acceleration, m/s^2
  double timestep = 0.01;            ///< physics step size, s
  double erp = 0.3;                  ///< global error reduction parameter, -
  double cfm = 1e-5;                 ///< global constraint force mixing, -
  Stepper stepper = Stepper::quick;  ///< which ODE stepper advances the world
  int quick_iterations = 30;         ///< QuickStep sweeps per step
  double quick_relaxation = 1.3;  ///< QuickStep's successive over-relaxation factor (ODE's default;
                                  ///< 1 is plain Gauss-Seidel), -
  int max_contacts = 8;           ///< contact points per colliding pair
  double max_speed = 200;         ///< divergence bound on any body's linear speed, m/s
  double max_angular_speed = 2000;  ///< divergence bound on any body's angular speed, rad/s
  double bounce_velocity = 0.01;    ///< a bouncy contact slower than this does not bounce, m/s
  /// two shapes that may touch and interpenetrate deeper than this at the start are an error
  /// (Experiment checks it), m
  double overlap_tolerance = 0.01;
  /// false: such a start is an error (exit 2); true: a warning
  bool allow_overlap = false;
  /// throws InputError naming the first bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "world") const;
  /// declares every member in `table` under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "world");
};

/// Surface properties of a shape. Two touching shapes combine theirs per contact (see World).
struct Material {
  double friction = 0.8;   ///< Coulomb friction coefficient, -
  double stiffness = 2e4;  ///< contact spring stiffness, N/m
  double damping = 200;    ///< contact damping, N s/m
  double bounce = 0.0;     ///< restitution, -
  double slip = 0.0;       ///< force-dependent slip (ODE slip1/slip2), m/(N s)
  /// rolling friction (ODE rho, rho2): a rolling body meets a resisting torque of at most this
  /// times the normal force, m (0: none)
  double rolling = 0.0;
  /// throws InputError naming the first bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "material") const;
  /// declares every member in `table` under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix);
};

/// A pair's combined contact: friction sqrt(mu1 mu2), springs and dampers in series,
/// the larger bounce, the summed slip and the summed rolling friction.
Material combine(const Material& a, const Material& b);

/// A shape's geometry. Capsules and cylinders lie along their local z axis.
struct Shape {
  ShapeKind kind = ShapeKind::box;  ///< box, sphere, capsule or cylinder
  /// as SceneShape::size: box sides; sphere radius; capsule/cylinder (radius, length)
  Vec3 size{1, 1, 1};
  /// a box with full side lengths x, y, z (m)
  static Shape box(double x, double y, double z) { return {ShapeKind::box, {x, y, z}}; }
  /// a sphere of radius r (m)
  static Shape sphere(double r) { return {ShapeKind::sphere, {r, 0, 0}}; }
  /// a capsule of radius r and straight length l along local z (m)
  static Shape capsule(double r, double l) { return {ShapeKind::capsule, {r, l, 0}}; }
  /// a cylinder of radius r and length l along local z (m)
  static Shape cylinder(double r, double l) { return {ShapeKind::cylinder, {r, l, 0}}; }
};

/// Collision categories: a geom collides with another when each one's mask has the other's
/// category.
namespace category {
inline constexpr std::uint32_t ground = 1u << 0;    ///< the floor
inline constexpr std::uint32_t obstacle = 1u << 1;  ///< walls, barriers, static obstacles
inline constexpr std::uint32_t robot = 1u << 2;     ///< robot parts
inline constexpr std::uint32_t support = 1u << 3;   ///< helpers that must touch only the ground
inline constexpr std::uint32_t all = 0xffffffffu;   ///< collide with everything
}  // namespace category

/// A geometry shape with its surface, looks and collision filtering: a body's main shape, a
/// shape fixed to a body, or a static obstacle.
struct GeomSpec {
  Shape shape;  ///< geometry
  /// pose relative to its body (for a body's main shape the identity: it is centred on the body),
  /// or in the world for a static obstacle
  Pose offset;
  Material material;                         ///< surface
  Colour colour;                             ///< drawn colour
  bool visible = true;                       ///< drawn by the renderer
  bool collides = true;                      ///< takes part in collision at all
  std::uint32_t category = category::robot;  ///< what this geom is
  std::uint32_t mask = category::all;        ///< what it may touch
  int group = 0;                             ///< scene tag (0 environment, > 0 a robot)
};

/// Two shapes that interpenetrate, as World::overlaps finds them.
struct Overlap {
  std::string first;   ///< the first shape: its body's name, or a static shape and its place
  std::string second;  ///< the second shape, likewise
  double depth = 0;    ///< how deep they interpenetrate, m
};

/// A rigid body made of one main shape, centred on it, which gives its mass distribution.
struct BodySpec {
  std::string name;   ///< for messages and the scene, e.g. "dog.trunk"
  double mass = 1.0;  ///< kg, > 0
  Pose pose;          ///< initial pose in the world
  GeomSpec geom;      ///< the main shape (geom.offset must stay the identity)
};

/// A rigid body owned by a World (which hands out references; not copyable).
class Body {
 public:
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;
  /// the body's name
  const std::string& name() const { return name_; }
  /// centre of mass position, m
  Vec3 position() const;
  /// position and orientation
  Pose pose() const;
  /// linear velocity of the centre, m/s
  Vec3 linear_velocity() const;
  /// angular velocity, rad/s, world frame
  Vec3 angular_velocity() const;
  /// mass, kg
  double mass() const;
  /// moves the body (teleport), keeping its velocity
  void set_pose(const Pose& pose);
  /// sets linear and angular velocity
  void set_velocity(const Vec3& linear, const Vec3& angular);
  /// adds a force (N) at the centre, world frame, for the next step
  void add_force(const Vec3& f);
  /// adds a torque (N m), world frame, for the next step
  void add_torque(const Vec3& t);
  /// converts a point from body to world coordinates
  Vec3 to_world(const Vec3& local) const;
  /// what touched this body in the last physics step: the categories (category::ground,
  /// obstacle, robot, support) of the shapes its own shapes made contact with, OR-ed; 0 for
  /// none (and before the first step)
  std::uint32_t touching() const { return touching_; }

 private:
  friend struct OdeBody;  // the World's body, with its ODE handle (src/physics/world_ode.hpp)
  explicit Body(std::string name) : name_(std::move(name)) {}
  std::string name_;
  std::uint32_t touching_ = 0;
};

/// The joint types.
enum class JointKind { hinge, universal, slider, ball, fixed };

/// A joint owned by a World (which hands out references; not copyable).
class Joint {
 public:
  Joint(const Joint&) = delete;
  Joint& operator=(const Joint&) = delete;
  /// the kind of joint
  JointKind kind() const { return kind_; }
  /// joint angle (rad) or slider position (m) on an axis (0, or 1 for a universal joint's second)
  double position(int axis = 0) const;
  /// its rate, rad/s or m/s
  double velocity(int axis = 0) const;
  /// drives the axis towards `velocity` with at most `max_force` (N or N m): ODE's joint motor
  void set_motor(int axis, double velocity, double max_force);
  /// applies a torque (hinge, universal) or force (slider) on the axis for the next step
  void add_effort(int axis, double effort);
  /// sets joint stops on an axis (rad or m)
  void set_limits(int axis, double lo, double hi);
  /// the inertia (kg m^2, or mass in kg for a slider) the axis moves in the current pose: the two
  /// attached bodies about the axis, in series; bodies further along the chain are not counted
  double axis_inertia(int axis = 0) const;

 private:
  friend struct OdeJoint;  // the World's joint, with its ODE handle (src/physics/world_ode.hpp)
  explicit Joint(JointKind kind) : kind_(kind) {}
  JointKind kind_;
};

/// How a servo produces its effort.
enum class ServoMode {
  velocity,  ///< ODE joint motor: velocity target gain*(target-pos), effort capped at power (one
             ///< solver row)
  pid        ///< a torque stiffness*(target-pos) - damping*rate, capped at power (no solver row);
             ///< the damping is taken implicitly, so that it cannot overshoot on a light link
};

/// A position servo on one axis of a hinge, universal or slider joint.
/// Motor value y in [-1, 1] maps linearly onto [min, max] (each half separately when the range is
/// asymmetric about 0); the sensor is the true position mapped back the same way.
struct ServoConfig {
  double min = -1.0;         ///< lower end of the range, rad or m
  double max = 1.0;          ///< upper end of the range, rad or m
  double power = 1.0;        ///< maximal torque (N m) or force (N)
  double damping = 0.1;      ///< viscous damping, N m s/rad (or N s/m)
  double max_velocity = 10;  ///< fastest commanded rate, rad/s or m/s
  /// velocity mode: 1/s from position error to rate; pid: stiffness = gain * power / range
  double gain = 20;
  ServoMode mode = ServoMode::velocity;  ///< how effort is produced
  double stop_margin = 0.1;  ///< joint stops sit this fraction of the range beyond [min, max]
  /// throws InputError naming the first bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "servo") const;
  /// declares every member under "<prefix>.<member>" (for a body that offers its servos'
  /// settings as parameters; the library's bodies set them from their own configs)
  void bind(ParamTable& table, const std::string& prefix = "servo");
};

/// A position servo; owned by the World and updated by it every physics step.
class Servo {
 public:
  /// sets the target from a motor value in [-1, 1] (clamped)
  void set_target(double y);
  /// the last motor value set
  double target() const { return target_; }
  /// the true position normalised to the motor scale (about [-1, 1])
  double sensor() const;
  /// the true position, rad or m
  double position() const;
  /// the joint and axis driven
  Joint& joint() const { return *joint_; }
  /// the axis driven (0 or 1)
  int axis() const { return axis_; }
  /// the configuration
  const ServoConfig& config() const { return cfg_; }
  /// changes power and damping (e.g. scaled by a robot's factors)
  void set_power(double power, double damping);
  /// applies the servo's effort for the next physics step (called by World::step)
  void update();

 private:
  friend class World;
  Servo(Joint& j, int axis, const ServoConfig& cfg, double timestep);
  double to_position(double y) const;
  Joint* joint_;
  int axis_;
  ServoConfig cfg_;
  double target_ = 0;
  double timestep_;  // physics step size, s
  double inertia_;   // the axis' inertia in the pose the servo was made in
  double implicit_;  // the pid damper's implicit factor 1 + damping x timestep / inertia
};

/// A numerical blow-up detected in a step: non-finite state, a speed beyond the bound, or ODE
/// failing inside the step (its internal error, which it would otherwise abort the process on).
class DivergenceError : public NumericalError {
 public:
  /// message, simulated time (s) and the name of the body at fault
  DivergenceError(const std::string& what, double time, std::string body)
      : NumericalError(what), time_(time), body_(std::move(body)) {}
  /// simulated time of the fault, s
  double time() const { return time_; }
  /// name of the body at fault (empty when ODE failed and no body's state is bad)
  const std::string& body() const { return body_; }

 private:
  double time_;
  std::string body_;
};

/// One body's dynamic state, bit for bit: ODE integrates the quaternion and derives the rotation
/// matrix from it, so both are kept exactly as ODE holds them.
struct BodyState {
  std::string name;                    ///< the body's name (checked on restore)
  Vec3 position{};                     ///< centre of mass, m
  std::array<double, 4> quaternion{};  ///< orientation (w, x, y, z), as dBodyGetQuaternion
  std::array<double, 12> rotation{};   ///< ODE's 3 x 4 rotation matrix, as dBodyGetRotation
  Vec3 linear_velocity{};              ///< m/s
  Vec3 angular_velocity{};             ///< rad/s, world frame
};

/// The farthest from the origin, on any axis, that World::restore puts a body, m: a state beyond
/// it (a hand-edited checkpoint's 1e308, say) is rejected as bad input before ODE, whose collision
/// and integration would overflow, sees it.
inline constexpr double kMaxRestoredPosition = 1e6;

/// Everything in a World that changes while it runs (for checkpoints). Joints carry no state of
/// their own between steps; contact joints live for one step only.
struct WorldState {
  double time = 0;                    ///< simulated time, s
  std::uint64_t steps = 0;            ///< physics steps taken
  std::uint64_t rand_state = 0;       ///< ODE's random state for this world
  std::vector<BodyState> bodies;      ///< every body, in creation order
  std::vector<double> servo_targets;  ///< every servo's motor value, in creation order
  std::vector<int> geom_order;  ///< the collision spaces' geom order (dynamic, then static), as
                                ///< indices in creation order
};

/// The world: RAII over ODE's init, world, collision space and contact group. Non-copyable.
/// Owns every body, geom, joint and servo made through it.
class World {
 public:
  /// creates the world; `seed` seeds ODE's own random generator for this world
  explicit World(const WorldConfig& config = {}, std::uint64_t seed = 1);
  /// destroys the bodies, joints, servos and geoms it owns, then the ODE world and space
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // building
  /// adds the infinite ground plane z = 0 with a material
  void add_ground(const Material& material = {});
  /// adds a dynamic body with its main shape
  Body& add_body(const BodySpec& spec);
  /// adds a massless shape fixed to a body (spec.offset relative to the body)
  void add_geom(Body& body, const GeomSpec& spec);
  /// adds a static obstacle (spec.offset in world coordinates)
  void add_static(const GeomSpec& spec);
  /// a hinge between a and b (b null: the world) at anchor about axis, world coordinates
  Joint& add_hinge(Body& a, Body* b, const Vec3& anchor, const Vec3& axis);
  /// a universal joint with two axes, world coordinates
  Joint& add_universal(Body& a, Body* b, const Vec3& anchor, const Vec3& axis1, const Vec3& axis2);
  /// a slider along axis, world coordinates
  Joint& add_slider(Body& a, Body* b, const Vec3& axis);
  /// a ball joint at anchor
  Joint& add_ball(Body& a, Body* b, const Vec3& anchor);
  /// a fixed joint holding a to b (or to the world) in their current relative pose
  Joint& add_fixed(Body& a, Body* b);
  /// removes a joint (e.g. releases a robot held by a fixed joint); its servos must be gone
  void remove_joint(Joint& joint);
  /// a position servo on an axis of a joint
  Servo& add_servo(Joint& joint, int axis, const ServoConfig& config);
  /// the two bodies never collide with each other (e.g. neighbours on a joint)
  void ignore_collision(const Body& a, const Body& b);
  /// the two bodies collide although a joint joins them (joined bodies otherwise never touch),
  /// e.g. the hurling snake's neighbouring balls, whose contact limits how far their ball joint
  /// bends
  void collide_joined(const Body& a, const Body& b);
  /// calls `hook` at the start of every physics step, after the servos (e.g. a body's own
  /// forces, which ODE clears after each step); it must not allocate. Hooks run in the order added.
  void add_step_hook(std::function<void()> hook);

  // stepping
  /// one physics step: servos, collision, contacts, integration, divergence check.
  /// Throws DivergenceError on a non-finite state or a speed beyond the bounds, and when ODE fails
  /// inside the step; after that failure every step throws it again (and restore InputError).
  void step();
  /// simulated time, s
  double time() const;
  /// physics steps taken
  std::uint64_t steps() const;
  /// the configuration
  const WorldConfig& config() const;
  /// contact joints made in the last step
  int last_contacts() const;
  /// The pairs of shapes that would collide in the next step (by the same filters: joined
  /// bodies, ignored pairs, categories) and interpenetrate deeper than `tolerance` m, deepest
  /// first. Changes nothing in the world.
  std::vector<Overlap> overlaps(double tolerance) const;
  /// Checks that no two shapes interpenetrate deeper than config().overlap_tolerance: a body
  /// built through a wall or through itself. Throws InputError naming the deepest pair, or with
  /// allow_overlap returns them (the caller warns); else returns none.
  std::vector<Overlap> check_start_overlaps() const;

  // reading
  /// every body, in creation order
  const std::vector<Body*>& bodies() const;
  /// appends every visible shape (dynamic and static) to `scene`, without allocating once sized
  void export_scene(Scene& scene) const;
  /// a hash of every body's position, rotation and velocities, bit for bit (FNV-1a)
  std::uint64_t state_hash() const;
  /// the state that changes while the world runs, exactly (see WorldState)
  WorldState state() const;
  /// sets the state saved by state() on a world built the same way; the next steps are then
  /// bit-identical to the saved world's. Throws InputError when the bodies, servos or geoms do
  /// not match, a value is not finite, a body lies beyond kMaxRestoredPosition, its rotation is
  /// not one, or it moves faster than the world's max_speed or max_angular_speed (a state the
  /// saved world could not have had), and on a world that ODE failed in.
  void restore(const WorldState& state);

 private:
  struct Impl;  // the ODE world and everything the World owns (src/physics/world_ode.hpp)
  friend const Impl& impl_of(const World& world);
  std::unique_ptr<Impl> impl_;
};

/// Converts a motor value y in [-1, 1] onto [min, max], each half separately about 0 when the
/// range straddles 0, else linearly.
double motor_to_position(double y, double min, double max);
/// The inverse of motor_to_position (not clamped).
double position_to_motor(double p, double min, double max);

}  // namespace playful::physics
