// the homeokinetic controller: configuration, inspectables, robustness, model learning,
// determinism, frozen mode and a step that allocates nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "../malloc_counter.hpp"
#include "playful/control/homeokinesis.hpp"

namespace pc = playful::control;

namespace {

// a plant x_{t+1} = Astar y_t + noise (uniform in [-noise, noise])
struct Plant {
  Eigen::MatrixXd Astar;
  double noise;
  std::mt19937_64 rng;
  Eigen::VectorXd next(const std::vector<double>& y) {
    std::uniform_real_distribution<double> u(-noise, noise);
    Eigen::VectorXd x =
        Astar * Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
    for (Eigen::Index i = 0; i < x.size(); ++i) x(i) += u(rng);
    return x;
  }
};

// runs a controller in a closed loop with a plant for `steps` steps
void run_loop(pc::Homeokinesis& brain, Plant& plant, int steps) {
  std::vector<double> y(brain.motor_count(), 0.0);
  Eigen::VectorXd x = plant.next(y);
  for (int t = 0; t < steps; ++t) {
    brain.step({x.data(), static_cast<std::size_t>(x.size())}, y);
    x = plant.next(y);
  }
}

Plant coupled_plant(Eigen::Index n, Eigen::Index m, std::uint64_t seed) {
  Plant p{Eigen::MatrixXd::Zero(n, m), 0.05, std::mt19937_64(seed)};
  for (Eigen::Index i = 0; i < n; ++i) p.Astar(i, i % m) = 1.0;
  return p;
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace

TEST(HomeokinesisConfig, DefaultsAreValidAndSubcritical) {
  pc::HomeokinesisConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_LT(c.c0, 1.0);
  EXPECT_EQ(c.creativity, 0.0);
  EXPECT_EQ(c.harmony, 0.0);
  EXPECT_TRUE(c.learning);
}

TEST(HomeokinesisConfig, ValidateNamesMemberAndValue) {
  pc::HomeokinesisConfig c;
  c.epsC = -0.5;
  try {
    c.validate();
    FAIL() << "no throw";
  } catch (const playful::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("epsC"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-0.5"), std::string::npos) << e.what();
  }
  c = {};
  c.steps4Delay = 0;
  EXPECT_THROW(c.validate(), playful::InputError);
  c = {};
  c.lambda = 0;
  EXPECT_THROW(c.validate(), playful::InputError);
  c = {};
  c.cmax = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(c.validate(), playful::InputError);
  c = {};
  c.epsA = 1;
  EXPECT_THROW(pc::Homeokinesis(2, 2,
                                [] {
                                  pc::HomeokinesisConfig b;
                                  b.amax = 0;
                                  return b;
                                }()),
               playful::InputError);
}

TEST(HomeokinesisConfig, BindsEveryMember) {
  pc::HomeokinesisConfig c;
  playful::ParamTable t;
  c.bind(t);
  const char* members[] = {"epsC",        "c0",
                           "lambda",      "cmax",
                           "hmax",        "ctrl_norm",
                           "creativity",  "v_avg_rate",
                           "harmony",     "epsA",
                           "amax",        "damping",
                           "factorS",     "factorb",
                           "model_norm",  "root_scale",
                           "log_scale",   "norm_eps",
                           "steps4Delay", "steps4Averaging",
                           "learning",    "feedback_every",
                           "inspect_all", "inspect_block"};
  for (const char* name : members)
    EXPECT_TRUE(t.has(std::string("brain.homeokinesis.") + name)) << name;
  EXPECT_EQ(t.params().size(), std::size(members));
  t.set("brain.homeokinesis.epsC", "0.3");
  t.set("brain.homeokinesis.ctrl_norm", "root");
  t.set("brain.homeokinesis.model_norm", "log");
  t.set("brain.homeokinesis.steps4Delay", "3");
  t.set("brain.homeokinesis.learning", "false");
  EXPECT_EQ(c.epsC, 0.3);
  EXPECT_EQ(c.ctrl_norm, pc::ErrorNorm::root);
  EXPECT_EQ(c.model_norm, pc::ErrorNorm::log);
  EXPECT_EQ(c.steps4Delay, 3);
  EXPECT_FALSE(c.learning);
  EXPECT_THROW(t.set("brain.homeokinesis.ctrl_norm", "square"), playful::InputError);
  EXPECT_THROW(t.set("brain.homeokinesis.lambda", "0"), playful::InputError);
  pc::HomeokinesisConfig d;
  playful::ParamTable u;
  d.bind(u, "brain");
  EXPECT_TRUE(u.has("brain.epsC"));
}

TEST(Homeokinesis, JuvenileState) {
  pc::HomeokinesisConfig cfg;
  pc::Homeokinesis brain(6, 3, cfg);
  EXPECT_EQ(brain.sensor_count(), 6u);
  EXPECT_EQ(brain.motor_count(), 3u);
  EXPECT_TRUE(same_bits(brain.C(), cfg.c0 * Eigen::MatrixXd::Identity(3, 6)));
  EXPECT_TRUE(same_bits(brain.A(), Eigen::MatrixXd::Identity(6, 3)));
  EXPECT_TRUE(brain.S().isZero(0));
  EXPECT_TRUE(brain.h().isZero(0));
  EXPECT_TRUE(brain.b().isZero(0));
  EXPECT_EQ(brain.steps(), 0u);
  EXPECT_THROW(pc::Homeokinesis(0, 2), std::invalid_argument);
}

TEST(Homeokinesis, InspectablesByName) {
  pc::Homeokinesis small(2, 2);
  const auto& names = small.inspectable_names();
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "E");
  EXPECT_EQ(names[1], "xi_norm");
  EXPECT_EQ(names[2], "feedback");
  auto index = [&](const std::string& n) {
    return std::find(names.begin(), names.end(), n) - names.begin();
  };
  for (const char* n : {"C[0][1]", "C[1][0]", "h[1]", "A[1][1]", "S[0][1]", "b[0]"})
    EXPECT_LT(index(n), static_cast<long>(names.size())) << n;
  for (const auto& n : names) EXPECT_EQ(n.find(','), std::string::npos) << n;

  // the values follow the names
  std::vector<double> y(2);
  const double x[2] = {0.3, -0.2};
  for (int t = 0; t < 5; ++t) small.step(x, y);
  std::vector<double> values(names.size());
  small.inspectables(values);
  EXPECT_EQ(values[0], small.E());
  EXPECT_EQ(values[1], small.xi_norm());
  EXPECT_EQ(values[2], small.feedback());
  EXPECT_EQ(values[static_cast<std::size_t>(index("C[0][1]"))], small.C()(0, 1));
  EXPECT_EQ(values[static_cast<std::size_t>(index("b[1]"))], small.b()(1));
  for (std::size_t i = 0; i < names.size(); ++i)
    EXPECT_EQ(small.inspectable(i), values[i]) << names[i];
  EXPECT_THROW((void)small.inspectable(names.size()), std::out_of_range);

  // a big brain shows diagonals and leading blocks, or everything on request
  pc::Homeokinesis big(12, 12);
  EXPECT_EQ(big.inspectable_names().size(), 3u + 3 * (12 + 2) + 12 + 12);
  pc::HomeokinesisConfig all;
  all.inspect_all = true;
  pc::Homeokinesis full(4, 3, all);
  EXPECT_EQ(full.inspectable_names().size(), 3u + 12 + 3 + 12 + 16 + 4);
  EXPECT_EQ(full.inspectable_names().back(), "b[3]");
}

TEST(Homeokinesis, NonFiniteSensorIsRejectedWithoutLearning) {
  pc::Homeokinesis brain(5, 5);
  Plant plant = coupled_plant(5, 5, 1);
  run_loop(brain, plant, 50);
  const Eigen::MatrixXd C = brain.C();
  const Eigen::MatrixXd A = brain.A();
  const auto steps = brain.steps();
  std::vector<double> x(5, 0.1), y(5);
  x[3] = std::numeric_limits<double>::quiet_NaN();
  try {
    brain.step(x, y);
    FAIL() << "no throw";
  } catch (const playful::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor 3 is nan"), std::string::npos) << e.what();
  }
  x[3] = 0.1;
  x[0] = -std::numeric_limits<double>::infinity();
  EXPECT_THROW(brain.step(x, y), playful::NumericalError);
  EXPECT_THROW(brain.step_no_learning(x, y), playful::NumericalError);
  EXPECT_TRUE(same_bits(brain.C(), C));
  EXPECT_TRUE(same_bits(brain.A(), A));
  EXPECT_EQ(brain.steps(), steps);
}

TEST(Homeokinesis, WrongSizesThrow) {
  pc::Homeokinesis brain(3, 2);
  std::vector<double> x(3), y(2), x4(4), y3(3);
  EXPECT_THROW(brain.step(x4, y), std::invalid_argument);
  EXPECT_THROW(brain.step(x, y3), std::invalid_argument);
  EXPECT_THROW(brain.set_controller(Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Zero(2)),
               std::invalid_argument);
}

TEST(Homeokinesis, SingularLoopStaysFinite) {
  // A = 0, S = 0 gives L = 0: only lambda keeps (L L^T + lambda I)^{-1} finite
  for (double lambda : {1e-12, 1e-4}) {
    pc::HomeokinesisConfig cfg;
    cfg.lambda = lambda;
    cfg.epsA = 0;
    pc::Homeokinesis brain(4, 3, cfg);
    brain.set_model(Eigen::MatrixXd::Zero(4, 3), Eigen::MatrixXd::Zero(4, 4),
                    Eigen::VectorXd::Zero(4));
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<double> x(4), y(3);
    for (int t = 0; t < 500; ++t) {
      for (auto& v : x) v = u(rng);
      brain.step(x, y);
      for (double v : y) ASSERT_TRUE(std::isfinite(v));
      ASSERT_TRUE(std::isfinite(brain.E()));
      ASSERT_TRUE(std::isfinite(brain.feedback()));
    }
    EXPECT_TRUE(brain.C().allFinite());
    EXPECT_TRUE(brain.h().allFinite());
    EXPECT_EQ(brain.skipped_updates(), 0u);
  }
}

TEST(Homeokinesis, NearlySingularLoopAndHugeSensorsStayFinite) {
  pc::HomeokinesisConfig cfg;
  cfg.lambda = 1e-12;
  pc::Homeokinesis brain(3, 3, cfg);
  brain.set_model(1e-9 * Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Zero(3, 3),
                  Eigen::VectorXd::Zero(3));
  std::vector<double> y(3);
  const double xs[3][3] = {{1e6, -1e6, 3}, {0, 0, 0}, {1e-300, 1e300, -1e300}};
  for (int t = 0; t < 30; ++t) {
    brain.step(xs[t % 3], y);
    for (double v : y) ASSERT_TRUE(std::isfinite(v));
  }
  EXPECT_TRUE(brain.C().allFinite());
  EXPECT_TRUE(brain.A().allFinite());
  EXPECT_TRUE(brain.S().allFinite());
}

TEST(Homeokinesis, UpdatesAreClipped) {
  pc::HomeokinesisConfig cfg;
  cfg.epsC = 10;
  cfg.epsA = 10;
  cfg.cmax = 1e-3;
  cfg.hmax = 2e-3;
  cfg.amax = 3e-3;
  pc::Homeokinesis brain(3, 2, cfg);
  std::vector<double> y(2);
  const double x0[3] = {0.9, -0.8, 0.5};
  const double x1[3] = {-0.9, 0.7, -0.6};
  brain.step(x0, y);
  Eigen::MatrixXd C = brain.C(), A = brain.A(), S = brain.S();
  Eigen::VectorXd h = brain.h(), b = brain.b();
  brain.step(x1, y);
  EXPECT_LE((brain.C() - C).cwiseAbs().maxCoeff(), 1e-3 + 1e-15);
  EXPECT_LE((brain.h() - h).cwiseAbs().maxCoeff(), 2e-3 + 1e-15);
  EXPECT_LE((brain.A() - A).cwiseAbs().maxCoeff(), 3e-3 + 1e-15);
  EXPECT_LE((brain.S() - S).cwiseAbs().maxCoeff(), 3e-3 + 1e-15);
  EXPECT_LE((brain.b() - b).cwiseAbs().maxCoeff(), 3e-3 + 1e-15);
  EXPECT_GT((brain.C() - C).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Homeokinesis, LearnsLinearPlant) {
  // x_{t+1} = Astar y_t + noise, the controller frozen in a mildly exciting state
  const Eigen::Index n = 3, m = 2;
  Eigen::MatrixXd Astar(n, m);
  Astar << 0.8, -0.3, 0.2, 0.6, -0.5, 0.4;
  pc::HomeokinesisConfig cfg;
  cfg.epsC = 0;
  cfg.epsA = 0.002;
  cfg.c0 = 2.0;
  cfg.factorS = 0;
  cfg.factorb = 0;
  cfg.damping = 0;
  pc::Homeokinesis brain(n, m, cfg);
  Plant plant{Astar, 0.6, std::mt19937_64(9)};
  run_loop(brain, plant, 60000);
  EXPECT_LE((brain.A() - Astar).cwiseAbs().maxCoeff(), 0.05) << brain.A();
  EXPECT_LT(brain.xi_norm(), 1.2);
}

TEST(Homeokinesis, ExtendedModelLearnsSensorResponseAndBias) {
  // x_{t+1} = Astar y_t + Sstar x_t + bstar + noise
  const Eigen::Index n = 2, m = 2;
  Eigen::MatrixXd Astar(n, m), Sstar(n, n);
  Astar << 0.7, 0.1, -0.2, 0.5;
  Sstar << 0.3, 0.0, 0.1, -0.2;
  Eigen::VectorXd bstar(n);
  bstar << 0.1, -0.15;
  pc::HomeokinesisConfig cfg;
  cfg.epsC = 0;
  cfg.epsA = 0.005;
  cfg.c0 = 4.0;
  cfg.damping = 0;
  pc::Homeokinesis brain(n, m, cfg);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<double> y(m);
  for (int t = 0; t < 60000; ++t) {
    brain.step({x.data(), 2}, y);
    Eigen::VectorXd next = Astar * Eigen::Map<Eigen::VectorXd>(y.data(), m) + Sstar * x + bstar;
    for (Eigen::Index i = 0; i < n; ++i) next(i) += u(rng);
    x = next;
  }
  EXPECT_LE((brain.A() - Astar).cwiseAbs().maxCoeff(), 0.08) << brain.A();
  EXPECT_LE((brain.S() - Sstar).cwiseAbs().maxCoeff(), 0.08) << brain.S();
  EXPECT_LE((brain.b() - bstar).cwiseAbs().maxCoeff(), 0.03) << brain.b();
}

TEST(Homeokinesis, SameInputsGiveBitIdenticalState) {
  pc::HomeokinesisConfig cfg;
  cfg.ctrl_norm = pc::ErrorNorm::root;
  pc::Homeokinesis a(6, 4, cfg), b(6, 4, cfg), c(6, 4, cfg);
  Plant pa = coupled_plant(6, 4, 5), pb = coupled_plant(6, 4, 5), pc_ = coupled_plant(6, 4, 6);
  run_loop(a, pa, 2000);
  run_loop(b, pb, 2000);
  run_loop(c, pc_, 2000);
  EXPECT_TRUE(same_bits(a.C(), b.C()));
  EXPECT_TRUE(same_bits(a.h(), b.h()));
  EXPECT_TRUE(same_bits(a.A(), b.A()));
  EXPECT_TRUE(same_bits(a.S(), b.S()));
  EXPECT_FALSE(same_bits(a.C(), c.C()));
}

TEST(Homeokinesis, FrozenModeHoldsEveryLearnedQuantity) {
  pc::Homeokinesis brain(3, 3);
  Plant plant = coupled_plant(3, 3, 2);
  run_loop(brain, plant, 200);
  const Eigen::MatrixXd C = brain.C(), A = brain.A(), S = brain.S();
  const Eigen::VectorXd h = brain.h(), b = brain.b();
  std::vector<double> y(3);
  for (int t = 0; t < 100; ++t) {
    Eigen::VectorXd x = plant.next(y);
    brain.step_no_learning({x.data(), 3}, y);
  }
  EXPECT_TRUE(same_bits(brain.C(), C));
  EXPECT_TRUE(same_bits(brain.A(), A));
  EXPECT_TRUE(same_bits(brain.S(), S));
  EXPECT_TRUE(same_bits(brain.h(), h));
  EXPECT_TRUE(same_bits(brain.b(), b));
  EXPECT_EQ(brain.steps(), 300u);
  EXPECT_GT(brain.xi_norm(), 0.0);

  // the learning flag does the same through step()
  pc::HomeokinesisConfig cfg;
  cfg.learning = false;
  pc::Homeokinesis frozen(3, 3, cfg);
  run_loop(frozen, plant, 100);
  EXPECT_TRUE(same_bits(frozen.C(), cfg.c0 * Eigen::MatrixXd::Identity(3, 3)));
  EXPECT_TRUE(same_bits(frozen.A(), Eigen::MatrixXd::Identity(3, 3)));
}

TEST(Homeokinesis, ActsOnTheLatestSensorsThroughTanh) {
  pc::HomeokinesisConfig cfg;
  cfg.c0 = 0.5;
  pc::Homeokinesis brain(2, 2, cfg);
  const double x[2] = {0.4, -1.0};
  std::vector<double> y(2);
  brain.step(x, y);  // nothing to learn from yet: C, h untouched
  EXPECT_DOUBLE_EQ(y[0], std::tanh(0.2));
  EXPECT_DOUBLE_EQ(y[1], std::tanh(-0.5));
  EXPECT_TRUE(same_bits(brain.C(), 0.5 * Eigen::MatrixXd::Identity(2, 2)));
}

TEST(Homeokinesis, DelayAndAveraging) {
  pc::HomeokinesisConfig cfg;
  cfg.steps4Delay = 3;
  cfg.steps4Averaging = 4;
  cfg.c0 = 1.0;
  pc::Homeokinesis brain(1, 1, cfg);
  std::vector<double> y(1);
  const double xs[4] = {0.1, 0.2, 0.3, 0.4};
  for (int t = 0; t < 3; ++t) {
    brain.step({&xs[t], 1}, y);
    EXPECT_EQ(brain.C()(0, 0), 1.0) << "learning before x_{t-d} exists";
  }
  EXPECT_DOUBLE_EQ(y[0], std::tanh((0.1 + 0.2 + 0.3) / 3));
  brain.step({&xs[3], 1}, y);
  EXPECT_NE(brain.C()(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(y[0], std::tanh(brain.C()(0, 0) * 0.25 + brain.h()(0)));
}

TEST(Homeokinesis, NormalisationsCreativityAndHarmonyRunFinite) {
  for (auto norm : {pc::ErrorNorm::plain, pc::ErrorNorm::root, pc::ErrorNorm::log}) {
    pc::HomeokinesisConfig cfg;
    cfg.ctrl_norm = norm;
    cfg.model_norm = norm;
    cfg.creativity = 0.5;
    cfg.harmony = 0.5;
    pc::Homeokinesis brain(4, 2, cfg);
    Plant plant = coupled_plant(4, 2, 8);
    run_loop(brain, plant, 1000);
    EXPECT_TRUE(brain.C().allFinite());
    EXPECT_TRUE(brain.A().allFinite());
    EXPECT_GT((brain.C() - cfg.c0 * Eigen::MatrixXd::Identity(2, 4)).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(Homeokinesis, HarmonyDescendsTheLoopPredictionError) {
  // with harmony the step of C, h adds epsC harmony (G' A^T xi) x^T: minus the gradient of |xi|^2/2
  // through y = g(C x + h), checked against central differences
  auto make = [](double harmony) {
    pc::HomeokinesisConfig cfg;
    cfg.harmony = harmony;
    cfg.epsC = 1e-3;
    cfg.epsA = 0;
    cfg.c0 = 0.7;
    return pc::Homeokinesis(2, 2, cfg);
  };
  pc::Homeokinesis plain = make(0), harmonic = make(2.0);
  const double x0[2] = {0.3, -0.6};
  const double x1[2] = {-0.2, 0.5};
  std::vector<double> y(2);
  plain.step(x0, y);
  harmonic.step(x0, y);
  plain.step(x1, y);
  harmonic.step(x1, y);
  const Eigen::MatrixXd dC = (harmonic.C() - plain.C()) / (1e-3 * 2.0);
  // gradient of |x1 - A g(C x0 + h)|^2 / 2 by central differences at the initial C, h = 0
  const Eigen::Map<const Eigen::Vector2d> xa(x0), xb(x1);
  auto half_sq = [&](const Eigen::MatrixXd& C) {
    const Eigen::Vector2d yy = (C * xa).array().tanh();
    return 0.5 * (xb - yy).squaredNorm();
  };
  const Eigen::MatrixXd C0 = 0.7 * Eigen::MatrixXd::Identity(2, 2);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      Eigen::MatrixXd Cp = C0, Cm = C0;
      Cp(i, j) += 1e-6;
      Cm(i, j) -= 1e-6;
      const double g = (half_sq(Cp) - half_sq(Cm)) / 2e-6;
      EXPECT_NEAR(dC(i, j), -g, 1e-6) << i << " " << j;
    }
}

TEST(Homeokinesis, FeedbackIsTheSampleWhenReadLater) {
  // one brain reads the feedback every step, the other only now and then: the same values
  pc::HomeokinesisConfig cfg;
  cfg.feedback_every = 3;
  pc::Homeokinesis often(3, 3, cfg), seldom(3, 3, cfg);
  std::vector<double> y(3);
  std::vector<double> x = {0.3, -0.2, 0.1};
  for (int t = 0; t < 40; ++t) {
    x[static_cast<std::size_t>(t % 3)] = 0.4 * std::sin(0.3 * t);
    often.step(x, y);
    seldom.step(x, y);
    const double f = often.feedback();
    if (t % 7 == 0 || t == 39) {
      EXPECT_EQ(seldom.feedback(), f) << t;
      EXPECT_EQ(seldom.inspectable(2), f) << t;
    }
  }
  EXPECT_GT(often.feedback(), 0.0);
}

TEST(Homeokinesis, UnstableModesCountTheEigenvaluesBeyondOne) {
  // at x = 0 (z = 0, g' = 1) with A = I and S = 0 the loop matrix is C itself
  pc::HomeokinesisConfig cfg;
  cfg.feedback_every = 1;
  pc::Homeokinesis brain(3, 3, cfg);
  Eigen::MatrixXd C = Eigen::Vector3d(2.0, -1.5, 0.5).asDiagonal();
  brain.set_controller(C, Eigen::VectorXd::Zero(3));
  brain.set_model(Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Zero(3, 3),
                  Eigen::VectorXd::Zero(3));
  std::vector<double> x(3, 0.0), y(3);
  for (int t = 0; t < 3; ++t) brain.step_no_learning(x, y);
  EXPECT_NEAR(brain.feedback(), 2.0, 1e-9);
  EXPECT_EQ(brain.unstable_modes(), 2);
  // a rotation by 45 degrees scaled by 1.2: a complex pair of modulus 1.2, and 0.9
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(3, 3);
  R << 0.8485, -0.8485, 0, 0.8485, 0.8485, 0, 0, 0, 0.9;
  brain.set_controller(R, Eigen::VectorXd::Zero(3));
  for (int t = 0; t < 3; ++t) brain.step_no_learning(x, y);
  EXPECT_EQ(brain.unstable_modes(), 2);
  // a controller without a loop matrix is not inspectable: it has no such modes to ask for
  pc::SineController sine(3, 3);
  EXPECT_EQ(pc::capability<pc::Inspectable>(sine), nullptr);
  EXPECT_NE(pc::capability<pc::Inspectable>(brain), nullptr);
}

TEST(Homeokinesis, StepAllocatesNothing) {
#ifdef PLAYFUL_COUNT_MALLOC
  for (int size : {2, 7, 18, 36}) {
    pc::HomeokinesisConfig cfg;
    cfg.feedback_every = 1;
    cfg.creativity = 0.1;
    cfg.harmony = 0.1;
    cfg.steps4Averaging = 3;
    pc::Homeokinesis brain(static_cast<std::size_t>(size), static_cast<std::size_t>(size), cfg);
    std::vector<double> x(static_cast<std::size_t>(size), 0.1), y(static_cast<std::size_t>(size));
    std::vector<double> values(brain.inspectable_names().size());
    brain.step(x, y);
    g_allocations = 0;
    g_counting = true;
    for (int t = 0; t < 20; ++t) {
      x[static_cast<std::size_t>(t % size)] += 0.05;
      brain.step(x, y);
      brain.step_no_learning(x, y);
      brain.inspectables(values);
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << "size " << size;
  }
  // the counter counts
  EXPECT_GT(malloc_counter_probe(), 0);
#else
  GTEST_SKIP() << "allocation counting needs glibc without AddressSanitizer";
#endif
}
