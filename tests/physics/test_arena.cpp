// test_arena.cpp: the arenas: rings and crossings of the barrier squares, walls that stop a
// rolling ball and let a flying one pass over a low barrier, and validation of the configs.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "playful/physics/arena.hpp"
#include "playful/physics/world.hpp"

using namespace playful;
using namespace playful::physics;

namespace {

// a ball of radius 0.1 resting on the floor at (x, y) with a velocity
Body& add_ball(World& w, double x, double y, const Vec3& velocity) {
  BodySpec s;
  s.name = "ball";
  s.geom.shape = Shape::sphere(0.1);
  s.mass = 1.0;
  s.pose.position = {x, y, 0.1};
  Body& b = w.add_body(s);
  b.set_velocity(velocity, {0, 0, 0});
  return b;
}

// runs `seconds` of physics and returns the largest x the ball reached
double run_max_x(World& w, const Body& b, double seconds) {
  double max_x = b.position()[0];
  const int steps = static_cast<int>(seconds / w.config().timestep);
  for (int i = 0; i < steps; ++i) {
    w.step();
    max_x = std::max(max_x, b.position()[0]);
  }
  return max_x;
}

// true when validating `config` throws an InputError naming `needle`
template <class Config>
bool rejects(const Config& config, const std::string& needle) {
  try {
    config.validate();
  } catch (const InputError& e) {
    return std::string(e.what()).find(needle) != std::string::npos;
  }
  return false;
}

}  // namespace

TEST(BarrierArena, RingCountsBarriersInsideTheMaxNorm) {
  World w;
  const BarrierArena a(w);
  EXPECT_EQ(a.barrier_count(), 3);
  EXPECT_EQ(a.name(), "barriers");
  // the start and points short of barrier 1's centre line (2.1) in every direction
  EXPECT_EQ(a.ring({0, 0, 0}), 0);
  EXPECT_EQ(a.ring({2.05, 0, 0}), 0);
  EXPECT_EQ(a.ring({0, -2.05, 0}), 0);
  // the diagonal: max(|x|, |y|) counts, not the Euclidean distance (2.69 here)
  EXPECT_EQ(a.ring({1.9, 1.9, 0}), 0);
  EXPECT_EQ(a.ring({-1.9, 1.9, 0.5}), 0);
  // beyond each barrier's centre line, along both axes and the diagonals
  for (const auto& [r, expected] :
       {std::pair{2.15, 1}, std::pair{4.15, 2}, std::pair{6.15, 3}, std::pair{7.5, 3}}) {
    EXPECT_EQ(a.ring({r, 0, 0}), expected) << r;
    EXPECT_EQ(a.ring({-r, 0, 0}), expected) << r;
    EXPECT_EQ(a.ring({0, r, 0}), expected) << r;
    EXPECT_EQ(a.ring({0, -r, 0}), expected) << r;
    EXPECT_EQ(a.ring({r, r, 0}), expected) << r;
    EXPECT_EQ(a.ring({-r, r, 0}), expected) << r;
    EXPECT_EQ(a.ring({r, -r, 0}), expected) << r;
    EXPECT_EQ(a.ring({-r, -r, 0}), expected) << r;
    // a smaller other coordinate does not change it
    EXPECT_EQ(a.ring({r, 0.3 * r, 0}), expected) << r;
  }
  // just short of barrier 2 and 3
  EXPECT_EQ(a.ring({4.05, 1, 0}), 1);
  EXPECT_EQ(a.ring({1, 6.05, 0}), 2);
}

TEST(BarrierArena, RingFollowsTheConfiguredPositions) {
  World w;
  BarrierArenaConfig c;
  c.positions = {1.0, 2.0, 3.0};
  c.outer_position = 4.0;
  const BarrierArena a(w, c);
  EXPECT_EQ(a.ring({0.9, 0, 0}), 0);
  EXPECT_EQ(a.ring({1.1, 0, 0}), 1);
  EXPECT_EQ(a.ring({2.1, 0, 0}), 2);
  EXPECT_EQ(a.ring({3.1, 0, 0}), 3);
}

