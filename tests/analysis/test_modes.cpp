// test_modes.cpp: the modes observer and the legged rules. The generic features against signals
// whose answer is known (a sinusoid's frequency, amplitude and phases; the participation ratio of
// independent channels; the predictive information of an AR(1) process), the gait patterns read
// from footfalls, and every legged label: a body put into that state on purpose gets it, and a
// resting body gets rest; the generic rules of a body without its own. The other bodies' rules
// are tested in tests/robots/test_robot_modes.cpp.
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

#include "modes_rig.hpp"
#include "playful/control/controller.hpp"
#include "playful/math.hpp"
#include "playful/physics/arena.hpp"
#include "playful/robots/dog/dog.hpp"
#include "playful/robots/hexapod/hexapod.hpp"
#include "playful/sim/analysis/legged.hpp"
#include "playful/sim/analysis/modes.hpp"
#include "playful/sim/core/experiment.hpp"

namespace {

using namespace playful;
using namespace playful::test;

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
  const auto g = sim::read_gait(f, sim::LeggedModesConfig{});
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
  const auto g = sim::read_gait(footfalls(0.5, 0.5, 0.0, 0.6, 0), sim::LeggedModesConfig{});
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
  EXPECT_FALSE(sim::read_gait(slow, sim::LeggedModesConfig{}).stride_s);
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
  const auto a = sim::read_gait(steady, sim::LeggedModesConfig{});
  const auto b = sim::read_gait(scattered, sim::LeggedModesConfig{});
  EXPECT_GT(a.lock, 0.97);
  EXPECT_EQ(gait(steady), "trot");
  EXPECT_LT(b.lock, 0.6);
  EXPECT_EQ(gait(scattered), "none");
  // exact strides lock exactly
  EXPECT_NEAR(sim::read_gait(footfalls(0.5, 0.5, 0.0, 0.6, 0), sim::LeggedModesConfig{}).lock, 1.0,
              1e-9);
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
  const auto g = sim::read_gait(f, sim::LeggedModesConfig{});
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
  const auto six = sim::LeggedModes::labels(6);
  EXPECT_NE(std::find(six.begin(), six.end(), std::string_view("tripod")), six.end());
  EXPECT_EQ(std::find(six.begin(), six.end(), std::string_view("trot")), six.end());
}

// ---------------------------------------------------------------- bodies put into each state

// the legged family: a dog on the floor, the brain still unless a test moves it
struct DogRig {
  physics::World world{physics::WorldConfig{}, 1};
  physics::FlatFloor floor{world, physics::FloorConfig{}};
  physics::Dog dog{world, physics::DogConfig{}};
  control::ConstantController still{dog.sensor_count(), dog.motor_count()};
  Labels run(double seconds, const std::function<void(double)>& act = {}, Report* r = nullptr) {
    return run_modes(world, dog, still, &floor, sim::LeggedModes{}, seconds, act, r);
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
  const Labels l = run_modes(world, dog, brain, &floor, sim::LeggedModes{}, 15.0);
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
      world, hexapod, still, &floor, sim::LeggedModes{}, 15.0,
      [&](double t) {
        if (up(t)) throw_parts(hexapod, {0, 0, 3.0});
      },
      &r);
  EXPECT_EQ(l, Labels({"rest", "jump", "rest"}));
  EXPECT_EQ(r.values.at("modes.jumps"), 1.0);
  EXPECT_TRUE(r.values.count("modes.fractions.tripod"));
  EXPECT_FALSE(r.values.count("modes.fractions.trot"));
}

TEST(ModesGeneric, ABodyWithoutRulesOfItsOwnRestsOrIsIrregular) {
  // the dog under the generic rules: settled it rests, thrown it is irregular, never "jump"
  physics::World world(physics::WorldConfig{}, 1);
  physics::FlatFloor floor(world);
  physics::Dog dog(world, physics::DogConfig{});
  Fixed still(dog.sensor_count(), std::vector<double>(dog.motor_count(), 0.0));
  Once at{12.0};
  const Labels l = run_modes(world, dog, still, &floor, sim::GenericModes{}, 20.0, [&](double t) {
    if (at(t)) throw_parts(dog, {0, 0, 3});
  });
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[1], "rest");
  EXPECT_EQ(l[2], "irregular");
  for (const auto& label : l) EXPECT_TRUE(label == "rest" || label == "irregular") << label;
  sim::ExperimentConfig ec;
  sim::Experiment e(world, dog, still, &floor, ec, 1);
  sim::ModesObserver modes(e, sim::ModesConfig{}, 10.0);
  EXPECT_EQ(modes.rules(), "generic");
  EXPECT_EQ(std::vector<std::string>(modes.mode_labels().begin(), modes.mode_labels().end()),
            Labels({"rest", "irregular"}));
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
