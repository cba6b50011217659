// test_modes.cpp: the modes observer. The generic features against signals whose answer is
// known (a sinusoid's frequency, amplitude and phases; the participation ratio of independent
// channels; the predictive information of an AR(1) process), the gait patterns read from
// footfalls, and every label of every family: a body put into that state on purpose gets it,
// and a resting body gets rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "playful/control/controller.hpp"
#include "playful/math.hpp"
#include "playful/physics/arena.hpp"
#include "playful/robots/dog/dog.hpp"
#include "playful/robots/hexapod/hexapod.hpp"
#include "playful/robots/snake/snake.hpp"
#include "playful/robots/sphere/sphere.hpp"
#include "playful/robots/stamper/stamper.hpp"
#include "playful/robots/wheeled/wheeled.hpp"
#include "playful/sim/analysis/modes.hpp"
#include "playful/sim/core/experiment.hpp"

namespace {

using namespace playful;
using Labels = std::vector<std::string>;

// ---------------------------------------------------------------- generic features

TEST(ModesFeatures, ASinusoidsFrequencyAmplitudeAndPhases) {
  // three channels at 2 Hz, amplitudes 0.3, 0.4 and 0.5, each 0.6 rad behind the one before,
  // sampled at 20 Hz for 5 s (a whole number of periods: the peak falls on a bin)
  const std::size_t n = 3, k = 100;
  const double dt = 0.05;
  std::vector<double> x(k * n);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t c = 0; c < n; ++c)
      x[i * n + c] = 0.1 + (0.3 + 0.1 * static_cast<double>(c)) *
                               std::sin(2 * std::numbers::pi * 2.0 * static_cast<double>(i) * dt -
                                        0.6 * static_cast<double>(c));
  sim::FeatureWorkspace w(n, k, k);
  std::vector<double> phase(n);
  const auto g = w.window(x, k, dt, phase);
  EXPECT_NEAR(g.dominant_hz, 2.0, 1e-9);
  EXPECT_NEAR(g.dominant_amp, std::sqrt((0.09 + 0.16 + 0.25) / 3), 1e-6);
  EXPECT_NEAR(g.sync, 1.0, 1e-12);
  EXPECT_NEAR(std::remainder(phase[1] - phase[0], 2 * std::numbers::pi), -0.6, 1e-6);
  EXPECT_NEAR(std::remainder(phase[2] - phase[1], 2 * std::numbers::pi), -0.6, 1e-6);
  // the RMS deviation of sinusoids A sin: A / sqrt 2, over the channels
  EXPECT_NEAR(g.activity, std::sqrt((0.09 + 0.16 + 0.25) / 6), 1e-6);
}

TEST(ModesFeatures, ParticipationRatioCountsTheIndependentChannels) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss;
  const std::size_t n = 4, k = 4000;
  sim::FeatureWorkspace w(n, k, k);
  std::vector<double> phase(n);
  // two channels of equal variance, two constant: PR 2; all four copies of one signal: PR 1
  std::vector<double> two(k * n, 0.0), one(k * n);
  for (std::size_t i = 0; i < k; ++i) {
    two[i * n] = gauss(rng);
    two[i * n + 1] = gauss(rng);
    const double s = gauss(rng);
    for (std::size_t c = 0; c < n; ++c) one[i * n + c] = s;
  }
  EXPECT_NEAR(w.window(two, k, 0.05, phase).participation, 2.0, 0.1);
  EXPECT_NEAR(w.window(one, k, 0.05, phase).participation, 1.0, 1e-6);
}

TEST(ModesFeatures, PredictiveInformationOfAnAr1Process) {
  // x_{t+1} = a x_t + e: PI = -0.5 log(1 - a^2) per channel, independent channels add up
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  const std::size_t n = 2, k = 20000;
  const double a0 = 0.9, a1 = 0.5;
  std::vector<double> x(k * n, 0.0);
  for (std::size_t i = 1; i < k; ++i) {
    x[i * n] = a0 * x[(i - 1) * n] + gauss(rng);
    x[i * n + 1] = a1 * x[(i - 1) * n + 1] + gauss(rng);
  }
  sim::FeatureWorkspace w(n, 100, k);
  const double expected = -0.5 * std::log(1 - a0 * a0) - 0.5 * std::log(1 - a1 * a1);
  EXPECT_NEAR(w.predictive_information(x, k), expected, 0.03);
  // white noise carries none
  for (auto& v : x) v = gauss(rng);
  EXPECT_NEAR(w.predictive_information(x, k), 0.0, 0.01);
}

