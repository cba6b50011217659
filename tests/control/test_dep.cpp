// the DEP brain: its normalisation (the rows of C M^T at exactly 0.3 kappa, or |C M^T| = kappa),
// a frozen rule with urate 0 or learning off, the inverse model, saved state continued bit for
// bit, bad input, and a step that allocates nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "../malloc_counter.hpp"
#include "playful/control/dep.hpp"
#include "playful/errors.hpp"

namespace pc = playful::control;

namespace {

// a body-free loop: the sensors follow the motors with a lag, plus uniform noise
struct Loop {
  std::size_t n, m;
  std::vector<double> x, y;
  std::mt19937_64 rng{11};
  std::uniform_real_distribution<double> noise{-0.05, 0.05};
  Loop(std::size_t n_, std::size_t m_) : n(n_), m(m_), x(n_, 0.0), y(m_, 0.0) {}
  // one step of the brain, then the sensors move halfway to the motors
  void step(pc::Controller& brain, bool learn = true) {
    if (learn)
      brain.step(x, y);
    else
      brain.step_no_learning(x, y);
    for (std::size_t i = 0; i < n; ++i) x[i] += 0.5 * (y[i % m] - x[i]) + noise(rng);
  }
};

TEST(Dep, IndividualNormalisationPutsEveryRowOfCMAtThreeTenthsKappa) {
  for (double kappa : {0.5, 1.4, 5.0}) {
    pc::DepConfig cfg;
    cfg.kappa = kappa;
    pc::Dep brain(6, 6, cfg);
    Loop loop(6, 6);
    for (int t = 0; t < 200; ++t) loop.step(brain);
    const Eigen::MatrixXd R = brain.C() * brain.M().transpose();
    for (Eigen::Index i = 0; i < R.rows(); ++i)
      EXPECT_NEAR(R.row(i).norm(), 0.3 * kappa, 1e-9 * kappa) << "kappa " << kappa << " row " << i;
    // and C is the filtered matrix's rows rescaled, not another matrix
    for (Eigen::Index i = 0; i < R.rows(); ++i) {
      const double scale = brain.C().row(i).norm() / brain.C_upd().row(i).norm();
      EXPECT_NEAR((brain.C().row(i) - scale * brain.C_upd().row(i)).norm(), 0.0, 1e-12);
    }
  }
}

TEST(Dep, GlobalNormalisationPutsTheWholeAtKappa) {
  pc::DepConfig cfg;
  cfg.norm = pc::DepNorm::global;
  cfg.kappa = 1.2;
  pc::Dep brain(4, 4, cfg);
  Loop loop(4, 4);
  for (int t = 0; t < 200; ++t) loop.step(brain);
  ASSERT_LT(brain.C().cwiseAbs().maxCoeff(), 5.0);
  EXPECT_NEAR((brain.C() * brain.M().transpose()).norm(), 1.2, 1e-9);
}

TEST(Dep, TheRuleIsTheLowPassOfTheLaggedVelocityCorrelation) {
  // one sensor, one motor, M = 1: C_upd <- (1 - u) C_upd + u (x_t - x_{t-1}) (x_{t-1} - x_{t-2})
  pc::DepConfig cfg;
  cfg.urate = 0.2;
  cfg.norm = pc::DepNorm::none;
  cfg.kappa = 1;
  cfg.epsh = 0;
  pc::Dep brain(1, 1, cfg);
  const std::vector<double> xs = {0.0, 0.1, 0.3, 0.2, -0.1, 0.05};
  double expected = 0;
  std::vector<double> y(1);
  for (std::size_t t = 0; t < xs.size(); ++t) {
    brain.step(std::vector<double>{xs[t]}, y);
    if (t >= 2) expected = 0.8 * expected + 0.2 * (xs[t] - xs[t - 1]) * (xs[t - 1] - xs[t - 2]);
    EXPECT_NEAR(brain.C_upd()(0, 0), expected, 1e-15) << t;
    EXPECT_NEAR(y[0], std::tanh(expected * xs[t]), 1e-15) << t;
  }
}

TEST(Dep, UrateZeroOrLearningOffFreezesTheBehaviour) {
  // grown for a while, then frozen: the same sensors give the same motors at any later time
  for (int how = 0; how < 2; ++how) {
    pc::DepConfig cfg;
    pc::Dep brain(3, 3, cfg);
    Loop loop(3, 3);
    for (int t = 0; t < 100; ++t) loop.step(brain);
    pc::DepConfig frozen = cfg;
    if (how == 0) {
      frozen.urate = 0;
      frozen.epsh = 0;
    } else {
      frozen.learning = false;
    }
    pc::Dep still(3, 3, frozen);
    still.set_filtered(brain.C_upd());
    const Eigen::MatrixXd C0 = still.C();
    const std::vector<double> probe = {0.2, -0.1, 0.3};
    std::vector<double> first(3), later(3);
    still.step(probe, first);
    for (int t = 0; t < 100; ++t) loop.step(still);
    still.step(probe, later);
    EXPECT_EQ(first, later) << how;
    EXPECT_EQ(still.C(), C0) << how;
  }
  // the rule itself does move C (the test above could not pass by accident)
  pc::Dep moving(3, 3);
  Loop loop(3, 3);
  for (int t = 0; t < 20; ++t) loop.step(moving);
  const Eigen::MatrixXd C1 = moving.C();
  for (int t = 0; t < 20; ++t) loop.step(moving);
  EXPECT_GT((moving.C() - C1).norm(), 1e-6);
}

TEST(Dep, TheInverseModelStartsAsTheIdentityOrTwoAndLearnsWhenAsked) {
  pc::Dep square(3, 3), doubled(6, 3);
  EXPECT_EQ(square.M(), Eigen::MatrixXd::Identity(3, 3));
  Eigen::MatrixXd two(3, 6);
  two << Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(3, 3);
  EXPECT_EQ(doubled.M(), two);
  // with epsM, a plant whose sensors move against the motors turns M's diagonal negative
  pc::DepConfig cfg;
  cfg.epsM = 0.05;
  pc::Dep learner(2, 2, cfg);
  std::vector<double> x(2, 0.0), y(2);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> kick(-0.3, 0.3);
  for (int t = 0; t < 3000; ++t) {
    learner.step(x, y);
    for (std::size_t i = 0; i < 2; ++i) x[i] = -y[i] + kick(rng);
  }
  EXPECT_LT(learner.M()(0, 0), 0.0);
  EXPECT_LT(learner.M()(1, 1), 0.0);
}

TEST(Dep, SavedStateContinuesBitForBit) {
  pc::DepConfig cfg;
  cfg.epsM = 0.01;
  cfg.s4avg = 2;
  cfg.timedist = 3;
  pc::Dep brain(5, 4, cfg);
  Loop loop(5, 4);
  for (int t = 0; t < 77; ++t) loop.step(brain);
  pc::Dep copy(5, 4);
  copy.restore_state_json(brain.state_json());
  EXPECT_EQ(copy.state_json(), brain.state_json());
  std::vector<double> ya(4), yb(4);
  for (int t = 0; t < 50; ++t) {
    brain.step(loop.x, ya);
    copy.step(loop.x, yb);
    ASSERT_EQ(ya, yb) << t;
    for (std::size_t i = 0; i < 5; ++i)
      loop.x[i] = 0.5 * ya[i % 4] + 0.01 * static_cast<double>(t % 7);
  }
  // a state of other sizes is refused with the sizes named
  pc::Dep other(3, 3);
  try {
    other.restore_state_json(brain.state_json());
    FAIL() << "no InputError";
  } catch (const playful::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("5 sensors and 4 motors"), std::string::npos) << e.what();
  }
  EXPECT_THROW(other.restore_state_json("{}"), playful::InputError);
}