TEST(BarrierArena, CrossedNeedsTheMarginBeyondTheOuterFace) {
  World w;
  const BarrierArena a(w);
  // barrier 1: outer face at 2.1 + 0.1, crossed beyond 2.2 + 0.5
  EXPECT_FALSE(a.crossed(0, {2.15, 0, 0}));  // on the wall
  EXPECT_FALSE(a.crossed(0, {2.69, 0, 0}));
  EXPECT_TRUE(a.crossed(0, {2.71, 0, 0}));
  EXPECT_TRUE(a.crossed(0, {0, -2.71, 0}));
  EXPECT_TRUE(a.crossed(0, {-2.71, 2.71, 0}));
  EXPECT_FALSE(a.crossed(0, {2.5, 2.5, 0}));
  // barriers 2 and 3: beyond 4.7 and 6.7
  EXPECT_FALSE(a.crossed(1, {4.69, 0, 0}));
  EXPECT_TRUE(a.crossed(1, {4.71, 0, 0}));
  EXPECT_FALSE(a.crossed(2, {0, 6.69, 0}));
  EXPECT_TRUE(a.crossed(2, {0, 6.71, 0}));
  // a point in ring 1 has not crossed barrier 2
  EXPECT_FALSE(a.crossed(1, {3.0, 0, 0}));
  EXPECT_THROW((void)a.crossed(3, {0, 0, 0}), std::out_of_range);
}

TEST(BarrierArena, DescribesItsBarriersThenTheOuterWall) {
  for (const bool outer : {true, false}) {
    World w;
    BarrierArenaConfig c;
    c.outer_wall = outer;
    const BarrierArena a(w, c);
    EXPECT_EQ(a.barrier_count(), 3);
    EXPECT_DOUBLE_EQ(a.cross_margin(), c.cross_margin);
    ASSERT_EQ(a.rings().size(), outer ? 4u : 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const Ring& r = a.rings()[i];
      EXPECT_TRUE(r.barrier);
      EXPECT_DOUBLE_EQ(r.half_size, c.positions[i]);
      EXPECT_DOUBLE_EQ(r.height, c.heights[i]);
      EXPECT_DOUBLE_EQ(r.thickness, c.thickness);
    }
    if (outer) {
      EXPECT_FALSE(a.rings()[3].barrier);
      EXPECT_DOUBLE_EQ(a.rings()[3].half_size, c.outer_position);
      EXPECT_DOUBLE_EQ(a.rings()[3].height, c.outer_height);
    }
    // the outer wall divides no rings: beyond it is still ring 3
    EXPECT_EQ(a.ring({9, 0, 0}), 3);
  }
}

TEST(BarrierArena, CrossMarginIsAParameter) {
  World w;
  BarrierArenaConfig c;
  c.cross_margin = 0;
  c.thickness = 0.4;
  const BarrierArena a(w, c);
  // outer face of barrier 1 at 2.1 + 0.2
  EXPECT_FALSE(a.crossed(0, {2.29, 0, 0}));
  EXPECT_TRUE(a.crossed(0, {2.31, 0, 0}));
}

TEST(BarrierArena, HighBarrierStopsARollingBall) {
  World w;
  BarrierArenaConfig c;
  c.heights = {0.5, 0.5, 0.5};
  const BarrierArena a(w, c);
  Body& ball = add_ball(w, 1.0, 0, {3, 0, 0});
  const double max_x = run_max_x(w, ball, 3.0);
  // it reached the wall (inner face at 2.0) and stayed inside
  EXPECT_GT(max_x, 1.85);
  EXPECT_LT(max_x, 2.0);
  EXPECT_EQ(a.ring(ball.position()), 0);
}

