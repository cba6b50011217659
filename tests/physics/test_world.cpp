// test_world.cpp: contacts, friction, collision filtering, scene export, validation.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "physics/world_ode.hpp"  // internal: the World's ODE handles
#include "playful/physics/world.hpp"

using namespace playful;
using namespace playful::physics;

namespace {

BodySpec sphere_spec(double r, double z, const std::string& name = "ball") {
  BodySpec s;
  s.name = name;
  s.geom.shape = Shape::sphere(r);
  s.mass = 1.0;
  s.pose.position = {0, 0, z};
  return s;
}

// a box of 1 kg
BodySpec box_spec(const std::string& name, const Vec3& size, const Vec3& position) {
  BodySpec s;
  s.name = name;
  s.geom.shape = Shape::box(size[0], size[1], size[2]);
  s.mass = 1.0;
  s.pose.position = position;
  return s;
}

double speed(const Body& b) {
  const Vec3 v = b.linear_velocity();
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// a box resting on a 20 degree slope; returns how far it moved in 2 s
double slide_distance(double friction) {
  World w;
  const double a = 20 * std::numbers::pi / 180;
  const double c = std::cos(a), s = std::sin(a);
  const Mat3 tilt = {c, 0, s, 0, 1, 0, -s, 0, c};  // about y: surface normal (s, 0, c)
  GeomSpec slope;
  slope.shape = Shape::box(20, 2, 0.2);
  slope.offset = {{0, 0, 5}, tilt};
  slope.material.friction = friction;
  slope.category = category::obstacle;
  w.add_static(slope);
  BodySpec box;
  box.name = "box";
  box.geom.shape = Shape::box(0.2, 0.2, 0.2);
  box.mass = 1.0;
  const double lift = 0.1 + 0.1 + 0.001;  // half slope thickness + half box + a gap
  box.pose = {{s * lift, 0, 5 + c * lift}, tilt};
  box.geom.material.friction = friction;
  Body& b = w.add_body(box);
  // let it settle onto the slope, then measure
  for (int i = 0; i < 20; ++i) w.step();
  const Vec3 start = b.position();
  for (int i = 0; i < 200; ++i) w.step();
  return distance(start, b.position());
}

}  // namespace

class DropTest : public ::testing::TestWithParam<Stepper> {};

TEST_P(DropTest, SphereComesToRestAtRadiusHeight) {
  WorldConfig cfg;
  cfg.stepper = GetParam();
  World w(cfg);
  w.add_ground();
  const double r = 0.1;
  Body& b = w.add_body(sphere_spec(r, 0.5));
  for (int i = 0; i < 300; ++i) w.step();
  EXPECT_NEAR(b.position()[2], r, 3e-3);
  EXPECT_LT(speed(b), 1e-2);
  EXPECT_GE(w.last_contacts(), 1);
  EXPECT_NEAR(w.time(), 3.0, 1e-9);
  EXPECT_EQ(w.steps(), 300u);
}

INSTANTIATE_TEST_SUITE_P(Steppers, DropTest, ::testing::Values(Stepper::step, Stepper::quick));

TEST(World, FreeFallFollowsGravity) {
  World w;
  Body& b = w.add_body(sphere_spec(0.1, 10));
  for (int i = 0; i < 100; ++i) w.step();
  // semi-implicit euler: z = z0 - g h^2 n (n + 1) / 2
  const double h = 0.01, n = 100;
  EXPECT_NEAR(b.position()[2], 10 - 9.81 * h * h * n * (n + 1) / 2, 1e-9);
  EXPECT_NEAR(b.linear_velocity()[2], -9.81, 1e-9);
}

namespace {
// the highest the ball gets after its first landing, dropped from 1 m onto a bouncy floor
double rebound_height(double bounce_velocity) {
  WorldConfig c;
  c.bounce_velocity = bounce_velocity;
  World w(c);
  // a stiff, heavily damped surface whose spring does not rebound: a bounce is ODE's
  // restitution alone
  Material bouncy;
  bouncy.bounce = 0.8;
  bouncy.stiffness = 1e7;
  bouncy.damping = 1e6;
  w.add_ground(bouncy);
  BodySpec spec = sphere_spec(0.1, 1.0);
  spec.geom.material = bouncy;
  Body& ball = w.add_body(spec);
  double top = 0;
  bool landed = false;
  for (int i = 0; i < 300; ++i) {
    w.step();
    landed = landed || ball.position()[2] < 0.11;
    if (landed) top = std::max(top, ball.position()[2]);
  }
  return top;
}
}  // namespace

TEST(World, BounceVelocityDecidesWhichContactsBounce) {
  // the ball lands at about 4.4 m/s: with restitution 0.8 it rebounds to about 0.64 m under the
  // default threshold, and not at all when contacts slower than 10 m/s may not bounce
  EXPECT_GT(rebound_height(0.01), 0.4);
  EXPECT_LT(rebound_height(10), 0.12);
}

TEST(World, BoxOnSlopeStaysWithHighFriction) { EXPECT_LT(slide_distance(1.0), 0.01); }

TEST(World, BoxOnSlopeSlidesWithLowFriction) { EXPECT_GT(slide_distance(0.1), 0.5); }

TEST(World, CombineMaterials) {
  Material a, b;
  a.friction = 0.4;
  b.friction = 0.9;
  a.stiffness = 1000;
  b.stiffness = 3000;
  a.damping = 10;
  b.damping = 0;
  a.bounce = 0.2;
  b.bounce = 0.5;
  a.slip = 0.01;
  b.slip = 0.02;
  const Material m = combine(a, b);
  EXPECT_NEAR(m.friction, 0.6, 1e-12);
  EXPECT_NEAR(m.stiffness, 750, 1e-9);
  EXPECT_NEAR(m.damping, 0, 1e-12);
  EXPECT_NEAR(m.bounce, 0.5, 1e-12);
  EXPECT_NEAR(m.slip, 0.03, 1e-12);
}

// two overlapping spheres in zero gravity on a slider: a contact pushes them apart
double separation_speed(bool ignore, bool joined) {
  WorldConfig cfg;
  cfg.gravity = 0;
  World w(cfg);
  BodySpec s1 = sphere_spec(0.2, 1, "a"), s2 = sphere_spec(0.2, 1, "b");
  s2.pose.position = {0.3, 0, 1};
  Body& a = w.add_body(s1);
  Body& b = w.add_body(s2);
  if (ignore) w.ignore_collision(a, b);
  if (joined) w.add_ball(a, &b, {0.15, 0, 1});
  for (int i = 0; i < 20; ++i) w.step();
  return std::max(speed(a), speed(b));
}

TEST(World, OverlappingBodiesCollideByDefault) { EXPECT_GT(separation_speed(false, false), 0.05); }

TEST(World, IgnoredPairDoesNotCollide) { EXPECT_LT(separation_speed(true, false), 1e-9); }

TEST(World, JoinedBodiesDoNotCollide) { EXPECT_LT(separation_speed(false, true), 1e-6); }

TEST(World, GeomsOfOneBodyDoNotCollide) {
  WorldConfig cfg;
  cfg.gravity = 0;
  World w(cfg);
  Body& b = w.add_body(sphere_spec(0.2, 1));
  GeomSpec g;
  g.shape = Shape::box(0.3, 0.3, 0.3);
  g.offset.position = {0.1, 0, 0};
  w.add_geom(b, g);
  for (int i = 0; i < 20; ++i) w.step();
  EXPECT_EQ(w.last_contacts(), 0);
  EXPECT_LT(speed(b), 1e-12);
}

// a static obstacle block, 1 x 1 x 0.5 m, standing on the ground at the origin
void add_block(World& w) {
  GeomSpec block;
  block.shape = Shape::box(1, 1, 0.5);
  block.offset.position = {0, 0, 0.25};
  block.category = category::obstacle;
  w.add_static(block);
}

// a sphere dropped onto a static obstacle block standing on the ground
double rest_height(std::uint32_t mask) {
  World w;
  w.add_ground();
  add_block(w);
  BodySpec s = sphere_spec(0.1, 1.0);
  s.geom.mask = mask;
  Body& b = w.add_body(s);
  for (int i = 0; i < 300; ++i) w.step();
  return b.position()[2];
}

TEST(World, CategoriesFilterCollisions) {
  EXPECT_NEAR(rest_height(category::all), 0.6, 5e-3);     // lands on the block
  EXPECT_NEAR(rest_height(category::ground), 0.1, 5e-3);  // falls through onto the ground
}

TEST(World, NonCollidingGeomFallsThrough) {
  World w;
  w.add_ground();
  BodySpec s = sphere_spec(0.1, 0.5);
  s.geom.collides = false;
  Body& b = w.add_body(s);
  for (int i = 0; i < 100; ++i) w.step();
  EXPECT_LT(b.position()[2], -1.0);
}

TEST(World, OverlapsFindShapesBuiltIntoEachOtherAndChangeNothing) {
  // a ball sunk 0.2 m into the block, one resting on the ground 5 mm deep, and two joined balls
  // overlapping: only the first pair counts, and looking changes no state
  WorldConfig cfg;
  World w(cfg);
  w.add_ground();
  add_block(w);
  w.add_body(sphere_spec(0.1, 0.4, "sunk"));  // the block's top is at 0.5
  BodySpec rest = sphere_spec(0.1, 0.095, "resting");
  rest.pose.position = {3, 0, 0.095};
  w.add_body(rest);
  BodySpec j1 = sphere_spec(0.2, 1, "joined_a"), j2 = sphere_spec(0.2, 1, "joined_b");
  j1.pose.position = {-3, 0, 1};
  j2.pose.position = {-2.7, 0, 1};
  Body& a = w.add_body(j1);
  Body& b = w.add_body(j2);
  w.add_ball(a, &b, {-2.85, 0, 1});
  const auto before = w.state_hash();
  const auto found = w.overlaps(0.01);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].second, "'sunk'");
  EXPECT_EQ(found[0].first, "a static box at (0, 0, 0.25) m");
  EXPECT_NEAR(found[0].depth, 0.2, 1e-9);
  EXPECT_EQ(w.state_hash(), before);
  EXPECT_EQ(w.last_contacts(), 0);
  // the start check throws InputError naming the pair, unless overlaps are allowed
  try {
    w.check_start_overlaps();
    ADD_FAILURE() << "no error for a body built into the block";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'sunk'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("world.allow_overlap=true"), std::string::npos);
  }
  cfg.allow_overlap = true;
  World allowed(cfg);
  allowed.add_ground();
  add_block(allowed);
  allowed.add_body(sphere_spec(0.1, 0.4, "sunk"));
  EXPECT_EQ(allowed.check_start_overlaps().size(), 1u);
  // the resting ball alone, 5 mm deep, is within the tolerance
  World fine;
  fine.add_ground();
  fine.add_body(rest);
  EXPECT_TRUE(fine.check_start_overlaps().empty());
}