TEST(Dep, BadInputIsRefused) {
  pc::Dep brain(2, 2);
  std::vector<double> y(2);
  EXPECT_THROW(brain.step(std::vector<double>{0.1, std::nan("")}, y), playful::NumericalError);
  EXPECT_THROW(brain.step(std::vector<double>{0.1}, y), std::invalid_argument);
  pc::DepConfig cfg;
  cfg.timedist = 0;
  try {
    pc::Dep bad(2, 2, cfg);
    FAIL() << "no InputError";
  } catch (const playful::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("brain.dep.timedist"), std::string::npos) << e.what();
  }
}

TEST(Dep, InspectablesNameWhatTheyHold) {
  pc::Dep brain(3, 2);
  Loop loop(3, 2);
  for (int t = 0; t < 30; ++t) loop.step(brain);
  const auto& names = brain.inspectable_names();
  std::vector<double> v(names.size());
  brain.inspectables(v);
  // the value under a name; a name that is missing fails the test
  const auto value = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return it == names.end() ? std::nan("") : v[static_cast<std::size_t>(it - names.begin())];
  };
  EXPECT_EQ(value("C[1][1]"), brain.C()(1, 1));
  EXPECT_EQ(value("Cupd[0][1]"), brain.C_upd()(0, 1));
  EXPECT_EQ(value("h[1]"), brain.h()(1));
  EXPECT_EQ(value("M[0][0]"), brain.M()(0, 0));
  EXPECT_EQ(names[0], "norming");
  EXPECT_NEAR(v[0], (brain.C_upd() * brain.M().transpose()).norm(), 1e-12);
}

TEST(Dep, StepAllocatesNothing) {
#ifdef PLAYFUL_COUNT_MALLOC
  for (int size : {2, 12, 25}) {
    pc::DepConfig cfg;
    cfg.epsM = 0.01;
    const auto n = static_cast<std::size_t>(size);
    pc::Dep brain(n, n, cfg);
    Loop loop(n, n);
    loop.step(brain);
    g_allocations = 0;
    g_counting = true;
    for (int t = 0; t < 20; ++t) {
      loop.step(brain);
      loop.step(brain, false);
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << "size " << size;
  }
#else
  GTEST_SKIP() << "allocations are not counted under this build (ASan or not glibc)";
#endif
}

}  // namespace