// ---------------------------------------------------------------- gaits from footfalls

// footfalls of a gait with a 0.8 s stride: each foot's touch-downs at its phase, over 5 s
sim::Footfalls footfalls(double fr, double hl, double hr, double duty, double flight) {
  sim::Footfalls f;
  const double phases[4] = {0, fr, hl, hr};
  for (std::size_t foot = 0; foot < 4; ++foot)
    for (double t = 0.1 + phases[foot] * 0.8; t < 5.0; t += 0.8) f.touchdowns[foot].push_back(t);
  f.duty.fill(duty);
  f.flight = flight;
  return f;
}

std::string gait(const sim::Footfalls& f) {
  const auto g = sim::read_gait(f, sim::ModesConfig{});
  return g.label ? g.label : "none";
}

TEST(ModesGaits, EachPatternIsRead) {
  EXPECT_EQ(gait(footfalls(0.5, 0.5, 0.0, 0.6, 0)), "trot");
  EXPECT_EQ(gait(footfalls(0.5, 0.0, 0.5, 0.6, 0)), "pace");
  EXPECT_EQ(gait(footfalls(0.0, 0.5, 0.5, 0.4, 0.1)), "bound");
  EXPECT_EQ(gait(footfalls(0.0, 0.0, 0.0, 0.3, 0.4)), "pronk");
  EXPECT_EQ(gait(footfalls(0.5, 0.75, 0.25, 0.7, 0)), "walk");
  // within the tolerance of 0.1 cycle, and not beyond it
  EXPECT_EQ(gait(footfalls(0.56, 0.44, 0.05, 0.6, 0)), "trot");
  EXPECT_EQ(gait(footfalls(0.65, 0.5, 0.0, 0.6, 0)), "none");
  const auto g = sim::read_gait(footfalls(0.5, 0.5, 0.0, 0.6, 0), sim::ModesConfig{});
  ASSERT_TRUE(g.stride_s);
  EXPECT_NEAR(*g.stride_s, 0.8, 1e-9);
}

TEST(ModesGaits, NoGaitWithoutItsConditions) {
  // all four in phase without flight is no pronk; a walk's phases with feet mostly up is no walk
  EXPECT_EQ(gait(footfalls(0.0, 0.0, 0.0, 0.6, 0)), "none");
  EXPECT_EQ(gait(footfalls(0.5, 0.75, 0.25, 0.4, 0)), "none");
  // too few strides, or strides too long
  sim::Footfalls two = footfalls(0.5, 0.5, 0.0, 0.6, 0);
  two.touchdowns[0].resize(2);
  EXPECT_EQ(gait(two), "none");
  sim::Footfalls slow;
  for (std::size_t f = 0; f < 4; ++f)
    for (double t = 0.1 + 1.25 * (f == 1 || f == 2); t < 15.0; t += 2.5)
      slow.touchdowns[f].push_back(t);
  slow.duty.fill(0.6);
  EXPECT_EQ(gait(slow), "none");
  EXPECT_FALSE(sim::read_gait(slow, sim::ModesConfig{}).stride_s);
}