TEST(World, ExportsVisibleShapesWithPoses) {
  World w;
  w.add_ground();
  BodySpec s;
  s.name = "cap";
  s.geom.shape = Shape::capsule(0.1, 0.5);
  s.pose = {{1, 2, 3}, {0, 0, 1, 0, 1, 0, -1, 0, 0}};
  s.geom.colour = {0.1f, 0.2f, 0.3f, 1};
  s.geom.group = 7;
  Body& b = w.add_body(s);
  GeomSpec hidden;
  hidden.shape = Shape::box(1, 1, 1);
  hidden.visible = false;
  w.add_geom(b, hidden);
  GeomSpec offset;
  offset.shape = Shape::sphere(0.05);
  offset.offset.position = {0, 0, 0.5};  // along the body's z, which is world x
  w.add_geom(b, offset);
  GeomSpec wall;
  wall.shape = Shape::cylinder(0.2, 1);
  wall.offset.position = {5, 0, 0.5};
  w.add_static(wall);

  Scene scene;
  scene.has_ground = false;
  w.export_scene(scene);
  ASSERT_EQ(scene.shapes.size(), 3u);
  EXPECT_TRUE(scene.has_ground);
  const SceneShape& c = scene.shapes[0];
  EXPECT_EQ(c.kind, ShapeKind::capsule);
  EXPECT_DOUBLE_EQ(c.size[0], 0.1);
  EXPECT_DOUBLE_EQ(c.size[1], 0.5);
  EXPECT_EQ(c.group, 7);
  EXPECT_FLOAT_EQ(c.colour.g, 0.2f);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c.pose.position[i], (Vec3{1, 2, 3})[i], 1e-12);
  const Mat3 expect = {0, 0, 1, 0, 1, 0, -1, 0, 0};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(c.pose.rotation[i], expect[i], 1e-12);
  EXPECT_EQ(scene.shapes[1].kind, ShapeKind::sphere);
  EXPECT_NEAR(scene.shapes[1].pose.position[0], 1.5, 1e-12);
  EXPECT_NEAR(scene.shapes[1].pose.position[2], 3.0, 1e-12);
  EXPECT_EQ(scene.shapes[2].kind, ShapeKind::cylinder);
  EXPECT_NEAR(scene.shapes[2].pose.position[0], 5.0, 1e-12);

  World empty;
  Scene s2;
  empty.export_scene(s2);
  EXPECT_FALSE(s2.has_ground);
}