TEST(BarrierArena, LowBarrierDoesNotStopAFlyingBall) {
  World w;
  const BarrierArena a(w);  // barrier 1 stands 0.06 high
  Body& ball = add_ball(w, 1.0, 0, {3, 0, 3});
  run_max_x(w, ball, 1.0);
  EXPECT_EQ(a.ring(ball.position()), 1);
  EXPECT_TRUE(a.crossed(0, ball.position()));
}

TEST(BarrierArena, SameThrowStoppedByAHighBarrier) {
  World w;
  BarrierArenaConfig c;
  c.heights = {2.0, 2.5, 3.0};
  c.outer_height = 3.5;
  const BarrierArena a(w, c);
  Body& ball = add_ball(w, 1.0, 0, {3, 0, 3});
  const double max_x = run_max_x(w, ball, 1.0);
  EXPECT_LT(max_x, 2.0);
  EXPECT_EQ(a.ring(ball.position()), 0);
}

TEST(BarrierArena, OuterWallIsOptional) {
  // a ball rolled from ring 3 outwards is stopped by the outer wall only when it is built
  for (const bool outer : {true, false}) {
    World w;
    BarrierArenaConfig c;
    c.outer_wall = outer;
    c.outer_height = 0.5;
    const BarrierArena a(w, c);
    Body& ball = add_ball(w, 7.0, 0, {3, 0, 0});
    const double max_x = run_max_x(w, ball, 3.0);
    if (outer)
      EXPECT_LT(max_x, 8.0);
    else
      EXPECT_GT(max_x, 8.5);
  }
}

TEST(WalledSquare, RingAndWalls) {
  World w;
  WalledSquareConfig c;
  c.half_size = 2.0;
  const WalledSquare a(w, c);
  EXPECT_EQ(a.barrier_count(), 1);
  ASSERT_EQ(a.rings().size(), 1u);
  EXPECT_DOUBLE_EQ(a.rings()[0].half_size, 2.0);
  EXPECT_TRUE(a.rings()[0].barrier);
  EXPECT_FALSE(a.crossed(0, {2.05, 0, 0}));  // within the wall
  EXPECT_TRUE(a.crossed(0, {2.15, 0, 0}));   // beyond its outer face (no margin)
  EXPECT_EQ(a.ring({0, 0, 0}), 0);
  EXPECT_EQ(a.ring({1.9, -1.9, 0}), 0);
  EXPECT_EQ(a.ring({2.1, 0, 0}), 1);
  EXPECT_EQ(a.ring({0, -2.1, 0}), 1);
  // a ball rolled at the wall stays inside
  Body& ball = add_ball(w, 0, 0, {3, 0, 0});
  const double max_x = run_max_x(w, ball, 3.0);
  EXPECT_GT(max_x, 1.7);
  EXPECT_LT(max_x, 1.9);
}

TEST(WalledSquare, WithoutWallsIsAnOpenFloor) {
  // the same ball, rolled at where the wall would be, passes it
  World w;
  WalledSquareConfig c;
  c.half_size = 2.0;
  c.walls = false;
  const WalledSquare a(w, c);
  EXPECT_EQ(a.name(), "floor");
  EXPECT_EQ(a.barrier_count(), 0);
  EXPECT_TRUE(a.rings().empty());
  EXPECT_EQ(a.ring({2.1, 0, 0}), 0);
  Body& ball = add_ball(w, 0, 0, {3, 0, 0});
  EXPECT_GT(run_max_x(w, ball, 3.0), 4.0);
}

TEST(FlatFloor, HoldsABallAndHasNoRings) {
  World w;
  const FlatFloor a(w);
  EXPECT_EQ(a.barrier_count(), 0);
  EXPECT_TRUE(a.rings().empty());
  EXPECT_THROW((void)a.crossed(0, {0, 0, 0}), std::out_of_range);
  EXPECT_EQ(a.ring({100, -100, 0}), 0);
  Body& ball = add_ball(w, 0, 0, {3, 0, 0});
  const double max_x = run_max_x(w, ball, 3.0);
  EXPECT_GT(max_x, 5.0);
  EXPECT_NEAR(ball.position()[2], 0.1, 0.01);
}