TEST(ModesGaits, ThePhaseLockTellsSteadyFootfallsFromScatteredOnes) {
  // a trot whose front left stride varies by 15 % from cycle to cycle, the others keeping their
  // phase in each cycle: locked; the same strides with the other feet at random times: not
  sim::Footfalls steady, scattered;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(0.85, 1.15), anywhere(0, 1);
  const double phases[4] = {0, 0.5, 0.5, 0};
  double t = 0.1;
  while (t < 5.0) {
    const double stride = 0.8 * jitter(rng);
    for (std::size_t foot = 0; foot < 4; ++foot) {
      steady.touchdowns[foot].push_back(t + phases[foot] * stride);
      scattered.touchdowns[foot].push_back(t + (foot == 0 ? 0 : anywhere(rng)) * stride);
    }
    t += stride;
  }
  for (auto* f : {&steady, &scattered}) {
    for (auto& d : f->touchdowns) std::sort(d.begin(), d.end());
    f->duty.fill(0.6);
  }
  const auto a = sim::read_gait(steady, sim::ModesConfig{});
  const auto b = sim::read_gait(scattered, sim::ModesConfig{});
  EXPECT_GT(a.lock, 0.97);
  EXPECT_EQ(gait(steady), "trot");
  EXPECT_LT(b.lock, 0.6);
  EXPECT_EQ(gait(scattered), "none");
  // exact strides lock exactly
  EXPECT_NEAR(sim::read_gait(footfalls(0.5, 0.5, 0.0, 0.6, 0), sim::ModesConfig{}).lock, 1.0, 1e-9);
}

// six feet (front left, front right, middle left, middle right, hind left, hind right) with a
// 0.9 s stride, each at its phase after front left
std::string gait6(std::array<double, 5> phases) {
  sim::Footfalls f;
  f.feet = 6;
  const double all[6] = {0, phases[0], phases[1], phases[2], phases[3], phases[4]};
  for (std::size_t foot = 0; foot < 6; ++foot)
    for (double t = 0.1 + all[foot] * 0.9; t < 5.0; t += 0.9) f.touchdowns[foot].push_back(t);
  f.duty.fill(0.6);
  const auto g = sim::read_gait(f, sim::ModesConfig{});
  return g.label ? g.label : "none";
}

TEST(ModesGaits, SixLeggedPatternsAreRead) {
  // tripod: FL, MR, HL together, FR, ML, HR half a cycle later
  EXPECT_EQ(gait6({0.5, 0.5, 0.0, 0.0, 0.5}), "tripod");
  EXPECT_EQ(gait6({0.45, 0.55, 0.05, 0.95, 0.5}), "tripod");
  // tetrapod: pairs (FL, MR), (ML, HR), (HL, FR) a third apart
  EXPECT_EQ(gait6({2.0 / 3, 1.0 / 3, 0.0, 2.0 / 3, 1.0 / 3}), "tetrapod");
  // wave: hind to front on the left, then on the right, one foot at a time
  EXPECT_EQ(gait6({0.5, 5.0 / 6, 1.0 / 3, 2.0 / 3, 1.0 / 6}), "wave");
  // two left feet in one third is no tetrapod; all in phase is none of them
  EXPECT_EQ(gait6({2.0 / 3, 0.0, 1.0 / 3, 2.0 / 3, 1.0 / 3}), "none");
  EXPECT_EQ(gait6({0, 0, 0, 0, 0}), "none");
  // the six-legged labels replace the four-legged gaits
  const auto six = sim::mode_labels(physics::BodyFamily::legged, 6);
  EXPECT_NE(std::find(six.begin(), six.end(), std::string_view("tripod")), six.end());
  EXPECT_EQ(std::find(six.begin(), six.end(), std::string_view("trot")), six.end());
}

// ---------------------------------------------------------------- bodies put into each state

// a controller that writes fixed motor values
class Fixed : public control::Controller {
 public:
  Fixed(std::size_t n, std::vector<double> y) : Controller(n, y.size()), y_(std::move(y)) {}
  void step(std::span<const double>, std::span<double> y) override {
    std::copy(y_.begin(), y_.end(), y.begin());
  }
  void step_no_learning(std::span<const double> x, std::span<double> y) override { step(x, y); }

 private:
  std::vector<double> y_;
};

// what report() writes, by name
struct Report : sim::MetricsSink {
  void number(const std::string& name, std::optional<double> v) override { values[name] = v; }
  void numbers(const std::string&, std::span<const std::optional<double>>) override {}
  std::map<std::string, std::optional<double>> values;
};

// runs an experiment for `seconds` with the modes observer, `act` called before every step with
// the time; returns the observer's labels, `report` its metrics
Labels run_modes(physics::World& world, physics::Robot& robot, control::Controller& brain,
                 const physics::Arena* arena, double seconds,
                 const std::function<void(double)>& act = {}, Report* report = nullptr,
                 int control_interval = 1) {
  sim::ExperimentConfig ec;
  ec.control_interval = control_interval;
  sim::Experiment e(world, robot, brain, arena, ec, 1);
  sim::ModesObserver modes(e, sim::ModesConfig{}, seconds);
  e.add_observer(modes);
  while (e.time() < seconds - 1e-9) {
    if (act) act(e.time());
    e.step();
  }
  if (report) modes.report(*report);
  return modes.labels();
}