TEST(World, BodyPoseAndMass) {
  World w;
  BodySpec s;
  s.name = "b";
  s.geom.shape = Shape::box(1, 2, 3);
  s.mass = 2.5;
  s.pose.position = {1, 0, 0};
  Body& b = w.add_body(s);
  EXPECT_EQ(b.name(), "b");
  EXPECT_DOUBLE_EQ(b.mass(), 2.5);
  const Vec3 p = b.to_world({0, 1, 0});
  EXPECT_NEAR(p[0], 1, 1e-12);
  EXPECT_NEAR(p[1], 1, 1e-12);
  b.set_velocity({1, 2, 3}, {0, 0, 1});
  EXPECT_DOUBLE_EQ(b.linear_velocity()[1], 2);
  EXPECT_DOUBLE_EQ(b.angular_velocity()[2], 1);
  ASSERT_EQ(w.bodies().size(), 1u);
}

TEST(World, GeometryIsCheckedBeforeAnythingIsBuilt) {
  World w;
  auto message = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  BodySpec bad = sphere_spec(0, 1, "flat");
  EXPECT_NE(message([&] { w.add_body(bad); }).find("body 'flat'.geom.shape.radius"),
            std::string::npos);
  BodySpec shifted = sphere_spec(0.1, 1, "shifted");
  shifted.geom.offset.position = {0.1, 0, 0};
  EXPECT_NE(message([&] { w.add_body(shifted); }).find("body 'shifted'.geom.offset"),
            std::string::npos);
  GeomSpec plane;
  plane.shape = {ShapeKind::plane, {0, 0, 0}};
  EXPECT_NE(message([&] { w.add_static(plane); }).find("static geom.shape"), std::string::npos);
  GeomSpec slippery;
  slippery.material.friction = -1;
  EXPECT_NE(message([&] { w.add_static(slippery); }).find("material.friction"), std::string::npos);
  EXPECT_TRUE(w.bodies().empty());
  Scene scene;
  w.export_scene(scene);
  EXPECT_TRUE(scene.shapes.empty());
}