TEST(FlatFloor, RollingFrictionSlowsARollingBallAsTheTorqueSays) {
  // a solid ball rolling on a floor whose contacts resist rolling with a torque rho N slows at
  // a = (5/7) rho g / r (I = 2/5 m r^2); without it, it keeps its speed
  for (double rho : {0.0, 0.005}) {
    World w;
    FloorConfig c;
    c.ground.rolling = rho;
    const FlatFloor a(w, c);
    Body& ball = add_ball(w, 0, 0, {3, 0, 0});
    // sliding at first: the floor's friction turns it into rolling within half a second
    auto speed_after = [&](double seconds) {
      const int steps = static_cast<int>(seconds / w.config().timestep + 0.5);
      for (int i = 0; i < steps; ++i) w.step();
      return ball.linear_velocity()[0];
    };
    const double v1 = speed_after(1.0);
    const double v3 = speed_after(2.0);
    const double expected = 5.0 / 7.0 * rho * w.config().gravity / 0.1;
    EXPECT_NEAR((v1 - v3) / 2.0, expected, 0.1 * expected + 0.005) << "rho " << rho;
  }
}

TEST(ArenaValidation, BarrierConfigNamesTheBadValue) {
  BarrierArenaConfig ok;
  EXPECT_NO_THROW(ok.validate());
  BarrierArenaConfig c = ok;
  c.positions = {2.1, 2.0, 6.1};
  EXPECT_TRUE(rejects(c, "arena.barrier_positions: barrier 2 at 2 is not beyond barrier 1"));
  c = ok;
  c.positions = {2.1, 4.1, 4.2};  // closer than the thickness
  EXPECT_TRUE(rejects(c, "arena.barrier_positions: barrier 3 at 4.2 is not beyond barrier 2"));
  c = ok;
  c.positions = {0.05, 4.1, 6.1};
  EXPECT_TRUE(rejects(c, "arena.barrier_positions: 0.05"));
  c = ok;
  c.heights[0] = 0;
  EXPECT_TRUE(rejects(c, "arena.barrier_heights: 0 in"));
  c = ok;
  c.heights[2] = -1;
  EXPECT_TRUE(rejects(c, "arena.barrier_heights: -1 in"));
  // a height for every barrier, and at least one barrier
  c = ok;
  c.heights = {0.06, 0.21};
  EXPECT_TRUE(rejects(c, "arena.barrier_heights: 2 heights for 3 barriers"));
  c = ok;
  c.positions = {2.1, 4.1, 6.1, 7.1};
  EXPECT_TRUE(rejects(c, "arena.barrier_heights: 3 heights for 4 barriers"));
  c = ok;
  c.positions.clear();
  c.heights.clear();
  EXPECT_TRUE(rejects(c, "arena.barrier_positions"));
  c = ok;
  c.positions.assign(BarrierArenaConfig::max_barriers + 1, 1.0);
  EXPECT_TRUE(rejects(c, "arena.barrier_positions"));
  c = ok;
  c.thickness = 0;
  EXPECT_TRUE(rejects(c, "arena.thickness"));
  c = ok;
  c.outer_position = 6.2;
  EXPECT_TRUE(rejects(c, "arena.outer_position"));
  c.outer_wall = false;  // no outer wall: its position does not matter
  EXPECT_NO_THROW(c.validate());
  c = ok;
  c.cross_margin = -0.1;
  EXPECT_TRUE(rejects(c, "arena.cross_margin"));
  c = ok;
  c.wall.friction = -1;
  EXPECT_THROW(c.validate(), InputError);
  // the arena validates before building
  World w;
  c = ok;
  c.heights[1] = 0;
  EXPECT_THROW(BarrierArena(w, c), InputError);
}