// true at the first step at or after `at` seconds, once
struct Once {
  double at;
  bool done = false;
  bool operator()(double t) {
    if (done || t < at - 1e-9) return false;
    done = true;
    return true;
  }
};

// how many windows have `label`
int count(const Labels& labels, const std::string& label) {
  return static_cast<int>(std::count(labels.begin(), labels.end(), label));
}

// sets every part of a robot moving
void throw_parts(physics::Robot& robot, const Vec3& v) {
  for (const auto* b : robot.parts()) const_cast<physics::Body*>(b)->set_velocity(v, {0, 0, 0});
}

// the legged family: a dog on the floor, the brain still unless a test moves it
struct DogRig {
  physics::World world{physics::WorldConfig{}, 1};
  physics::FlatFloor floor{world, physics::FloorConfig{}};
  physics::Dog dog{world, physics::DogConfig{}};
  control::ConstantController still{dog.sensor_count(), dog.motor_count()};
  Labels run(double seconds, const std::function<void(double)>& act = {}, Report* r = nullptr) {
    return run_modes(world, dog, still, &floor, seconds, act, r);
  }
  // the whole dog turned nose up by 45 degrees about its hind feet and held there
  void rear_up() {
    const Vec3 pivot = dog.feet()[2]->position();
    const Mat3 r = axis_angle({0, 1, 0}, -0.785);
    move(pivot, r, {0, 0, 0});
  }
  // every body turned by `r` about `pivot`, then shifted
  void move(const Vec3& pivot, const Mat3& r, const Vec3& shift) {
    dog.hold(false);
    for (physics::Body* b : dog.bodies()) {
      Pose p = b->pose();
      p.position = add(add(pivot, rotate(r, sub(p.position, pivot))), shift);
      p.rotation = multiply(r, p.rotation);
      b->set_pose(p);
    }
    dog.hold(true);
  }
};

TEST(ModesLegged, AStillDogRestsAndNothingElseFires) {
  DogRig rig;
  Report r;
  const Labels l = rig.run(20.0, {}, &r);
  ASSERT_EQ(l.size(), 4u);
  // the first window holds the settling onto the legs
  for (std::size_t i = 1; i < l.size(); ++i) EXPECT_EQ(l[i], "rest") << i;
  EXPECT_EQ(r.values.at("modes.jumps"), 0.0);
  EXPECT_EQ(r.values.at("modes.hop_bouts"), 0.0);
  EXPECT_NEAR(*r.values.at("modes.fractions.rest") + *r.values.at("modes.fractions.stand") +
                  *r.values.at("modes.fractions.irregular"),
              1.0, 1e-12);
  EXPECT_EQ(r.values.at("modes.fractions.jump"), 0.0);
  EXPECT_FALSE(r.values.at("modes.first_s.jump"));
}

TEST(ModesLegged, AThrownDogJumps) {
  DogRig rig;
  Once up{6.0};
  const Labels l = rig.run(15.0, [&](double t) {
    if (up(t)) throw_parts(rig.dog, {0, 0, 3.5});
  });
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "jump");
  EXPECT_EQ(l[2], "rest");
}

TEST(ModesLegged, ADogHeldNoseUpRears) {
  DogRig rig;
  Once up{5.5};
  const Labels l = rig.run(15.0, [&](double t) {
    if (up(t)) rig.rear_up();
  });
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "rear");
  EXPECT_EQ(l[2], "rear");
}

