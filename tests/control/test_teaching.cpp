// teaching signals of the homeokinetic controller: the metric step against an independent
// computation, one step only, the reward's factor left out, tracking of a motor and of a sensor
// target in a closed loop, sizes, and no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include "../malloc_counter.hpp"
#include "playful/control/dep.hpp"
#include "playful/control/homeokinesis.hpp"

namespace pc = playful::control;

namespace {

// a plant x_{t+1} = Astar y_t + noise, three sensors and two motors
struct Plant {
  Eigen::MatrixXd Astar = (Eigen::MatrixXd(3, 2) << 1.0, 0.2, -0.3, 0.8, 0.5, 0.5).finished();
  double noise = 0.02;
  std::mt19937_64 rng{5};
  std::vector<double> next(const std::vector<double>& y) {
    std::uniform_real_distribution<double> u(-noise, noise);
    const Eigen::VectorXd x = Astar * Eigen::Map<const Eigen::VectorXd>(y.data(), 2);
    std::vector<double> out(3);
    for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)] = x(i) + u(rng);
    return out;
  }
};

pc::HomeokinesisConfig loose() {
  // large clips, so that a step is never cut and the terms add exactly
  pc::HomeokinesisConfig c;
  c.cmax = c.hmax = 10;
  c.c0 = 0.6;
  return c;
}

// a brain that has run `steps` steps with the plant; x the sensors it is given next, y its last
// motors and x_last the sensors y came from
struct Warm {
  pc::Homeokinesis brain;
  Plant plant;
  std::vector<double> x, y, x_last;
  explicit Warm(int steps, const pc::HomeokinesisConfig& c = loose())
      : brain(3, 2, c), x(3, 0.1), y(2, 0.0) {
    for (int t = 0; t < steps; ++t) step();
  }
  void step() {
    brain.step(x, y);
    x_last = x;
    x = plant.next(y);
  }
};

// what one teaching step adds to C and h, computed here with a plain inverse
struct Expected {
  Eigen::MatrixXd dC;
  Eigen::VectorXd dh;
};
Expected teaching_step(const pc::Homeokinesis& b, const Eigen::VectorXd& x_last,
                       const Eigen::VectorXd& y_last, const Eigen::VectorXd& target, double gain) {
  const Eigen::VectorXd gp = (1.0 - y_last.array().square()).matrix();
  const Eigen::VectorXd delta = gp.cwiseProduct(target - y_last);
  const Eigen::MatrixXd GR = gp.asDiagonal() * (b.C() * b.A());
  const Eigen::Index m = b.C().rows();
  const Eigen::MatrixXd P =
      (GR * GR.transpose() + pc::Homeokinesis::kTeachRegulariser * Eigen::MatrixXd::Identity(m, m))
          .inverse();
  const Eigen::VectorXd step = gain * b.config().epsC * (P * delta);
  return {step * x_last.transpose(), step};
}

Eigen::VectorXd vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST(Teaching, ZeroGainIsThePlainStep) {
  Warm a(40), b(40);
  const std::vector<double> target{0.5, -0.5};
  b.brain.set_motor_teaching(target, 0.0);
  EXPECT_EQ(b.brain.teaching_gain(), 0.0);
  a.step();
  b.step();
  EXPECT_EQ(a.brain.C(), b.brain.C());
  EXPECT_EQ(a.brain.h(), b.brain.h());
  // a gain that is not a finite positive number is none
  b.brain.set_motor_teaching(target, std::nan(""));
  EXPECT_EQ(b.brain.teaching_gain(), 0.0);
  b.brain.set_motor_teaching(target, -1.0);
  EXPECT_EQ(b.brain.teaching_gain(), 0.0);
}

TEST(Teaching, AddsTheMetricStepToTheHomeokineticOne) {
  for (const double gain : {0.5, 3.0}) {
    Warm plain(60), taught(60);
    const Eigen::VectorXd target = (Eigen::VectorXd(2) << 0.9, -0.4).finished();
    // the step is taken at the last motor output and the sensors it came from
    const Expected want =
        teaching_step(taught.brain, vec(taught.x_last), vec(taught.y), target, gain);
    ASSERT_GT(max_abs(want.dC), 1e-4) << "a step worth checking";
    taught.brain.set_motor_teaching({target.data(), 2}, gain);
    EXPECT_EQ(taught.brain.teaching_gain(), gain);
    plain.step();
    taught.step();
    EXPECT_LT(max_abs(taught.brain.C() - plain.brain.C() - want.dC), 1e-12 * (1 + max_abs(want.dC)))
        << gain;
    EXPECT_LT(max_abs(taught.brain.h() - plain.brain.h() - want.dh), 1e-12 * (1 + max_abs(want.dh)))
        << gain;
    // the self-model learns as it would have
    EXPECT_EQ(taught.brain.A(), plain.brain.A());
  }
}

TEST(Teaching, IsNotScaledByTheRewardsFactor) {
  // with the factor 0 the homeokinetic step is none, and the teaching step is all that is left
  Warm w(60);
  const Eigen::VectorXd target = (Eigen::VectorXd(2) << -0.7, 0.6).finished();
  const Expected want = teaching_step(w.brain, vec(w.x_last), vec(w.y), target, 2.0);
  const Eigen::MatrixXd C0 = w.brain.C();
  const Eigen::VectorXd h0 = w.brain.h();
  w.brain.set_learning_factor(0);
  w.brain.set_motor_teaching({target.data(), 2}, 2.0);
  w.step();
  EXPECT_LT(max_abs(w.brain.C() - C0 - want.dC), 1e-12);
  EXPECT_LT(max_abs(w.brain.h() - h0 - want.dh), 1e-12);
}