TEST(World, FixedJointToWorldHoldsAndReleases) {
  World w;
  Body& b = w.add_body(sphere_spec(0.1, 1));
  Joint& j = w.add_fixed(b, nullptr);
  for (int i = 0; i < 50; ++i) w.step();
  EXPECT_NEAR(b.position()[2], 1, 1e-3);
  w.remove_joint(j);
  for (int i = 0; i < 50; ++i) w.step();
  EXPECT_LT(b.position()[2], 0.9);
}

TEST(World, JointReadsAndEffort) {
  WorldConfig cfg;
  cfg.gravity = 0;
  World w(cfg);
  Body& b = w.add_body(box_spec("arm", {0.2, 0.05, 0.05}, {0.1, 0, 1}));
  Joint& h = w.add_hinge(b, nullptr, {0, 0, 1}, {0, 0, 1});
  EXPECT_EQ(h.kind(), JointKind::hinge);
  EXPECT_NEAR(h.position(), 0, 1e-12);
  // a velocity motor turns it at the commanded rate
  h.set_motor(0, 1.0, 100);
  for (int i = 0; i < 100; ++i) w.step();
  EXPECT_NEAR(h.velocity(), 1.0, 1e-3);
  EXPECT_NEAR(h.position(), 1.0, 2e-2);
  // limits stop it
  h.set_limits(0, -0.5, 1.2);
  for (int i = 0; i < 100; ++i) w.step();
  EXPECT_LT(h.position(), 1.25);
  // slider: a force moves it along its axis
  Body& b2 = w.add_body(box_spec("slide", {0.2, 0.05, 0.05}, {0, 3, 1}));
  Joint& sl = w.add_slider(b2, nullptr, {1, 0, 0});
  sl.add_effort(0, 1.0);
  w.step();
  EXPECT_NEAR(sl.velocity(), 0.01, 1e-6);
  EXPECT_GT(sl.position(), 0);
}