TEST(ModesLegged, ADogLiftedTwiceOnItsHindLegsHops) {
  // nose up from 5.5 s, then lifted 5 cm at 6.5 s, put down at 6.7 s, lifted again at 6.9 s
  DogRig rig;
  Once up{5.5}, lift1{6.5}, down1{6.7}, lift2{6.9}, down2{7.1};
  const Labels l = rig.run(15.0, [&](double t) {
    if (up(t)) rig.rear_up();
    if (lift1(t) || lift2(t)) rig.move({0, 0, 0}, kIdentity3, {0, 0, 0.05});
    if (down1(t) || down2(t)) rig.move({0, 0, 0}, kIdentity3, {0, 0, -0.05});
  });
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "hop");
  EXPECT_EQ(l[2], "rear");
}

TEST(ModesLegged, ADogOnItsBackHasFallenEvenLyingStill) {
  DogRig rig;
  Once turn{0.5};
  const Labels l = rig.run(15.0, [&](double t) {
    // held there: on its own it rolls off its back onto its feet
    if (turn(t))
      rig.move(rig.dog.main_body().position(), axis_angle({1, 0, 0}, std::numbers::pi),
               {0, 0, 0.3});
  });
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "fallen");
  EXPECT_EQ(l[2], "fallen");
}

TEST(ModesLegged, ADogMovingItsLegsOnTheSpotStands) {
  // every leg servo swung a little at 1 Hz: the sensors move, the trunk goes nowhere
  physics::World world(physics::WorldConfig{}, 1);
  physics::FlatFloor floor(world, physics::FloorConfig{});
  physics::Dog dog(world, physics::DogConfig{});
  control::SineConfig sc;
  sc.amplitude = 0.08;
  sc.period = 1.0 / world.config().timestep;
  sc.phase_shift = 0;
  control::SineController brain(dog.sensor_count(), dog.motor_count(), sc);
  const Labels l = run_modes(world, dog, brain, &floor, 15.0);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "stand");
  EXPECT_EQ(l[2], "stand");
}

TEST(ModesLegged, AHexapodGetsTheSixLeggedLabelsRestsStillAndJumpsThrown) {
  // the hexapod program's world (the exact stepper)
  physics::WorldConfig wc;
  wc.stepper = physics::Stepper::step;
  physics::World world(wc, 1);
  physics::FlatFloor floor(world, physics::FloorConfig{});
  physics::Hexapod hexapod(world, physics::HexapodConfig{});
  control::ConstantController still(hexapod.sensor_count(), hexapod.motor_count());
  Once up{6.0};
  Report r;
  const Labels l = run_modes(
      world, hexapod, still, &floor, 15.0,
      [&](double t) {
        if (up(t)) throw_parts(hexapod, {0, 0, 3.0});
      },
      &r);
  EXPECT_EQ(l, Labels({"rest", "jump", "rest"}));
  EXPECT_EQ(r.values.at("modes.jumps"), 1.0);
  EXPECT_TRUE(r.values.count("modes.fractions.tripod"));
  EXPECT_FALSE(r.values.count("modes.fractions.trot"));
}

// the snake family: the planar snake on the floor
struct SnakeRig {
  physics::World world{physics::WorldConfig{}, 1};
  physics::FlatFloor floor{world, physics::FloorConfig{}};
  physics::Snake snake;
  explicit SnakeRig(const physics::SnakeConfig& c = {}) : snake(world, c) {}
  Labels run(control::Controller& brain, double seconds,
             const std::function<void(double)>& act = {}, Report* r = nullptr) {
    return run_modes(world, snake, brain, &floor, seconds, act, r);
  }
};

TEST(ModesSnake, AStillSnakeRests) {
  SnakeRig rig;
  control::ConstantController still(rig.snake.sensor_count(), rig.snake.motor_count());
  Report r;
  const Labels l = rig.run(still, 15.0, {}, &r);
  EXPECT_EQ(l, Labels({"rest", "rest", "rest"}));
  EXPECT_EQ(r.values.at("modes.hurls"), 0.0);
  EXPECT_EQ(r.values.at("modes.jumps"), 0.0);
  // only the first steps, dropping the 1 mm it is built above the floor
  EXPECT_LT(*r.values.at("modes.airborne_fraction"), 0.005);
}

TEST(ModesSnake, EveryJointBentOneWayCoils) {
  // on a slippery floor (friction 0.05): on the default one the middle joints cannot bend
  physics::SnakeConfig slippery;
  slippery.friction = 0.05;
  SnakeRig rig(slippery);
  Fixed bent(rig.snake.sensor_count(), std::vector<double>(rig.snake.motor_count(), 1.0));
  const Labels l = rig.run(bent, 15.0);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "coiled");
  EXPECT_EQ(l[2], "coiled");
}

