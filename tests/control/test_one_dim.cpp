// the one-dimensional loop x' = y + noise: learning must lift c past 1 by itself.
#include <gtest/gtest.h>

#include "playful/control/homeokinesis.hpp"

namespace pc = playful::control;

namespace {

pc::OneDimConfig loop(std::uint64_t steps) {
  pc::OneDimConfig c;
  c.steps = steps;
  c.noise.kind = pc::NoiseKind::white;
  c.noise.strength = 0.05;
  return c;
}

}  // namespace

TEST(OneDim, LearningRaisesFeedbackPastCritical) {
  const auto samples = pc::run_one_dim(loop(12000), pc::one_dim_controller_config(), 1, 1000);
  ASSERT_EQ(samples.size(), 12u);
  // at rest first: the first window is at the noise level
  EXPECT_LT(samples.front().amplitude_rms, 2 * samples.front().noise_rms);
  // c passes the critical value 1 and settles a little above it
  double c_max = 0;
  for (const auto& s : samples) c_max = std::max(c_max, s.c);
  EXPECT_GT(c_max, 1.0);
  EXPECT_GT(samples.back().c, 1.05);
  EXPECT_LT(samples.back().c, 1.6);
  // the amplitude grows far above the noise
  EXPECT_GT(samples.back().amplitude_rms, 5 * samples.back().noise_rms);
  EXPECT_GT(samples.back().amplitude_rms, 0.3);
}

TEST(OneDim, ExtendedModelAlsoEmerges) {
  auto cfg = pc::one_dim_controller_config();
  cfg.factorS = 1;
  cfg.factorb = 1;
  const auto samples = pc::run_one_dim(loop(12000), cfg, 2, 1000);
  EXPECT_GT(samples.back().c, 1.0);
  EXPECT_GT(samples.back().amplitude_rms, 5 * samples.back().noise_rms);
}

TEST(OneDim, WithoutControllerLearningStaysAtNoiseLevel) {
  auto cfg = pc::one_dim_controller_config();
  cfg.epsC = 0;
  const auto samples = pc::run_one_dim(loop(12000), cfg, 1, 1000);
  for (const auto& s : samples) {
    EXPECT_EQ(s.c, 0.1);
    EXPECT_EQ(s.h, 0.0);
    EXPECT_LT(s.amplitude_rms, 1.5 * s.noise_rms);
  }
}

TEST(OneDim, DeterministicPerSeed) {
  const auto a = pc::run_one_dim(loop(3000), pc::one_dim_controller_config(), 7, 100);
  const auto b = pc::run_one_dim(loop(3000), pc::one_dim_controller_config(), 7, 100);
  const auto c = pc::run_one_dim(loop(3000), pc::one_dim_controller_config(), 8, 100);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].c, b[i].c);
    EXPECT_EQ(a[i].h, b[i].h);
    EXPECT_EQ(a[i].amplitude_rms, b[i].amplitude_rms);
  }
  EXPECT_NE(a.back().c, c.back().c);
}

TEST(OneDim, RejectsBadInput) {
  EXPECT_THROW(pc::run_one_dim(loop(10), pc::one_dim_controller_config(), 1, 0),
               playful::InputError);
  auto cfg = pc::one_dim_controller_config();
  cfg.epsC = -1;
  EXPECT_THROW(pc::run_one_dim(loop(10), cfg, 1, 1), playful::InputError);
  auto bad = loop(10);
  bad.noise.strength = -1;
  EXPECT_THROW(pc::run_one_dim(bad, pc::one_dim_controller_config(), 1, 1), playful::InputError);
}

TEST(OneDim, BindsEveryMember) {
  pc::OneDimConfig c;
  playful::ParamTable t;
  c.bind(t);
  t.set("one_dim.step_time", "0.02");
  t.set("one_dim.noise.strength", "0.2");
  EXPECT_EQ(c.step_time, 0.02);
  EXPECT_EQ(c.noise.strength, 0.2);
  // the length is the program's (--simtime), checked but not settable
  EXPECT_FALSE(t.has("one_dim.steps"));
  c.steps = 0;
  EXPECT_THROW(t.validate(), playful::InputError);
  EXPECT_TRUE(t.has("one_dim.noise.kind"));
  EXPECT_TRUE(t.has("one_dim.noise.tau"));
}

TEST(OneDim, RecordsTheMeanErrorsOfEachInterval) {
  // every step recorded, and every 10th: a sample's means are those of its ten steps
  const auto every = pc::run_one_dim(loop(200), pc::one_dim_controller_config(), 3, 1);
  const auto tenth = pc::run_one_dim(loop(200), pc::one_dim_controller_config(), 3, 10);
  ASSERT_EQ(every.size(), 200u);
  ASSERT_EQ(tenth.size(), 20u);
  for (const auto& s : every) {
    EXPECT_EQ(s.E_mean, s.E);
    EXPECT_EQ(s.xi_mean, s.xi);
  }
  for (std::size_t k = 0; k < tenth.size(); ++k) {
    double e = 0, xi = 0;
    for (std::size_t i = 10 * k; i < 10 * k + 10; ++i) {
      e += every[i].E;
      xi += every[i].xi;
    }
    EXPECT_NEAR(tenth[k].E_mean, e / 10, 1e-12 * (1 + e));
    EXPECT_NEAR(tenth[k].xi_mean, xi / 10, 1e-12 * (1 + xi));
    EXPECT_EQ(tenth[k].E, every[10 * k + 9].E);
  }
}
