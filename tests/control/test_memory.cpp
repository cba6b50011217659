// the behaviour memory: the baseline's running mean and variance, a paying window kept with the
// controller of its end, the replay after a poor window with its gain and target, the value of a
// replayed snapshot, the replacement of the lowest valued one, the choice by value or at random,
// the state for checkpoints, no allocation, and bad settings refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../malloc_counter.hpp"
#include "playful/control/memory.hpp"
#include "playful/errors.hpp"

namespace pc = playful::control;

namespace {

constexpr std::size_t kN = 3, kM = 2;

// a controller (C, h) told apart by `tag`
struct Brain {
  Eigen::MatrixXd C;
  Eigen::VectorXd h;
  explicit Brain(double tag) : C(kM, kN), h(kM) {
    C << tag, 0.1, -0.2, 0.3, -tag, 0.05;
    h << 0.1 * tag, -0.05;
  }
};

pc::MemoryConfig config(int window, int warmup) {
  pc::MemoryConfig c;
  c.enabled = true;
  c.window = window;
  c.warmup = warmup;
  c.explore = 0;
  return c;
}

// feeds one window of constant reward r, the controller `b`, ending at time `t`
void window(pc::BehaviourMemory& m, double r, const Brain& b, double& t, int steps) {
  for (int k = 0; k < steps; ++k) {
    t += 0.01;
    m.add(r, b.C, b.h, t);
  }
}

}  // namespace

TEST(BehaviourMemory, TheBaselineIsTheRunningMeanAndVarianceOfTheReturns) {
  auto c = config(4, 1000);  // never past the warm-up: nothing kept
  c.baseline_rate = 0.1;
  pc::BehaviourMemory m(kN, kM, c, 1);
  const Brain b(0.5);
  const std::vector<double> returns{0.2, -0.4, 1.0, 0.3, 0.3, -2.0};
  double mean = 0, var = 0, t = 0;
  for (std::size_t w = 0; w < returns.size(); ++w) {
    // a window of four steps whose mean is the return: r +- 0.5 alternating
    for (int k = 0; k < 4; ++k) {
      t += 0.01;
      m.add(returns[w] + (k % 2 ? 0.5 : -0.5), b.C, b.h, t);
    }
    if (w == 0) {
      mean = returns[0];
    } else {
      const double d = returns[w] - mean;
      mean += 0.1 * d;
      var = 0.9 * (var + 0.1 * d * d);
    }
    EXPECT_NEAR(m.baseline(), mean, 1e-14) << w;
    EXPECT_NEAR(m.deviation(), std::sqrt(var), 1e-14) << w;
  }
  EXPECT_EQ(m.windows(), 6);
  EXPECT_EQ(m.kept(), 0);
  EXPECT_TRUE(m.entries().empty());
}

TEST(BehaviourMemory, APayingWindowIsKeptAndReplayedAfterAPoorOne) {
  auto c = config(5, 3);
  c.gain = 0.4;
  pc::BehaviourMemory m(kN, kM, c, 1);
  const Brain dull(0.1), good(0.9), now(-0.3);
  double t = 0;
  // three warm-up windows of returns 0, 0.2, 0 give a baseline and a deviation
  for (double r : {0.0, 0.2, 0.0}) window(m, r, dull, t, 5);
  EXPECT_TRUE(m.entries().empty()) << "nothing is kept during the warm-up";
  const double b0 = m.baseline(), s0 = m.deviation();
  ASSERT_GT(s0, 0);
  // a window well above the baseline keeps the controller it ends with, and its times
  window(m, 1.0, good, t, 5);
  ASSERT_EQ(m.entries().size(), 1u);
  const auto& e = m.entries()[0];
  EXPECT_EQ(e.C, good.C);
  EXPECT_EQ(e.h, good.h);
  EXPECT_DOUBLE_EQ(e.stored_return, 1.0);
  EXPECT_DOUBLE_EQ(e.value, 1.0);
  EXPECT_NEAR(e.start_s, 0.15, 1e-12);
  EXPECT_NEAR(e.end_s, 0.20, 1e-12);
  EXPECT_EQ(m.active(), -1) << "a paying window replays nothing";
  // the baseline moved with it
  const double d = 1.0 - b0;
  const double b1 = b0 + 0.05 * d, s1 = std::sqrt(0.95 * (s0 * s0 + 0.05 * d * d));
  EXPECT_NEAR(m.baseline(), b1, 1e-14);
  // a window under the baseline starts a replay of the snapshot, at full gain: its value stands
  // more than a deviation above the baseline
  window(m, -0.5, now, t, 5);
  EXPECT_EQ(m.active(), 0);
  ASSERT_LT(s1, 1.0 - b1);
  EXPECT_DOUBLE_EQ(m.gain(), 0.4);
  // the target is the snapshot's command for the sensors
  const std::vector<double> x{0.3, -0.7, 0.2};
  std::vector<double> target(kM, 9.0);
  EXPECT_DOUBLE_EQ(m.teach(x, target), 0.4);
  const Eigen::VectorXd want =
      (good.C * Eigen::Map<const Eigen::VectorXd>(x.data(), 3) + good.h).array().tanh();
  EXPECT_NEAR(target[0], want(0), 1e-15);
  EXPECT_NEAR(target[1], want(1), 1e-15);
  // the replayed window's return moves the snapshot's value; the replay ends with the window
  window(m, 0.3, now, t, 5);
  EXPECT_NEAR(m.entries()[0].value, 1.0 + 0.2 * (0.3 - 1.0), 1e-14);
  EXPECT_EQ(m.entries()[0].replays, 1);
  EXPECT_EQ(m.replay_windows(), 1);
  EXPECT_EQ(m.windows(), 6);
}