TEST(Teaching, HoldsForOneStepAndIsDroppedWithoutLearning) {
  Warm plain(50), taught(50);
  const std::vector<double> target{0.8, 0.8};
  // dropped by a step that does not learn
  taught.brain.set_motor_teaching(target, 4.0);
  std::vector<double> y(2);
  taught.brain.step_no_learning(taught.x, y);
  plain.brain.step_no_learning(plain.x, y);
  EXPECT_EQ(taught.brain.teaching_gain(), 0.0);
  plain.step();
  taught.step();
  EXPECT_EQ(taught.brain.C(), plain.brain.C());
  // used once: the step after the taught one is the plain rule again
  taught.brain.set_motor_teaching(target, 4.0);
  taught.step();
  EXPECT_EQ(taught.brain.teaching_gain(), 0.0);
  // a brain restored from its state has nothing pending: both must take the same next step
  pc::Homeokinesis fresh = pc::Homeokinesis::from_state_json(taught.brain.state_json());
  std::vector<double> y1(2), y2(2);
  taught.brain.step(taught.x, y1);
  fresh.step(taught.x, y2);
  EXPECT_EQ(taught.brain.C(), fresh.C());
  EXPECT_EQ(taught.brain.h(), fresh.h());
}

TEST(Teaching, MotorTargetIsTrackedInAClosedLoop) {
  // taught every step, the motor output settles at the target; untaught it goes elsewhere
  const std::vector<double> target{0.6, -0.3};
  auto error = [&](double gain) {
    Warm w(100, pc::HomeokinesisConfig{});
    double sum = 0;
    for (int t = 0; t < 1500; ++t) {
      w.brain.set_motor_teaching(target, gain);
      w.step();
      if (t >= 1000) sum += std::hypot(w.y[0] - target[0], w.y[1] - target[1]);
    }
    return sum / 500;
  };
  const double taught = error(2.0), untaught = error(0.0);
  std::printf("distance to the motor target: taught %.4f, untaught %.4f\n", taught, untaught);
  EXPECT_LT(taught, 0.1);
  EXPECT_GT(untaught, 3 * taught);
}

TEST(Teaching, SensorTargetGoesThroughTheSelfModel) {
  Warm w(400, pc::HomeokinesisConfig{});
  // a target the plant can reach: Astar (0.4, 0.3)
  const Eigen::VectorXd target = (Eigen::VectorXd(3) << 0.46, 0.12, 0.35).finished();
  w.brain.set_sensor_teaching({target.data(), 3}, 1.0);
  // y_G = (A^T A + reg I)^{-1} A^T (x_G - S x - b), clipped
  const auto& b = w.brain;
  const Eigen::MatrixXd AtA = b.A().transpose() * b.A() +
                              pc::Homeokinesis::kTeachRegulariser * Eigen::MatrixXd::Identity(2, 2);
  const Eigen::VectorXd want =
      (AtA.inverse() * b.A().transpose() * (target - b.S() * vec(w.x_last) - b.b()))
          .cwiseMax(-0.95)
          .cwiseMin(0.95);
  EXPECT_LT((b.teaching_target() - want).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(b.teaching_gain(), 1.0);
  // taught every step, the sensors come near the target
  double sum = 0, rest = 0;
  for (int t = 0; t < 1500; ++t) {
    w.brain.set_sensor_teaching({target.data(), 3}, 2.0);
    w.step();
    if (t >= 1000) sum += (vec(w.x) - target).norm();
  }
  Warm u(1900, pc::HomeokinesisConfig{});
  for (int t = 0; t < 500; ++t) {
    u.step();
    rest += (vec(u.x) - target).norm();
  }
  std::printf("distance to the sensor target: taught %.4f, untaught %.4f\n", sum / 500, rest / 500);
  EXPECT_LT(sum / 500, 0.06);
  EXPECT_GT(rest / 500, 3 * sum / 500);
}

TEST(Teaching, WrongSizesThrowAndTargetsAreClipped) {
  pc::Homeokinesis b(3, 2);
  const std::vector<double> three{0, 0, 0}, two{5, -5};
  EXPECT_THROW(b.set_motor_teaching(three, 1), std::invalid_argument);
  EXPECT_THROW(b.set_sensor_teaching(two, 1), std::invalid_argument);
  b.set_motor_teaching(two, 1);
  EXPECT_EQ(b.teaching_target()(0), 0.95);
  EXPECT_EQ(b.teaching_target()(1), -0.95);
  // only the brains that can be taught say so; DEP and the sine cannot
  pc::SineController sine(3, 2);
  pc::Dep dep(3, 2);
  EXPECT_NE(pc::capability<pc::Teachable>(b), nullptr);
  EXPECT_EQ(pc::capability<pc::Teachable>(sine), nullptr);
  EXPECT_EQ(pc::capability<pc::Teachable>(dep), nullptr);
}

TEST(Teaching, TaughtStepAllocatesNothing) {
#ifdef PLAYFUL_COUNT_MALLOC
  for (int size : {2, 7, 18}) {
    const auto n = static_cast<std::size_t>(size);
    pc::Homeokinesis brain(n, n);
    std::vector<double> x(n, 0.1), y(n), target(n, 0.5);
    brain.step(x, y);
    g_allocations = 0;
    g_counting = true;
    for (int t = 0; t < 20; ++t) {
      x[static_cast<std::size_t>(t % size)] += 0.05;
      brain.set_motor_teaching(target, 1.0);
      brain.step(x, y);
      brain.set_sensor_teaching(target, 1.0);
      brain.step(x, y);
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << "size " << size;
  }
#else
  GTEST_SKIP() << "allocation counting needs glibc without AddressSanitizer";
#endif
}
