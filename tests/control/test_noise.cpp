// sensor noise: deterministic per seed, white within bounds, coloured with the expected spread.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "playful/control/noise.hpp"

namespace pc = playful::control;

namespace {

std::vector<double> samples(const pc::NoiseConfig& cfg, std::uint64_t seed, std::size_t channels,
                            std::size_t steps) {
  pc::Noise noise(channels, cfg, seed);
  std::vector<double> out;
  std::vector<double> x(channels);
  for (std::size_t t = 0; t < steps; ++t) {
    std::fill(x.begin(), x.end(), 0.0);
    noise.add(x);
    out.insert(out.end(), x.begin(), x.end());
  }
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  const double mu = mean(v);
  double s = 0;
  for (double x : v) s += (x - mu) * (x - mu);
  return std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace

TEST(Noise, DeterministicPerSeed) {
  pc::NoiseConfig cfg;
  EXPECT_EQ(samples(cfg, 5, 3, 1000), samples(cfg, 5, 3, 1000));
  EXPECT_NE(samples(cfg, 5, 3, 1000), samples(cfg, 6, 3, 1000));
}

TEST(Noise, WhiteIsWithinBoundsWithUniformSpread) {
  pc::NoiseConfig cfg;
  cfg.kind = pc::NoiseKind::white;
  cfg.strength = 0.3;
  const auto v = samples(cfg, 1, 4, 20000);
  for (double x : v) {
    EXPECT_GE(x, -0.3);
    EXPECT_LE(x, 0.3);
  }
  EXPECT_NEAR(mean(v), 0.0, 0.01);
  EXPECT_NEAR(stddev(v), 0.3 / std::sqrt(3.0), 0.01);
}

TEST(Noise, ColouredMeanStaysBoundedWithExpectedSpread) {
  // m' = m + sqrt(tau) u - tau m has the stationary variance var(u) / (2 - tau)
  pc::NoiseConfig cfg;
  cfg.kind = pc::NoiseKind::coloured;
  cfg.strength = 0.1;
  cfg.tau = 0.05;
  const auto v = samples(cfg, 2, 1, 200000);
  double biggest = 0;
  for (double x : v) biggest = std::max(biggest, std::abs(x));
  const double expected = 0.1 / std::sqrt(3.0) / std::sqrt(2.0 - cfg.tau);
  EXPECT_LT(biggest, 8 * expected);
  EXPECT_NEAR(mean(v), 0.0, 0.2 * expected);
  EXPECT_NEAR(stddev(v), expected, 0.1 * expected);
  // coloured: neighbouring samples are strongly correlated
  double c = 0;
  for (std::size_t i = 1; i < v.size(); ++i) c += v[i] * v[i - 1];
  c /= static_cast<double>(v.size() - 1) * stddev(v) * stddev(v);
  EXPECT_GT(c, 0.9);
}

TEST(Noise, NoneAddsNothing) {
  pc::NoiseConfig cfg;
  cfg.kind = pc::NoiseKind::none;
  for (double x : samples(cfg, 3, 2, 100)) EXPECT_EQ(x, 0.0);
}

TEST(Noise, RejectsBadInput) {
  pc::NoiseConfig cfg;
  cfg.strength = -1;
  EXPECT_THROW(cfg.validate(), playful::InputError);
  cfg = {};
  cfg.tau = 0;
  EXPECT_THROW(pc::Noise(2, cfg, 1), playful::InputError);
  pc::Noise noise(2, pc::NoiseConfig{}, 1);
  std::vector<double> three(3);
  EXPECT_THROW(noise.add(three), std::invalid_argument);
}
