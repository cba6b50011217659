// the metrics: leaving rest, falls, barrier crossings, the feet on the barriers, legged events
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "../core/experiment_rig.hpp"
#include "../robots/rig.hpp"
#include "playful/base/files.hpp"
#include "playful/params.hpp"
#include "playful/physics/arena.hpp"
#include "playful/robots/crawler/crawler.hpp"
#include "playful/robots/dog/dog.hpp"
#include "playful/sim/analysis/barrier_metrics.hpp"
#include "playful/sim/analysis/legged.hpp"
#include "playful/sim/analysis/metrics.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/output/recorder.hpp"

using namespace playful;

using playful::test::Rig;

TEST(Metrics, LeftRestOnlyWhenMoving) {
  // a sine-driven body is active at once; a constant one never leaves rest
  for (auto kind : {sim::BrainKind::sine, sim::BrainKind::constant}) {
    Rig rig(1, kind);
    sim::StandardMetrics m(*rig.experiment);
    rig.experiment->add_observer(m);
    for (int i = 0; i < 500; ++i) rig.experiment->step();
    if (kind == sim::BrainKind::sine) {
      // the first full window after the settling time already shows the motion
      const sim::MetricsConfig c;
      const double first = rig.experiment->config().hold_time + c.rest_settle + c.rest_window;
      ASSERT_TRUE(m.left_rest().has_value());
      EXPECT_GE(*m.left_rest(), first - 0.05);
      EXPECT_LT(*m.left_rest(), first + 0.5);
    } else {
      EXPECT_FALSE(m.left_rest().has_value());
      EXPECT_LT(m.activity(), 0.01);
    }
  }
}

// a sink that keeps the numbers it is given
struct NumberSink : sim::MetricsSink {
  void number(const std::string& name, std::optional<double> value) override {
    numbers_[name] = value;
  }
  void numbers(const std::string&, std::span<const std::optional<double>>) override {}
  std::map<std::string, std::optional<double>> numbers_;
};

TEST(Metrics, FallsAndTheActivityWhileStanding) {
  // a sine-driven dog (active at once, no support box) laid on its back at 6 s: one fall,
  // lasting to the end
  physics::World world(physics::WorldConfig{}, 2);
  physics::FlatFloor floor(world);
  physics::DogConfig dc;
  dc.support_box = false;
  physics::Dog dog(world, dc);
  sim::BrainConfig bc;
  bc.kind = sim::BrainKind::sine;
  auto brain = sim::make_brain(dog.sensor_count(), dog.motor_count(), bc);
  sim::Experiment e(world, dog, *brain, &floor, {}, 2);
  sim::StandardMetrics standard(e);
  sim::FallMetrics falls(0.3, 0.7, true);
  e.add_observer(standard);
  e.add_observer(falls);
  falls.attach(standard);
  double standing = 0, all = 0;
  int standing_n = 0, all_n = 0;
  bool fallen = false;
  while (e.time() < 12 - 1e-9) {
    if (std::abs(e.time() - 6) < 1e-9) physics::test::lay_over(dog, std::numbers::pi, 0.2);
    e.step();
    // the same hysteresis, and the standard activity summed while not fallen
    const double up = up_axis(dog.main_body().pose().rotation)[2];
    fallen = fallen ? up <= 0.7 : up < 0.3;
    if (!standard.activity_measured()) continue;
    all += standard.activity();
    ++all_n;
    if (!fallen) {
      standing += standard.activity();
      ++standing_n;
    }
  }
  ASSERT_TRUE(fallen);
  NumberSink sink;
  falls.report(sink);
  standard.report(sink);
  const auto& n = sink.numbers_;
  EXPECT_EQ(n.at("falls"), 1.0);
  EXPECT_EQ(n.at("recoveries"), 0.0);
  EXPECT_NEAR(*n.at("fallen_fraction"), 0.5, 0.01);
  EXPECT_NEAR(*n.at("longest_fall_s"), 6, 0.05);
  EXPECT_FALSE(n.at("median_recovery_s").has_value());
  ASSERT_GT(standing_n, 100);
  EXPECT_NEAR(*n.at("mean_activity_standing"), standing / standing_n, 1e-12);
  EXPECT_NEAR(*n.at("mean_activity"), all / all_n, 1e-12);
  // the activity of the upturned half is left out: the two means differ
  EXPECT_GT(std::abs(*n.at("mean_activity_standing") - *n.at("mean_activity")), 1e-3);
  // not attached, it reports no standing activity
  sim::FallMetrics alone;
  NumberSink quiet;
  alone.report(quiet);
  EXPECT_EQ(quiet.numbers_.count("mean_activity_standing"), 0u);
}