// the snake driven by a sine at 1 Hz, each joint `shift` rad behind the one before
Labels sine_snake(double shift) {
  SnakeRig rig;
  control::SineConfig sc;
  sc.amplitude = 0.8;
  sc.period = 1.0 / rig.world.config().timestep;
  sc.phase_shift = shift;
  control::SineController brain(rig.snake.sensor_count(), rig.snake.motor_count(), sc);
  return rig.run(brain, 15.0);
}

TEST(ModesSnake, ATravellingSineIsAWaveAndAStandingOneIsNot) {
  const Labels travelling = sine_snake(1.0);
  ASSERT_EQ(travelling.size(), 3u);
  EXPECT_EQ(travelling[1], "wave");
  EXPECT_EQ(travelling[2], "wave");
  const Labels standing = sine_snake(0.0);
  ASSERT_EQ(standing.size(), 3u);
  EXPECT_EQ(count(standing, "wave"), 0);
}

TEST(ModesSnake, AThrownSnakeJumpsAndAFlungOneHurls) {
  SnakeRig rig;
  control::ConstantController still(rig.snake.sensor_count(), rig.snake.motor_count());
  Report r;
  Once up{6.0}, fling{16.0};
  const Labels l = rig.run(
      still, 20.0,
      [&](double t) {
        if (up(t)) throw_parts(rig.snake, {0, 0, 3});
        if (fling(t)) throw_parts(rig.snake, {2, 0, 0});
      },
      &r);
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[1], "jump");
  EXPECT_EQ(l[3], "hurl");
  // the throw lands and bounces once; the fling is one hurl
  EXPECT_GE(*r.values.at("modes.jumps"), 1.0);
  EXPECT_EQ(r.values.at("modes.hurls"), 1.0);
  EXPECT_GT(*r.values.at("modes.airborne_fraction"), 0.02);
}

// the sphere family: the spherical robot on the floor, its shell kept turning by the test
struct SphereRig {
  physics::World world{physics::WorldConfig{}, 1};
  physics::FlatFloor floor{world, physics::FloorConfig{}};
  physics::Sphere sphere{world, physics::SphereConfig{}};
  control::ConstantController still{sphere.sensor_count(), sphere.motor_count()};
  // the shell turned so that body axis `axis` lies along world x, then rolled about it
  Labels roll(int axis, double sign, Report* r = nullptr) {
    const Mat3 turn = axis == 0   ? kIdentity3
                      : axis == 1 ? axis_angle({0, 0, 1}, -std::numbers::pi / 2)
                                  : axis_angle({0, 1, 0}, std::numbers::pi / 2);
    set_rotation(turn);
    const double w = 3.0 * sign, radius = physics::SphereConfig{}.shell_radius;
    return run_modes(
        world, sphere, still, &floor, 15.0,
        [&](double) {
          sphere.shell().set_velocity({0, -w * radius, 0}, {w, 0, 0});
        },
        r);
  }
  void set_rotation(const Mat3& r) {
    const Vec3 c = sphere.main_body().position();
    for (const auto* b : sphere.parts()) {
      auto* body = const_cast<physics::Body*>(b);
      Pose p = body->pose();
      p.position = add(c, rotate(r, sub(p.position, c)));
      p.rotation = multiply(r, p.rotation);
      body->set_pose(p);
    }
  }
};

TEST(ModesSphere, AStillSphereRests) {
  SphereRig rig;
  Report r;
  const Labels l = run_modes(rig.world, rig.sphere, rig.still, &rig.floor, 15.0, {}, &r);
  EXPECT_EQ(l, Labels({"rest", "rest", "rest"}));
  EXPECT_FALSE(r.values.at("modes.mean_purity"));
}