TEST(BehaviourMemory, TheGainFollowsTheSnapshotsStandingAboveTheBaseline) {
  // a snapshot whose value stands less than a deviation above the baseline is replayed weakly,
  // one under it not at all
  auto c = config(1, 2);
  c.gain = 1.0;
  c.value_rate = 1.0;  // a replayed window's return becomes the value
  pc::BehaviourMemory m(kN, kM, c, 1);
  const Brain b(0.2);
  double t = 0;
  for (double r : {0.0, 1.0, 2.0}) window(m, r, b, t, 1);  // the window of 2 is kept
  ASSERT_EQ(m.entries().size(), 1u);
  window(m, -1.0, b, t, 1);
  EXPECT_EQ(m.active(), 0);
  EXPECT_DOUBLE_EQ(m.gain(), 1.0) << "a value 2 stands far above the baseline";
  // the replay earns 0.5, which becomes its value; the next poor window replays it weakly
  window(m, 0.5, b, t, 1);
  EXPECT_DOUBLE_EQ(m.entries()[0].value, 0.5);
  EXPECT_EQ(m.active(), -1);
  const double conf = (0.5 - m.baseline()) / m.deviation();
  ASSERT_GT(conf, 0.1);
  ASSERT_LT(conf, 0.9);
  window(m, -1.0, b, t, 1);
  EXPECT_EQ(m.active(), 0);
  EXPECT_DOUBLE_EQ(m.gain(), conf);
  // the replay earns a poor return: the value falls under the baseline and replays nothing more
  window(m, -3.0, b, t, 1);
  EXPECT_DOUBLE_EQ(m.entries()[0].value, -3.0);
  EXPECT_EQ(m.active(), -1);
  EXPECT_EQ(m.gain(), 0.0);
  std::vector<double> target(kM, 7.0);
  EXPECT_EQ(m.teach(std::vector<double>(kN, 0.1), target), 0.0);
  EXPECT_EQ(target, std::vector<double>(kM, 7.0)) << "no replay leaves the target alone";
}

TEST(BehaviourMemory, AFullMemoryReplacesItsLowestValuedSnapshot) {
  auto c = config(1, 2);  // the windows of 0 and 0.1 are the warm-up
  c.size = 2;
  c.baseline_rate = 0.01;  // the baseline stays near the first return
  pc::BehaviourMemory m(kN, kM, c, 1);
  double t = 0;
  window(m, 0.0, Brain(0), t, 1);
  window(m, 0.1, Brain(0), t, 1);  // a deviation above zero
  EXPECT_TRUE(m.entries().empty());
  window(m, 3.0, Brain(3), t, 1);
  window(m, 2.0, Brain(2), t, 1);
  ASSERT_EQ(m.entries().size(), 2u);
  // 2.5 replaces the snapshot of 2; 1.5 beats no snapshot and is not kept
  window(m, 2.5, Brain(2.5), t, 1);
  window(m, 1.5, Brain(1.5), t, 1);
  ASSERT_EQ(m.entries().size(), 2u);
  EXPECT_DOUBLE_EQ(m.entries()[0].stored_return, 3.0);
  EXPECT_DOUBLE_EQ(m.entries()[1].stored_return, 2.5);
  EXPECT_EQ(m.entries()[1].C, Brain(2.5).C);
  EXPECT_EQ(m.kept(), 3);
}