// a sink that keeps the arrays it is given
struct ArraySink : sim::MetricsSink {
  void number(const std::string&, std::optional<double>) override {}
  void numbers(const std::string& name, std::span<const std::optional<double>> values) override {
    arrays[name].assign(values.begin(), values.end());
  }
  std::map<std::string, std::vector<std::optional<double>>> arrays;
};

TEST(Metrics, FiveBarriersFromTheCommandLine) {
  // the arena's lists set as --set sets them: barriers at 2, 4, .. 10, the outer wall at 12
  physics::BarrierArenaConfig arena;
  ParamTable t;
  arena.bind(t, "arena");
  t.set("arena.barrier_positions", "2,4,6,8,10");
  t.set("arena.barrier_heights", "0.1,0.2,0.3,0.4,0.5");
  t.set("arena.outer_position", "12");
  physics::World world(physics::WorldConfig{}, 1);
  physics::BarrierArena barriers(world, arena);
  ASSERT_EQ(barriers.barrier_count(), 5);
  physics::Crawler robot(world, {}, {0, 1, 0});
  control::ConstantController brain(robot.sensor_count(), robot.motor_count());
  sim::Experiment e(world, robot, brain, &barriers, {}, 1);
  sim::BarrierMetrics m(barriers);
  e.add_observer(m);
  // carried outwards a ring at a time: ring k at y = 2k + 1, between barriers k and k + 1 (the
  // crawler lies along x, from -0.3 to 1.5)
  for (int k = 0; k <= 5; ++k) {
    if (k > 0)
      for (physics::Body* b : robot.bodies()) {
        Pose p = b->pose();
        p.position[1] += 2;
        b->set_pose(p);
      }
    for (int i = 0; i < 20; ++i) e.step();
    EXPECT_EQ(barriers.ring(robot.main_body().position()), k);
  }
  ArraySink sink;
  m.report(sink);
  const auto& crossed = sink.arrays.at("barrier_crossed_s");
  const auto& rings = sink.arrays.at("time_in_ring_s");
  ASSERT_EQ(crossed.size(), 5u);
  ASSERT_EQ(rings.size(), 6u);
  double last = 0, total = 0;
  for (std::size_t i = 0; i < 5; ++i) {
    ASSERT_TRUE(crossed[i]) << i;
    EXPECT_GT(*crossed[i], last) << i;
    last = *crossed[i];
    EXPECT_EQ(m.crossed(static_cast<int>(i)), crossed[i]);
  }
  for (const auto& r : rings) {
    ASSERT_TRUE(r);
    EXPECT_GT(*r, 0);
    total += *r;
  }
  EXPECT_NEAR(total, e.time(), 1e-9);
  // between two crossings: the time in the ring between them
  const auto& linger = sink.arrays.at("linger_s");
  ASSERT_EQ(linger.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(linger[i]) << i;
    EXPECT_NEAR(*linger[i], *crossed[i + 1] - *crossed[i], 1e-12) << i;
    EXPECT_NEAR(*linger[i], *rings[i + 1], 0.05) << i;
  }
  // the crawler has no feet: no fraction of time with a foot on a barrier
  for (const auto& f : sink.arrays.at("foot_on_barrier_fraction")) EXPECT_FALSE(f);
}

// the fraction of the first ring's time with a foot on a barrier, for the dog standing at rest
// in the middle of the barrier arena on the ground, or on a plate of the obstacle category
double foot_on_barrier(bool on_plate) {
  physics::World world(physics::WorldConfig{}, 1);
  physics::BarrierArena arena(world, physics::BarrierArenaConfig{});
  if (on_plate) {
    physics::GeomSpec plate;
    plate.shape = physics::Shape::box(3, 3, 0.02);
    plate.offset.position = {0, 0, 0.01};
    plate.category = physics::category::obstacle;
    world.add_static(plate);
  }
  physics::Dog dog(world, physics::DogConfig{}, {0, 0, 0.02});
  control::ConstantController brain(dog.sensor_count(), dog.motor_count());
  sim::Experiment e(world, dog, brain, &arena, {}, 1);
  sim::BarrierMetrics m(arena);
  e.add_observer(m);
  for (int i = 0; i < 300; ++i) e.step();
  ArraySink sink;
  m.report(sink);
  const auto& f = sink.arrays.at("foot_on_barrier_fraction");
  EXPECT_EQ(f.size(), 4u);
  EXPECT_FALSE(f[1]) << "a ring never entered";
  return f[0].value_or(-1);
}