TEST(ModesSphere, RolledAboutEachBodyAxisRollsAboutIt) {
  const char* expected[3][2] = {
      {"roll_x+", "roll_x-"}, {"roll_y+", "roll_y-"}, {"roll_z+", "roll_z-"}};
  for (int axis = 0; axis < 3; ++axis)
    for (int s = 0; s < 2; ++s) {
      SphereRig rig;
      Report r;
      const Labels l = rig.roll(axis, s == 0 ? 1.0 : -1.0, &r);
      ASSERT_EQ(l.size(), 3u);
      for (const auto& label : l) EXPECT_EQ(label, expected[axis][s]) << axis << " " << s;
      EXPECT_GT(*r.values.at("modes.mean_purity"), 0.95);
    }
}

TEST(ModesSphere, SpunOnTheSpotPirouettesAndDrivenRoundACircleCurves) {
  SphereRig spin;
  const Labels p = run_modes(spin.world, spin.sphere, spin.still, &spin.floor, 10.0, [&](double) {
    spin.sphere.shell().set_velocity({0, 0, 0}, {0, 0, 4});
  });
  EXPECT_EQ(p, Labels({"pirouette", "pirouette"}));
  // spun at 3 rad/s while its centre wobbles round a circle of 8 cm at 12 rad/s (about 1 m/s,
  // as the masses' swing makes it): on the spot, so a pirouette; its path alone would be a curve
  SphereRig wobble;
  const double r0 = physics::SphereConfig{}.shell_radius;
  const Labels q =
      run_modes(wobble.world, wobble.sphere, wobble.still, &wobble.floor, 10.0, [&](double t) {
        const Vec3 v{-0.96 * std::sin(12 * t), 0.96 * std::cos(12 * t), 0};
        wobble.sphere.shell().set_velocity(v, {-v[1] / r0, v[0] / r0, 3});
      });
  EXPECT_EQ(q, Labels({"pirouette", "pirouette"}));
  // the same spin while it travels at 0.3 m/s is no pirouette
  SphereRig travel;
  const Labels m =
      run_modes(travel.world, travel.sphere, travel.still, &travel.floor, 10.0, [&](double) {
        travel.sphere.shell().set_velocity({0.3, 0, 0}, {0, 0.3 / r0, 3});
      });
  for (const auto& label : m) EXPECT_NE(label, "pirouette");
  // round a circle of 1 m radius at 0.5 m/s, rolling on the floor: curvature 1 / m
  SphereRig round;
  const double radius = physics::SphereConfig{}.shell_radius;
  const Labels c =
      run_modes(round.world, round.sphere, round.still, &round.floor, 15.0, [&](double t) {
        const double a = 0.5 * t;
        const Vec3 v{-0.5 * std::sin(a), 0.5 * std::cos(a), 0};
        round.sphere.shell().set_velocity(v, {-v[1] / radius, v[0] / radius, 0});
      });
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[1], "curve");
  EXPECT_EQ(c[2], "curve");
}

// the wheeled family, in a walled square
struct WheeledRig {
  physics::World world{physics::WorldConfig{}, 1};
  physics::WalledSquare square;
  physics::Wheeled robot{world, physics::WheeledConfig{}};
  explicit WheeledRig(double half_size = 4.0)
      : square(world, [half_size] {
          physics::WalledSquareConfig c;
          c.half_size = half_size;
          return c;
        }()) {}
  Labels run(double left, double right, double seconds) {
    Fixed brain(robot.sensor_count(), {left, right});
    return run_modes(world, robot, brain, &square, seconds);
  }
};

TEST(ModesWheeled, EachWayOfDrivingHasItsLabel) {
  EXPECT_EQ(WheeledRig().run(0, 0, 10.0), Labels({"rest", "rest"}));
  EXPECT_EQ(WheeledRig().run(0.2, 0.2, 10.0), Labels({"straight", "straight"}));
  EXPECT_EQ(WheeledRig().run(0.5, -0.5, 10.0), Labels({"spin", "spin"}));
  EXPECT_EQ(WheeledRig().run(0.4, 0.2, 10.0), Labels({"curve", "curve"}));
  // straight at a wall 1.5 m ahead: pushing against it from the second window on
  const Labels w = WheeledRig(1.5).run(0.6, 0.6, 15.0);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[2], "wall");
}

