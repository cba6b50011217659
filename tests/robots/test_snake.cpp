// test_snake.cpp: the five snakes: sensors and motors, rest, servo tracking, a drop, the
// hurling snake's push and displacement sensors and its coiled start, and the long snake's
// alternating hinges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "playful/robots/snake/snake.hpp"

namespace playful::physics {
namespace {

WorldConfig world_config(Stepper stepper = Stepper::quick) {
  WorldConfig w;
  w.stepper = stepper;
  return w;
}

SnakeConfig snake_config(SnakeKind kind, int segments = 10) {
  SnakeConfig c;
  c.kind = kind;
  c.segments = segments;
  return c;
}

double speed_of(const Body& b) {
  const Vec3 v = b.linear_velocity();
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

double max_speed(const ServoRobot& robot) {
  double v = 0;
  for (const Body* b : robot.bodies()) v = std::max(v, speed_of(*b));
  return v;
}

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// steps `seconds` with constant motor values
void run(World& world, Snake& snake, const std::vector<double>& y, double seconds) {
  snake.act(y);
  const int n = static_cast<int>(std::lround(seconds / world.config().timestep));
  for (int i = 0; i < n; ++i) world.step();
}

constexpr SnakeKind kServoKinds[] = {SnakeKind::planar, SnakeKind::servo3d, SnakeKind::flatfoot,
                                     SnakeKind::alternating};
constexpr SnakeKind kAllKinds[] = {SnakeKind::planar, SnakeKind::servo3d, SnakeKind::flatfoot,
                                   SnakeKind::hurling, SnakeKind::alternating};

TEST(Snake, MotorAndSensorCounts) {
  struct Case {
    SnakeKind kind;
    std::size_t motors;
    std::size_t sensors;
    int dof;
  };
  for (const Case& k : {Case{SnakeKind::planar, 9, 9, 9}, Case{SnakeKind::servo3d, 18, 18, 18},
                        Case{SnakeKind::flatfoot, 18, 18, 18}, Case{SnakeKind::hurling, 2, 2, 27},
                        Case{SnakeKind::alternating, 9, 9, 9}}) {
    World world(world_config());
    world.add_ground();
    Snake snake(world, snake_config(k.kind));
    EXPECT_EQ(snake.motor_count(), k.motors);
    EXPECT_EQ(snake.sensor_count(), k.sensors);
    EXPECT_EQ(snake.dof(), k.dof);
    EXPECT_EQ(snake.bodies().size(), 10u);
  }
  World world(world_config());
  Snake planar(world, snake_config(SnakeKind::planar, 4));
  EXPECT_EQ(planar.motor_names(), (std::vector<std::string>{"yaw_0", "yaw_1", "yaw_2"}));
  Snake s3(world, snake_config(SnakeKind::servo3d, 3));
  EXPECT_EQ(s3.motor_names(), (std::vector<std::string>{"yaw_0", "pitch_0", "yaw_1", "pitch_1"}));
  Snake hurl(world, snake_config(SnakeKind::hurling, 3));
  EXPECT_EQ(hurl.motor_names(), (std::vector<std::string>{"push_x", "push_y"}));
  EXPECT_EQ(hurl.sensor_names(), (std::vector<std::string>{"head_dx", "head_dy"}));
  EXPECT_NEAR(Snake(world, snake_config(SnakeKind::planar)).mass(), 1.0, 1e-9);
  EXPECT_NEAR(Snake(world, snake_config(SnakeKind::flatfoot)).mass(), 8 * 0.1 + 2 * 0.3, 1e-9);
  EXPECT_NEAR(Snake(world, snake_config(SnakeKind::hurling)).mass(), 10.0, 1e-9);
}

TEST(Snake, ConfigValidatesAndBinds) {
  SnakeConfig c;
  ParamTable table;
  c.bind(table);
  EXPECT_EQ(table.params().size(), 21u);
  table.set("snake.kind", "alternating");
  EXPECT_EQ(c.kind, SnakeKind::alternating);
  table.set("snake.kind", "hurling");
  EXPECT_EQ(c.kind, SnakeKind::hurling);
  table.set("snake.segments", "40");
  EXPECT_EQ(c.segments, 40);
  EXPECT_THROW(table.set("snake.segments", "1"), InputError);
  SnakeConfig bad;
  bad.segment_radius = -0.5;
  try {
    bad.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("segment_radius"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-0.5"), std::string::npos) << e.what();
  }
}

TEST(Snake, RestsStillWithMotorsAtZero) {
  for (SnakeKind kind : kAllKinds) {
    World world(world_config());
    world.add_ground();
    Snake snake(world, snake_config(kind));
    const std::vector<double> zero(snake.motor_count(), 0.0);
    run(world, snake, zero, 2.0);
    const Vec3 start = snake.main_body().position();
    const Vec3 head = snake.head().position();
    double fastest = 0;
    snake.act(zero);
    for (int i = 0; i < 1000; ++i) {
      world.step();
      fastest = std::max(fastest, max_speed(snake));
    }
    EXPECT_LT(fastest, 0.01) << snake.name();
    EXPECT_LT(distance(start, snake.main_body().position()), 0.01) << snake.name();
    EXPECT_LT(distance(head, snake.head().position()), 0.01) << snake.name();
    std::vector<double> x(snake.sensor_count());
    snake.sense(x);
    for (double v : x) EXPECT_NEAR(v, 0.0, 0.05) << snake.name();
  }
}

TEST(Snake, EachServoReachesItsTarget) {
  // servo tracking alone: no gravity, no ground, the middle of three segments held, so that each
  // joint swings one end segment (a longer free chain overshoots: 1 N m brakes it slowly)
  for (SnakeKind kind : kServoKinds) {
    WorldConfig w;
    w.gravity = 0;
    World world(w);
    Snake snake(world, snake_config(kind, 3));
    snake.hold(true);
    const std::size_t m = snake.motor_count();
    std::vector<double> y(m);
    std::vector<double> x(m);
    for (std::size_t i = 0; i < m; ++i) {
      for (double target : {0.8, -0.8}) {
        y.assign(m, 0.0);
        y[i] = target;
        run(world, snake, y, 2.0);
        snake.sense(x);
        EXPECT_NEAR(x[i], target, 0.1) << snake.name() << " " << snake.motor_names()[i];
      }
    }
  }
}

TEST(Snake, CurlsOnTheGround) {
  // every yaw servo at 0.8 curls the snake sideways. At gravity 3 the 1 N m servos nearly reach
  // their targets; at 9.81 the ground friction (0.8) holds them at about half way.
  for (double gravity : {3.0, 9.81}) {
    for (SnakeKind kind : {SnakeKind::planar, SnakeKind::servo3d}) {
      WorldConfig w;
      w.gravity = gravity;
      World world(w);
      world.add_ground();
      Snake snake(world, snake_config(kind));
      const double straight = distance(snake.head().position(), snake.bodies().back()->position());
      std::vector<double> y(snake.motor_count(), 0.0);
      for (std::size_t i = 0; i < y.size(); ++i)
        if (snake.motor_names()[i].rfind("yaw", 0) == 0) y[i] = 0.8;
      ASSERT_NO_THROW(run(world, snake, y, 3.0));
      const double curled = distance(snake.head().position(), snake.bodies().back()->position());
      EXPECT_LT(curled, (gravity < 5 ? 0.6 : 0.9) * straight) << snake.name() << " g " << gravity;
      EXPECT_LT(max_speed(snake), 0.1) << snake.name();
    }
  }
}

TEST(FlatFootedSnake, LiftsItsFootAtGravityThree) {
  // the broad feet pin the ends: in the plane it cannot curl, but its end joints lift a foot
  // and the segments next to it. (At 9.81 the 1 N m servos cannot lift anything.)
  WorldConfig w;
  w.gravity = 3;
  World world(w);
  world.add_ground();
  Snake snake(world, snake_config(SnakeKind::flatfoot));
  std::vector<double> y(18, 0.0);
  for (std::size_t i = 1; i < 18; i += 2) y[i] = 0.8;
  ASSERT_NO_THROW(run(world, snake, y, 3.0));
  double highest = 0;
  for (const Body* b : snake.bodies()) highest = std::max(highest, b->position()[2]);
  EXPECT_GT(highest, 0.5);
  EXPECT_LT(max_speed(snake), 0.5);
}

TEST(Snake, DroppedFromAHeightLandsCalmly) {
  for (SnakeKind kind : kAllKinds) {
    for (Stepper stepper : {Stepper::quick, Stepper::step}) {
      World world(world_config(stepper));
      world.add_ground();
      Snake snake(world, snake_config(kind), {0, 0, 0.3});
      const std::vector<double> zero(snake.motor_count(), 0.0);
      double fastest = 0;
      snake.act(zero);
      for (int i = 0; i < 300; ++i) {
        ASSERT_NO_THROW(world.step()) << snake.name();
        fastest = std::max(fastest, max_speed(snake));
      }
      EXPECT_LT(fastest, 4.0) << snake.name();
      EXPECT_LT(max_speed(snake), 0.05) << snake.name();
    }
  }
}

TEST(HurlingSnake, PushMovesTheHeadAndTheSensorsSeeIt) {
  World world(world_config());
  world.add_ground();
  Snake snake(world, snake_config(SnakeKind::hurling));
  std::vector<double> x(2);
  run(world, snake, {0.0, 0.0}, 0.5);
  snake.sense(x);
  const Vec3 before = snake.head().position();
  // push sideways (+y) for 1 s with two physics steps per control step
  double sum_dy = 0;
  for (int k = 0; k < 50; ++k) {
    snake.act(std::vector<double>{0.0, 1.0});
    for (int s = 0; s < 2; ++s) {
      world.step();
    }
    snake.sense(x);
    sum_dy += x[1];
  }
  const Vec3 after = snake.head().position();
  EXPECT_GT(after[1] - before[1], 0.05);
  // the displacements per control step add up to the whole displacement
  EXPECT_NEAR(sum_dy / 20, after[1] - before[1], 1e-9);
  // the sensor is the displacement since the previous sense() times the gain
  const Vec3 p1 = snake.head().position();
  snake.act(std::vector<double>{0.0, 1.0});
  world.step();
  snake.sense(x);
  const Vec3 p2 = snake.head().position();
  EXPECT_NEAR(x[0], (p2[0] - p1[0]) * 20, 1e-12);
  EXPECT_NEAR(x[1], (p2[1] - p1[1]) * 20, 1e-12);
}

TEST(HurlingSnake, ItsStateIsTheHeadsLastPositionAndRestoresExactly) {
  // two snakes pushed alike; the second takes the first's world and state at 1 s and then reads
  // the same displacements, bit for bit
  auto push = [](World& world, Snake& snake, std::vector<double>& x, int steps) {
    for (int k = 0; k < steps; ++k) {
      snake.act(std::vector<double>{0.3 + 0.01 * k, -0.7});
      world.step();
      snake.sense(x);
    }
  };
  World a(world_config());
  a.add_ground();
  Snake sa(a, snake_config(SnakeKind::hurling));
  World b(world_config());
  b.add_ground();
  Snake sb(b, snake_config(SnakeKind::hurling));
  std::vector<double> xa(2), xb(2);
  push(a, sa, xa, 100);
  const std::vector<double> state = sa.state();
  ASSERT_EQ(state.size(), 2u);
  EXPECT_EQ(state[0], sa.head().position()[0]);
  EXPECT_EQ(state[1], sa.head().position()[1]);
  b.restore(a.state());
  sb.restore_state(state);
  push(a, sa, xa, 50);
  push(b, sb, xb, 50);
  EXPECT_EQ(xa, xb);
  EXPECT_EQ(sa.state(), sb.state());

  // without the state (a checkpoint from before it) the head is taken where it is: the next
  // displacement is 0, the snake goes on
  b.restore(a.state());
  sb.restore_state({});
  sb.sense(xb);
  EXPECT_EQ(xb, (std::vector<double>{0, 0}));
  EXPECT_EQ(sb.state(), sa.state());

  // a state of another size, or one no run has, is bad input
  EXPECT_THROW(sb.restore_state(std::vector<double>{1, 2, 3}), InputError);
  EXPECT_THROW(sb.restore_state(std::vector<double>{std::nan(""), 0}), InputError);
  EXPECT_THROW(sb.restore_state(std::vector<double>{0, 1e308}), InputError);
}

TEST(Snake, AServoSnakeHasNoStateOfItsOwn) {
  for (const SnakeKind kind : kServoKinds) {
    World world(world_config());
    world.add_ground();
    Snake snake(world, snake_config(kind));
    EXPECT_TRUE(snake.state().empty());
    EXPECT_NO_THROW(snake.restore_state({}));
    EXPECT_THROW(snake.restore_state(std::vector<double>{0.5}), InputError);
  }
}

TEST(HurlingSnake, PushActsOnEveryPhysicsStep) {
  // the push is a step hook: two physics steps after one act() give twice the momentum of one
  auto momentum_after = [](int steps) {
    WorldConfig w;
    w.gravity = 0;
    World world(w);
    Snake snake(world, snake_config(SnakeKind::hurling, 2));
    snake.act(std::vector<double>{1.0, 0.0});
    for (int s = 0; s < steps; ++s) world.step();
    double p = 0;
    for (const Body* b : snake.bodies()) p += b->mass() * b->linear_velocity()[0];
    return p;
  };
  const double one = momentum_after(1);
  EXPECT_NEAR(one, 3.0 * 0.01, 1e-9);
  EXPECT_NEAR(momentum_after(2), 2 * one, 1e-9);
  EXPECT_NEAR(momentum_after(5), 5 * one, 1e-9);
}

TEST(HurlingSnake, PushStopsWhenTheSnakeIsGone) {
  WorldConfig w;
  w.gravity = 0;
  World world(w);
  const Body* head = nullptr;
  {
    Snake snake(world, snake_config(SnakeKind::hurling, 2));
    snake.act(std::vector<double>{1.0, 0.0});
    head = &snake.head();
  }
  world.step();
  EXPECT_EQ(head->linear_velocity()[0], 0.0);
}

// lays a hurling snake in the plane with its ball joints bent by `bend` (rad, head to tail, + to
// the left), the head at `head`: each ball's pose is set so that its two joint anchors, fixed in
// the ball 0.19 m either side of its centre, meet the neighbours' anchors exactly
void coil(Snake& snake, const std::vector<double>& bend, const Vec3& head) {
  const double half = snake.config().ball_spacing / 2;
  const auto& balls = snake.bodies();
  Vec3 centre = head;
  double heading = 0;
  for (std::size_t i = 0; i < balls.size(); ++i) {
    if (i > 0) {
      const Vec3 anchor = sub(centre, scale({std::cos(heading), std::sin(heading), 0}, half));
      heading += bend[i - 1];
      centre = sub(anchor, scale({std::cos(heading), std::sin(heading), 0}, half));
    }
    balls[i]->set_pose({centre, axis_angle({0, 0, 1}, heading)});
    balls[i]->set_velocity({0, 0, 0}, {0, 0, 0});
  }
}

TEST(HurlingSnake, CoiledStartUncoils) {
  // the pose the jam left the snake in (seeds 1-3 of the snake program, after about 150 s): the
  // head folded back over its neighbour (joint 0 bent by 150 degrees, the two balls' centres
  // 0.1 m apart) and pressed against the third ball, the rest of the chain curled; then 10 s of
  // a weak push (0.3 N, a brain at its noise level) towards the coil. Before the fix (no
  // neighbour contacts, the balls' friction 0.8) the joined balls overlap, the body holds the
  // pose and the head stays wedged against ball 2; now (neighbour contacts and the original's
  // friction) the fold cannot last: the head comes out of it and swings about its neighbour
  struct Outcome {
    double head_moved;  // m, from the start of the push to its end
    double head_to_2;   // m, between the centres of the head and ball 2 at the end
  };
  auto from_coil = [](bool before_the_fix) {
    World world(world_config());
    world.add_ground();
    SnakeConfig c = snake_config(SnakeKind::hurling);
    if (before_the_fix) {
      c.neighbour_contacts = false;
      c.ball_friction = 0.8;
    }
    Snake snake(world, c);
    // joint 0 folded by 150 degrees, joint 1 by 48 so that the head meets ball 2, the rest 20
    constexpr double deg = std::numbers::pi / 180;
    std::vector<double> bend(9, 20 * deg);
    bend[0] = 150 * deg;
    bend[1] = 48 * deg;
    coil(snake, bend, {0, 0, c.ball_radius + 0.001});
    EXPECT_LT(distance(snake.bodies()[0]->position(), snake.bodies()[2]->position()),
              2 * c.ball_radius + 0.001);
    run(world, snake, {0.0, 0.0}, 0.5);
    const Vec3 start = snake.head().position();
    run(world, snake, {0.0, -0.1}, 10.0);
    return Outcome{distance(start, snake.head().position()),
                   distance(snake.bodies()[0]->position(), snake.bodies()[2]->position())};
  };
  const double touching = 2 * SnakeConfig{}.ball_radius;
  // the body as it is: the head leaves the coil
  const Outcome free = from_coil(false);
  EXPECT_GT(free.head_moved, 0.2);
  EXPECT_GT(free.head_to_2, touching + 0.2);
  // the body before the fix: the head stays wedged
  const Outcome jammed = from_coil(true);
  EXPECT_LT(jammed.head_moved, 0.05);
  EXPECT_LT(jammed.head_to_2, touching + 0.01);
}

TEST(LongSnake, TwentySixSegmentsGiveTwentyFiveServos) {
  World world(world_config());
  world.add_ground();
  Snake snake(world, snake_config(SnakeKind::alternating, 26));
  EXPECT_EQ(snake.name(), "longsnake");
  EXPECT_EQ(snake.motor_count(), 25u);
  EXPECT_EQ(snake.sensor_count(), 25u);
  EXPECT_EQ(snake.dof(), 25);
  EXPECT_EQ(snake.bodies().size(), 26u);
  EXPECT_NEAR(snake.mass(), 26 * 0.1, 1e-9);
  // yaw on even joints, pitch on odd ones, head to tail; the sensors are the servos
  const auto names = snake.motor_names();
  ASSERT_EQ(names.size(), 25u);
  for (std::size_t i = 0; i < names.size(); ++i)
    EXPECT_EQ(names[i], (i % 2 == 0 ? "yaw_" : "pitch_") + std::to_string(i));
  EXPECT_EQ(snake.sensor_names(), names);
  // laid straight along x, segment_length apart, the main body in the middle
  for (std::size_t i = 0; i + 1 < snake.bodies().size(); ++i)
    EXPECT_NEAR(snake.bodies()[i]->position()[0] - snake.bodies()[i + 1]->position()[0], 0.8,
                1e-12);
  EXPECT_EQ(&snake.main_body(), snake.bodies()[13]);
  EXPECT_EQ(&snake.head(), snake.bodies()[0]);
}

TEST(LongSnake, YawTurnsInThePlanePitchInTheVertical) {
  // three segments, the middle one held, no gravity: joint 0 (yaw) swings the head about the
  // vertical, joint 1 (pitch) swings the tail about the lateral axis. The sensor is the angle the
  // segment's centre has turned through, over the range, and the other coordinate stays put
  WorldConfig w;
  w.gravity = 0;
  World world(w);
  SnakeConfig c = snake_config(SnakeKind::alternating, 3);
  Snake snake(world, c);
  snake.hold(true);
  const Vec3 head0 = snake.head().position();
  const Vec3 tail0 = snake.bodies().back()->position();
  const Vec3 front_joint{c.segment_length / 2, 0, head0[2]};
  const Vec3 back_joint{-c.segment_length / 2, 0, tail0[2]};
  std::vector<double> x(2);
  double yaw_sign = 0, pitch_sign = 0;
  for (double target : {0.8, -0.8, 0.4}) {
    run(world, snake, {target, 0.0}, 2.0);
    snake.sense(x);
    EXPECT_NEAR(x[0], target, 0.1) << target;
    const Vec3 head = snake.head().position();
    // the head points along +x: its angle from +x in the x-y plane
    const double yaw = std::atan2(head[1] - front_joint[1], head[0] - front_joint[0]);
    EXPECT_NEAR(std::abs(yaw), std::abs(x[0]) * c.joint_range, 1e-3) << target;
    EXPECT_NEAR(head[2], head0[2], 1e-6) << target;
    EXPECT_NEAR(snake.bodies().back()->position()[2], tail0[2], 1e-6) << target;
    // the same sign convention at every target
    const double s = yaw / x[0] > 0 ? 1 : -1;
    if (yaw_sign != 0) {
      EXPECT_EQ(s, yaw_sign) << target;
    }
    yaw_sign = s;

    run(world, snake, {0.0, target}, 2.0);
    snake.sense(x);
    EXPECT_NEAR(x[1], target, 0.1) << target;
    const Vec3 tail = snake.bodies().back()->position();
    // the tail points along -x: its angle is measured from -x, in the x-z plane
    const double pitch = std::atan2(tail[2] - back_joint[2], back_joint[0] - tail[0]);
    EXPECT_NEAR(std::abs(pitch), std::abs(x[1]) * c.joint_range, 1e-3) << target;
    EXPECT_NEAR(tail[1], tail0[1], 1e-6) << target;
    EXPECT_NEAR(snake.head().position()[1], head0[1], 1e-6) << target;
    const double sp = pitch / x[1] > 0 ? 1 : -1;
    if (pitch_sign != 0) {
      EXPECT_EQ(sp, pitch_sign) << target;
    }
    pitch_sign = sp;
  }
}

TEST(LongSnake, PitchServoLiftsTwoLightSegmentsAtFullGravity) {
  // pitch_1 carries the head and the segment behind it. With the long_snake program's segments
  // (0.5 m, 0.05 kg) lifting both takes 0.05 g (0.25 + 0.75) = 0.49 N m, within the 1 N m servo:
  // one sign raises the head to 0.75 sin(0.8 pi/4) = 0.44 m above its rest, the other presses it
  // into the floor. With the reference segments (0.8 m, 0.1 kg) it takes 0.1 g (0.4 + 1.2) =
  // 1.57 N m, and the head stays down. (Held up longer, the raised head tips the round snake
  // onto its side within a few seconds.)
  auto head_rise = [](double length, double radius, double mass, double target) {
    World world(world_config());
    world.add_ground();
    SnakeConfig c = snake_config(SnakeKind::alternating, 26);
    c.segment_length = length;
    c.segment_radius = radius;
    c.segment_mass = mass;
    Snake snake(world, c);
    std::vector<double> y(25, 0.0);
    run(world, snake, y, 1.0);
    const double rest = snake.head().position()[2];
    y[1] = target;
    run(world, snake, y, 1.5);
    EXPECT_LT(max_speed(snake), 0.05) << length << " " << target;
    return snake.head().position()[2] - rest;
  };
  const double up = head_rise(0.5, 0.1, 0.05, 0.8);
  const double down = head_rise(0.5, 0.1, 0.05, -0.8);
  EXPECT_NEAR(std::max(up, down), 0.75 * std::sin(0.8 * std::numbers::pi / 4), 0.03);
  EXPECT_LT(std::min(up, down), 0.02);
  EXPECT_LT(head_rise(0.8, 0.16, 0.1, 0.8), 0.02);
  EXPECT_LT(head_rise(0.8, 0.16, 0.1, -0.8), 0.02);
}

}  // namespace
}  // namespace playful::physics