TEST(Metrics, FootOnBarrierCountsTheFeetsContactsWithObstacles) {
  EXPECT_EQ(foot_on_barrier(false), 0.0);
  EXPECT_GT(foot_on_barrier(true), 0.9);
}

TEST(Metrics, BarrierMetricsAreSizedByTheArena) {
  // a flat floor has no barriers and one ring, which holds all the time
  Rig rig(1, sim::BrainKind::constant);
  sim::BarrierMetrics m(rig.floor);
  rig.experiment->add_observer(m);
  for (int i = 0; i < 50; ++i) rig.experiment->step();
  ArraySink sink;
  m.report(sink);
  EXPECT_TRUE(sink.arrays.at("barrier_crossed_s").empty());
  ASSERT_EQ(sink.arrays.at("time_in_ring_s").size(), 1u);
  EXPECT_NEAR(*sink.arrays.at("time_in_ring_s")[0], rig.experiment->time(), 1e-9);
  EXPECT_THROW((void)m.crossed(0), std::out_of_range);
}

// the dog on the floor, a constant brain, LeggedMetrics watching; `setup` acts on it after 2 s
// of standing, then it runs `seconds` more
std::map<std::string, std::optional<double>> legged_after(
    const std::function<void(physics::Dog&)>& setup, double seconds) {
  physics::World world(physics::WorldConfig{}, 1);
  physics::FlatFloor floor(world, physics::FloorConfig{});
  physics::Dog dog(world, physics::DogConfig{});
  control::ConstantController brain(dog.sensor_count(), dog.motor_count());
  sim::Experiment e(world, dog, brain, &floor, {}, 1);
  sim::LeggedMetrics m;
  e.add_observer(m);
  while (e.time() < 2.0) e.step();
  setup(dog);
  const double end = e.time() + seconds;
  while (e.time() < end) e.step();
  struct Sink : sim::MetricsSink {
    void number(const std::string& name, std::optional<double> v) override { values[name] = v; }
    void numbers(const std::string&, std::span<const std::optional<double>>) override {}
    std::map<std::string, std::optional<double>> values;
  } sink;
  m.report(sink);
  return sink.values;
}

TEST(Metrics, LeggedMetricsSeeNothingInAStandingDog) {
  const auto v = legged_after([](physics::Dog&) {}, 3.0);
  EXPECT_EQ(v.at("jumps"), 0.0);
  EXPECT_EQ(v.at("rears"), 0.0);
  EXPECT_EQ(v.at("hop_bouts"), 0.0);
  EXPECT_FALSE(v.at("first_jump_s"));
}

TEST(Metrics, LeggedMetricsCountAJumpAndItsHeight) {
  // every body thrown upwards at 3.5 m/s: the compliant legs stretch and the feet stay down for
  // about 0.1 s (at 2 m/s the front feet never leave the floor), then the trunk flies on from
  // about 0.8 m to 1.1 m (v^2 / 2g = 0.62 m from the throw)
  const auto v = legged_after(
      [](physics::Dog& dog) {
        for (physics::Body* b : dog.bodies()) b->set_velocity({0, 0, 3.5}, {0, 0, 0});
      },
      2.0);
  EXPECT_EQ(v.at("jumps"), 1.0);
  ASSERT_TRUE(v.at("max_jump_m"));
  EXPECT_GT(*v.at("max_jump_m"), 0.2);
  EXPECT_LT(*v.at("max_jump_m"), 0.62);
  ASSERT_TRUE(v.at("first_jump_s"));
  EXPECT_NEAR(*v.at("first_jump_s"), 2.1, 0.1);
}

TEST(Metrics, LeggedMetricsCountARearOnTheHindLegs) {
  // the whole dog turned nose up by 45 degrees about its hind feet and held there for 2 s
  const auto v = legged_after(
      [](physics::Dog& dog) {
        const Vec3 pivot = dog.feet()[2]->position();
        const Mat3 r = axis_angle({0, 1, 0}, -0.785);
        for (physics::Body* b : dog.bodies()) {
          Pose p = b->pose();
          p.position = add(pivot, rotate(r, sub(p.position, pivot)));
          p.rotation = multiply(r, p.rotation);
          b->set_pose(p);
        }
        dog.hold(true);
      },
      2.0);
  EXPECT_EQ(v.at("rears"), 1.0);
  ASSERT_TRUE(v.at("rear_s"));
  EXPECT_NEAR(*v.at("rear_s"), 2.0, 0.1);
  EXPECT_EQ(v.at("jumps"), 0.0);
}