// a hinge's angle is kept between reads of the same pose; a pose set between steps must show
TEST(World, HingeAngleFollowsAPoseSetBetweenSteps) {
  WorldConfig cfg;
  cfg.gravity = 0;
  World w(cfg);
  Body& base = w.add_body(box_spec("base", {0.2, 0.2, 0.2}, {0, 0, 0}));
  Body& arm = w.add_body(box_spec("arm", {0.2, 0.2, 0.2}, {0.3, 0, 0}));
  Joint& h = w.add_hinge(base, &arm, {0.15, 0, 0}, {0, 0, 1});
  EXPECT_NEAR(h.position(), 0, 1e-12);
  // turn the arm by 0.4 rad about z, and then the base by 0.1 rad, without a step
  auto about_z = [](double a) {
    return Mat3{std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1};
  };
  arm.set_pose({{0.3, 0, 0}, about_z(0.4)});
  const double turned = h.position();
  EXPECT_NEAR(std::abs(turned), 0.4, 1e-12);
  base.set_pose({{0, 0, 0}, about_z(0.1)});
  EXPECT_NEAR(std::abs(h.position()), 0.3, 1e-12);
  EXPECT_EQ(h.position() > 0, turned > 0);
  // and the value read twice is the same
  EXPECT_EQ(h.position(), h.position());
}

TEST(WorldConfig, ValidateNamesMemberAndValue) {
  WorldConfig c;
  EXPECT_NO_THROW(c.validate());
  c.timestep = 0;
  try {
    c.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "world.timestep: 0 is out of range [1e-04, 0.1]");
  }
  WorldConfig d;
  d.quick_iterations = 0;
  EXPECT_THROW(d.validate(), InputError);
  EXPECT_THROW(World{d}, InputError);
  WorldConfig r;
  r.quick_relaxation = 2;
  try {
    r.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "world.quick_relaxation: 2 is out of range (0, 2)");
  }
  Material m;
  EXPECT_NO_THROW(m.validate());
  m.stiffness = 0;
  EXPECT_THROW(m.validate(), InputError);
}

TEST(WorldConfig, QuickStepSettingsReachTheSolver) {
  WorldConfig c;
  c.quick_iterations = 8;
  c.quick_relaxation = 1.0;
  World w(c);
  EXPECT_EQ(dWorldGetQuickStepNumIterations(impl_of(w).world), 8);
  EXPECT_DOUBLE_EQ(dWorldGetQuickStepW(impl_of(w).world), 1.0);
}