TEST(BehaviourMemory, ChoosesTheBestValuedSnapshotOrExploresAtRandom) {
  // returns that keep three snapshots, then poor windows that ask for replays
  auto run = [](double explore, std::uint64_t seed) {
    auto c = config(1, 2);  // the windows of 0 and 0.1 are the warm-up
    c.explore = explore;
    c.baseline_rate = 0.001;
    c.gain = 1;
    c.value_rate = 0;  // values stay the stored returns
    pc::BehaviourMemory m(kN, kM, c, seed);
    double t = 0;
    for (double r : {0.0, 0.1, 2.0, 3.0, 2.5}) window(m, r, Brain(r), t, 1);
    std::vector<int> chosen;
    for (int k = 0; k < 60; ++k) {
      window(m, -1.0, Brain(0), t, 1);
      chosen.push_back(m.active());
    }
    return chosen;
  };
  for (int k : run(0.0, 1)) EXPECT_EQ(k, 1) << "the snapshot of return 3";
  const auto random = run(1.0, 1);
  int counts[3] = {0, 0, 0};
  for (int k : random) {
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 3);
    ++counts[k];
  }
  for (int c : counts) EXPECT_GT(c, 5) << "each snapshot drawn now and then";
  EXPECT_EQ(random, run(1.0, 1)) << "the same seed draws the same";
  EXPECT_NE(random, run(1.0, 2)) << "another seed draws otherwise";
}

TEST(BehaviourMemory, ItsStateContinuesExactlyAndBadStatesAreRefused) {
  auto c = config(3, 2);
  c.explore = 0.5;
  pc::BehaviourMemory a(kN, kM, c, 9), b(kN, kM, c, 4);
  // returns that wander, the controller changing with them
  auto feed = [](pc::BehaviourMemory& m, int from, int to) {
    for (int k = from; k < to; ++k) {
      const double r = std::sin(0.37 * k) + 0.3 * std::cos(1.3 * k);
      const Brain brain(std::cos(0.11 * k));
      m.add(r, brain.C, brain.h, 0.01 * k);
    }
  };
  feed(a, 0, 100);  // stops inside a window
  b.restore(a.state());
  feed(a, 100, 400);
  feed(b, 100, 400);
  EXPECT_EQ(a.state().numbers, b.state().numbers);
  EXPECT_EQ(a.state().rng, b.state().rng);
  EXPECT_GT(a.kept(), 0);
  EXPECT_GT(a.replay_windows(), 0);
  // a memory of another shape, a truncated or non-finite state and a bad generator are refused
  auto s = a.state();
  pc::BehaviourMemory other(kN + 1, kM, c, 1);
  EXPECT_THROW(other.restore(s), playful::InputError);
  auto cut = s;
  cut.numbers.pop_back();
  EXPECT_THROW(b.restore(cut), playful::InputError);
  auto nan = s;
  nan.numbers[3] = std::nan("");
  EXPECT_THROW(b.restore(nan), playful::InputError);
  auto rng = s;
  rng.rng = "not a generator";
  EXPECT_THROW(b.restore(rng), playful::InputError);
}

TEST(BehaviourMemory, AddAndTeachDoNotAllocate) {
#ifdef PLAYFUL_COUNT_MALLOC
  ASSERT_TRUE(malloc_counter_probe());
  auto c = config(2, 1);
  c.explore = 0.3;
  pc::BehaviourMemory m(kN, kM, c, 3);
  std::vector<double> x{0.1, 0.2, -0.3}, target(kM);
  std::vector<Brain> brains;
  for (int k = 0; k < 16; ++k) brains.emplace_back(0.1 * k);
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 400; ++k) {
    m.add(std::sin(0.5 * k), brains[static_cast<std::size_t>(k % 16)].C,
          brains[static_cast<std::size_t>(k % 16)].h, 0.01 * k);
    m.teach(x, target);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  EXPECT_GT(m.kept(), 0);
  EXPECT_GT(m.replay_windows(), 0);
#else
  GTEST_SKIP() << "no allocation counter in this build";
#endif
}

TEST(BehaviourMemory, BadSettingsAndSizesAreRefused) {
  auto expect_names = [](pc::MemoryConfig c, const std::string& key) {
    try {
      pc::BehaviourMemory m(kN, kM, c, 1);
      ADD_FAILURE() << "accepted, expected an error naming " << key;
    } catch (const playful::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  auto c = config(10, 1);
  c.window = 0;
  expect_names(c, "memory.window");
  c = config(10, 1);
  c.explore = 1.5;
  expect_names(c, "memory.explore");
  c = config(10, 1);
  c.gain = -1;
  expect_names(c, "memory.gain");
  pc::BehaviourMemory m(kN, kM, config(10, 1), 1);
  std::vector<double> two(2), three(3);
  EXPECT_THROW(m.teach(two, two), std::invalid_argument);
  const Brain b(0.1);
  EXPECT_THROW(m.add(0.0, b.C.transpose(), b.h, 0.1), std::invalid_argument);
}