TEST(ArenaValidation, BarrierListsFromTheCommandLine) {
  BarrierArenaConfig c;
  ParamTable t;
  c.bind(t, "arena");
  EXPECT_EQ(t.get("arena.barrier_positions"), "2.1,4.1,6.1");
  EXPECT_EQ(t.get("arena.barrier_heights"), "0.06,0.21,0.36");
  // five barriers, the outer wall beyond the last
  t.set("arena.barrier_positions", "1.1,2.1,3.1,4.1,5.1");
  t.set("arena.barrier_heights", "0.05,0.1,0.15,0.2,0.25");
  EXPECT_NO_THROW(t.validate());
  EXPECT_EQ(c.positions, (std::vector<double>{1.1, 2.1, 3.1, 4.1, 5.1}));
  World w;
  const BarrierArena a(w, c);
  EXPECT_EQ(a.barrier_count(), 5);
  ASSERT_EQ(a.rings().size(), 6u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(a.rings()[i].half_size, c.positions[i]);
    EXPECT_DOUBLE_EQ(a.rings()[i].height, c.heights[i]);
  }
  EXPECT_EQ(a.ring({4.5, -0.3, 0}), 4);
  EXPECT_EQ(a.ring({0, 7, 0}), 5);
  EXPECT_TRUE(a.crossed(4, {5.8, 0, 0}));
  EXPECT_THROW((void)a.crossed(5, {0, 0, 0}), std::out_of_range);
  // the outer wall must lie beyond the last barrier
  t.set("arena.barrier_positions", "2,4,6,8,10");
  t.set("arena.barrier_heights", "0.1,0.2,0.3,0.4,0.5");
  try {
    t.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "arena.outer_position: 8.1 is not beyond the last barrier at 10 plus "
                 "arena.thickness");
  }
  t.set("arena.outer_position", "12");
  EXPECT_NO_THROW(t.validate());
  // a list that is empty, too long or out of range is refused as it is set
  EXPECT_THROW(t.set("arena.barrier_positions", ""), InputError);
  EXPECT_THROW(t.set("arena.barrier_positions", "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17"),
               InputError);
  EXPECT_NO_THROW(t.set("arena.barrier_heights", "1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1"));
  EXPECT_THROW(t.set("arena.barrier_heights", "0.1,0"), InputError);
}

TEST(ArenaValidation, TheOldBarrierKeysNameTheirLists) {
  BarrierArenaConfig c;
  ParamTable t;
  c.bind(t, "arena");
  for (const char* n : {"1", "2", "3"}) {
    const std::string i(n);
    for (const auto& [old_key, new_key] :
         {std::pair<std::string, std::string>{"arena.barrier" + i + "_position",
                                              "arena.barrier_positions"},
          {"arena.barrier" + i + "_height", "arena.barrier_heights"}}) {
      EXPECT_FALSE(t.has(old_key)) << old_key;
      try {
        t.set(old_key, "1");
        ADD_FAILURE() << old_key << " accepted";
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), old_key + ": renamed to " + new_key);
      }
    }
  }
}

TEST(ArenaValidation, WalledSquareConfigNamesTheBadValue) {
  WalledSquareConfig ok;
  EXPECT_NO_THROW(ok.validate());
  WalledSquareConfig c = ok;
  c.half_size = 0.1;
  EXPECT_TRUE(rejects(c, "arena.half_size"));
  c = ok;
  c.wall_height = 0;
  EXPECT_TRUE(rejects(c, "arena.wall_height"));
  c = ok;
  c.wall_thickness = 50;
  EXPECT_TRUE(rejects(c, "arena.wall_thickness"));
  World w;
  EXPECT_THROW(WalledSquare(w, c), InputError);
  FloorConfig f;
  f.ground.friction = -1;
  EXPECT_THROW(FlatFloor(w, f), InputError);
}