TEST(WorldConfig, BindSetsMembers) {
  WorldConfig c;
  Material m;
  ParamTable t;
  c.bind(t);
  m.bind(t, "ground");
  EXPECT_EQ(t.get("world.stepper"), "quick");
  t.set("world.stepper", "step");
  EXPECT_EQ(c.stepper, Stepper::step);
  t.set("world.timestep", "0.005");
  EXPECT_DOUBLE_EQ(c.timestep, 0.005);
  t.set("world.quick_iterations", "12");
  EXPECT_EQ(c.quick_iterations, 12);
  t.set("world.quick_relaxation", "1");
  EXPECT_DOUBLE_EQ(c.quick_relaxation, 1.0);
  EXPECT_THROW(t.set("world.quick_relaxation", "0"), InputError);
  EXPECT_THROW(t.set("world.timestep", "1"), InputError);
  t.set("ground.friction", "0.3");
  EXPECT_DOUBLE_EQ(m.friction, 0.3);
  for (const char* n : {"world.gravity", "world.erp", "world.cfm", "world.max_contacts",
                        "world.max_speed", "world.max_angular_speed", "ground.stiffness",
                        "ground.damping", "ground.bounce", "ground.slip"})
    EXPECT_TRUE(t.has(n)) << n;
  EXPECT_FALSE(t.has("world.step"));
  for (const auto& p : t.params()) EXPECT_FALSE(p.description.empty()) << p.name;
}

TEST(WorldConfig, TheOldStepKeyNamesTimestep) {
  WorldConfig c;
  ParamTable t;
  c.bind(t);
  try {
    t.set("world.step", "0.02");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "world.step: renamed to world.timestep");
  }
  EXPECT_DOUBLE_EQ(c.timestep, 0.01);
  // under another prefix the rename follows it
  WorldConfig d;
  ParamTable u;
  d.bind(u, "sim.world");
  try {
    u.set("sim.world.step", "0.02");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "sim.world.step: renamed to sim.world.timestep");
  }
}

TEST(World, TwoWorldsCoexist) {
  auto a = std::make_unique<World>();
  {
    World b;
    b.add_ground();
    b.add_body(sphere_spec(0.1, 0.5));
    b.step();
  }
  a->add_ground();
  Body& s = a->add_body(sphere_spec(0.1, 0.5));
  for (int i = 0; i < 10; ++i) a->step();
  EXPECT_LT(s.position()[2], 0.5);
}

TEST(World, BodiesSayWhatTouchedThemInTheLastStep) {
  World w;
  w.add_ground();
  // a block of the obstacle category on the ground, a ball that falls onto it, a ball that
  // falls onto the ground beside it, and a third resting on the second
  add_block(w);
  Body& on_block = w.add_body(sphere_spec(0.1, 1.0, "on_block"));
  BodySpec low = sphere_spec(0.1, 0.3, "low");
  low.pose.position = {2, 0, 0.3};
  Body& on_ground = w.add_body(low);
  BodySpec high = sphere_spec(0.1, 0.6, "high");
  high.pose.position = {2, 0, 0.6};
  Body& stacked = w.add_body(high);
  EXPECT_EQ(on_block.touching(), 0u);
  // in the air: nothing; then each what it rests on (the stack stays put: a ball balanced on a
  // ball exactly above it)
  w.step();
  EXPECT_EQ(on_block.touching(), 0u);
  EXPECT_EQ(on_ground.touching(), 0u);
  for (int i = 0; i < 100; ++i) w.step();
  EXPECT_EQ(on_block.touching(), category::obstacle);
  EXPECT_EQ(on_ground.touching(), category::ground | category::robot);
  EXPECT_EQ(stacked.touching(), category::robot);
  // lifted away: the flags go with the next step
  on_block.set_pose({{5, 5, 3}, {1, 0, 0, 0, 1, 0, 0, 0, 1}});
  w.step();
  EXPECT_EQ(on_block.touching(), 0u);
}