// the stamper family, on the floor
struct StamperRig {
  // the stamper program's world: the exact stepper, a softer constraint mixing
  static physics::WorldConfig world_config() {
    physics::WorldConfig c;
    c.stepper = physics::Stepper::step;
    c.cfm = 1e-4;
    return c;
  }
  physics::World world{world_config(), 1};
  physics::FlatFloor floor{world, physics::FloorConfig{}};
  physics::Stamper stamper{world, physics::StamperConfig{}};
};

// the stamper's arm swung by a sine of `period` s and `amplitude`, control every 2 steps as in
// the stamper program
Labels swung_stamper(double period, double amplitude, Report* r = nullptr) {
  StamperRig rig;
  control::SineConfig sc;
  sc.amplitude = amplitude;
  sc.period = period / (2 * rig.world.config().timestep);
  control::SineController brain(rig.stamper.sensor_count(), 1, sc);
  return run_modes(rig.world, rig.stamper, brain, &rig.floor, 15.0, {}, r, 2);
}

// the stamper slid over the floor at `speed` from `from` s on, without tipping
Labels slid_stamper(double from, double speed, double seconds, Report* r = nullptr) {
  StamperRig rig;
  control::ConstantController none(rig.stamper.sensor_count(), 1);
  const double dx = speed * 2 * rig.world.config().timestep;
  return run_modes(
      rig.world, rig.stamper, none, &rig.floor, seconds,
      [&](double t) {
        if (t < from - 1e-9) return;
        for (const auto* b : rig.stamper.parts()) {
          auto* body = const_cast<physics::Body*>(b);
          Pose p = body->pose();
          p.position[0] += dx;
          body->set_pose(p);
        }
      },
      r, 2);
}

TEST(ModesStamper, StillItRests) {
  EXPECT_EQ(slid_stamper(1e9, 0, 10.0), Labels({"rest", "rest"}));
}

TEST(ModesStamper, SwungAtItsRockingFrequencyItRocks) {
  // 2 Hz, half the arm's range: it rocks from foot to foot by about 7 degrees
  Report r;
  const Labels l = swung_stamper(0.5, 0.35, &r);
  EXPECT_EQ(l, Labels({"rock", "rock", "rock"}));
  EXPECT_GT(*r.values.at("modes.rocks"), 40.0);
}

TEST(ModesStamper, SwungFasterAndLessItStampsWithoutRocking) {
  // 2.3 Hz, a quarter of the range: the feet patter on the floor, the roll stays under a degree
  Report r;
  const Labels l = swung_stamper(0.44, 0.25, &r);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "stamp");
  EXPECT_EQ(l[2], "stamp");
  EXPECT_EQ(r.values.at("modes.rocks"), 0.0);
}

TEST(ModesStamper, SlidOverTheFloorItDrifts) {
  EXPECT_EQ(slid_stamper(0, 0.05, 10.0), Labels({"drift", "drift"}));
}

// ---------------------------------------------------------------- the report

TEST(ModesReport, FractionsDwellAndSwitches) {
  // a still stamper for 20 s, then slid at 5 cm/s for 20 s: rest x 4, drift x 4, one switch
  Report r;
  const Labels l = slid_stamper(20.0, 0.05, 40.0, &r);
  ASSERT_EQ(l.size(), 8u);
  EXPECT_EQ(count(l, "rest"), 4);
  EXPECT_EQ(count(l, "drift"), 4);
  EXPECT_NEAR(*r.values.at("modes.fractions.rest"), 0.5, 1e-12);
  EXPECT_NEAR(*r.values.at("modes.dwell_s.rest"), 20.0, 1e-6);
  EXPECT_NEAR(*r.values.at("modes.first_s.drift"), 20.0, 1e-6);
  EXPECT_NEAR(*r.values.at("modes.switches_per_min"), 1.0 / (40.0 / 60), 1e-9);
  EXPECT_FALSE(r.values.at("modes.dwell_s.stamp"));
  EXPECT_EQ(r.values.at("modes.windows"), 8.0);
}

TEST(ModesConfig, BadThresholdsAreRefusedByName) {
  sim::ModesConfig c;
  c.window = 0;
  EXPECT_THROW(c.validate(), InputError);
  c = {};
  c.sample_interval = 10;
  c.window = 5;
  try {
    c.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("modes.sample_interval"), std::string::npos);
  }
}

}  // namespace
