// test_ode_faults.cpp: ODE's fatal reports (its internal assertions, its errors) become C++
// exceptions instead of an abort: a fault inside a step is a DivergenceError naming the time and
// the body, the world it broke stops there, and ODE works on in the next world.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cstdint>
#include <string>

#include "physics/world_ode.hpp"  // internal: OdeFault
#include "playful/physics/world.hpp"

using namespace playful;
using namespace playful::physics;

namespace {

// a 1 kg ball resting on the ground
Body& add_ball(World& w, const std::string& name = "ball") {
  BodySpec s;
  s.name = name;
  s.geom.shape = Shape::sphere(0.1);
  s.mass = 1.0;
  s.pose.position = {0, 0, 0.1};
  return w.add_body(s);
}

// a world with the exact stepper and no speed bounds to speak of, so that ODE meets the state
// before the divergence check does
WorldConfig unbounded() {
  WorldConfig c;
  c.stepper = Stepper::step;
  c.max_speed = 1e9;
  c.max_angular_speed = 1e9;
  return c;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(OdeFaults, AnInternalErrorIsThrownNotAborted) {
  // the handlers are ODE's from the first world on; without them dDebug and dError abort
  World w;
  try {
    dDebug(d_ERR_IASSERT, "assertion \"%s\" failed", "x > 0");
    ADD_FAILURE() << "dDebug returned";
  } catch (const OdeFault& e) {
    EXPECT_EQ(std::string(e.what()), "ODE internal error 1: assertion \"x > 0\" failed");
  }
  try {
    dError(d_ERR_UASSERT, "bad argument %d\non two lines", 7);
    ADD_FAILURE() << "dError returned";
  } catch (const NumericalError& e) {
    EXPECT_EQ(std::string(e.what()), "ODE error 2: bad argument 7 on two lines");
  }
}

TEST(OdeFaults, AStateOdeCannotIntegrateEndsTheStepAsDiverged) {
  // a spin of 1e300 rad/s: ODE's quaternion update overflows and its normalisation asserts
  World w(unbounded());
  w.add_ground();
  Body& ball = add_ball(w);
  add_ball(w, "other").set_pose({{2, 0, 0.1}, kIdentity3});
  ball.set_velocity({0, 0, 0}, {1e300, 0, 0});
  try {
    w.step();
    ADD_FAILURE() << "the step went through";
  } catch (const DivergenceError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, "ODE internal error")) << what;
    EXPECT_TRUE(contains(what, "t = 0.01 s")) << what;
    EXPECT_EQ(e.body(), "ball") << what;
    EXPECT_EQ(e.time(), w.time());
  }
  EXPECT_EQ(w.steps(), 1u);
}

TEST(OdeFaults, AFaultedWorldStopsAndOdeWorksOnInTheNext) {
  // the reference: a ball dropped for 20 steps
  auto drop = [] {
    World w(unbounded(), 3);
    w.add_ground();
    add_ball(w).set_pose({{0, 0, 0.5}, kIdentity3});
    for (int i = 0; i < 20; ++i) w.step();
    return w.state_hash();
  };
  const std::uint64_t before = drop();

  // a world ODE failed in repeats its divergence, refuses a state, and goes without a crash
  {
    World w(unbounded(), 3);
    w.add_ground();
    Body& ball = add_ball(w);
    const WorldState start = w.state();
    ball.set_velocity({0, 0, 0}, {1e300, 0, 0});
    EXPECT_THROW(w.step(), DivergenceError);
    try {
      w.step();
      ADD_FAILURE() << "a faulted world stepped";
    } catch (const DivergenceError& e) {
      EXPECT_TRUE(contains(e.what(), "ODE internal error")) << e.what();
    }
    EXPECT_THROW(w.restore(start), InputError);
  }

  // the next world, and the one after the last world closed ODE, step as before
  EXPECT_EQ(drop(), before);
  EXPECT_EQ(drop(), before);
}

TEST(OdeFaults, FeatherweightServoLinksEndAsDivergedUnderTheDenseStepper) {
  // the crawler's chain of three capsules on two hinge servos, at a microgram and at a picogram
  // a segment: under dWorldStep ODE's own assertions stopped the process (its quaternion
  // normalisation, its LDLT factorisation); now each run ends with DivergenceError
  for (const double mass : {1e-9, 1e-12}) {
    WorldConfig c;
    c.stepper = Stepper::step;
    World w(c, 1);
    w.add_ground();
    const Mat3 along_x = {0, 0, 1, 0, 1, 0, -1, 0, 0};
    Body* segment[3];
    for (int i = 0; i < 3; ++i) {
      BodySpec s;
      s.name = "segment" + std::to_string(i);
      s.geom.shape = Shape::capsule(0.1, 0.4);
      s.mass = mass;
      s.pose = {{0.6 * i, 0, 0.1}, along_x};
      segment[i] = &w.add_body(s);
    }
    ServoConfig sc;
    sc.power = 1.0;
    sc.damping = 0.05;
    Servo* servo[2];
    for (int i = 0; i < 2; ++i)
      servo[i] = &w.add_servo(
          w.add_hinge(*segment[i], segment[i + 1], {0.6 * i + 0.3, 0, 0.1}, {0, 0, 1}), 0, sc);
    std::string what;
    try {
      for (int k = 0; k < 10000; ++k) {
        servo[0]->set_target((k / 25) % 2 ? 1 : -1);
        servo[1]->set_target((k / 40) % 2 ? -1 : 1);
        w.step();
      }
    } catch (const DivergenceError& e) {
      what = e.what();
    }
    EXPECT_TRUE(contains(what, "ODE internal error")) << mass << " kg: " << what;
  }
}

TEST(OdeFaults, RestoreRejectsAStateNoRunCouldHave) {
  // a hand-edited checkpoint's absurd but finite values are bad input, named, before ODE sees them
  World w;
  w.add_ground();
  add_ball(w);
  const WorldState good = w.state();
  auto rejects = [&w](const WorldState& s, const std::string& part) {
    try {
      w.restore(s);
      ADD_FAILURE() << "accepted, expected an error naming " << part;
    } catch (const InputError& e) {
      EXPECT_TRUE(contains(e.what(), part)) << e.what();
    }
  };
  WorldState s = good;
  s.bodies[0].position[0] = 1e308;
  rejects(s, "body 'ball' is at 1e+308 m, beyond 1e+06 m");
  s = good;
  s.bodies[0].position[2] = -2e6;
  rejects(s, "-2e+06 m");
  s = good;
  s.bodies[0].linear_velocity = {0, 300, 0};
  rejects(s, "linear speed 300 m/s beyond world.max_speed 200");
  s = good;
  s.bodies[0].angular_velocity = {0, 0, -1e5};
  rejects(s, "angular speed 1e+05 rad/s beyond world.max_angular_speed 2000");
  s = good;
  s.bodies[0].rotation[5] = 3;
  rejects(s, "rotation entry 3");

  // the bounds themselves are states a run can have
  s = good;
  s.bodies[0].position = {kMaxRestoredPosition, -kMaxRestoredPosition, 0.1};
  s.bodies[0].linear_velocity = {0, 0, 200};
  s.bodies[0].angular_velocity = {2000, 0, 0};
  EXPECT_NO_THROW(w.restore(s));
}
