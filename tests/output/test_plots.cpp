// the plots' reduction of a series (the envelope) and the script drawn from it
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "../malloc_counter.hpp"
#include "playful/sim/analysis/envelope.hpp"  // internal
#include "playful/sim/output/recorder.hpp"
#include "sim/output/plots.hpp"  // internal

using namespace playful;
using sim::Envelope;

TEST(Envelope, KeepsEveryRowsMinimumMaximumAndMeanThroughTheMerges) {
  // 10000 rows into at most 64 bins: the bins end up 2^k rows wide
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> values(10000);
  for (auto& v : values) v = u(rng);
  values[4321] = 50;  // a spike: it must survive the reduction
  Envelope env(1, 64);
  for (std::size_t i = 0; i < values.size(); ++i)
    env.add(0.05 * static_cast<double>(i), {&values[i], 1});
  ASSERT_GE(env.bins(), 32u);
  ASSERT_LE(env.bins(), 64u);
  const double w = env.width();
  const auto per_bin = static_cast<std::size_t>(std::llround(w / 0.05));
  EXPECT_EQ(per_bin & (per_bin - 1), 0u) << "bins of a power of two rows";
  std::size_t seen = 0;
  double top = -1e300;
  for (std::size_t b = 0; b < env.bins(); ++b) {
    // the rows of this bin, recomputed from the raw values
    const std::size_t lo = b * per_bin, hi = std::min(values.size(), lo + per_bin);
    ASSERT_EQ(env.rows(b), hi - lo) << b;
    double mn = 1e300, mx = -1e300, sum = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      mn = std::min(mn, values[i]);
      mx = std::max(mx, values[i]);
      sum += values[i];
    }
    EXPECT_EQ(env.min(b, 0), mn) << b;
    EXPECT_EQ(env.max(b, 0), mx) << b;
    EXPECT_NEAR(env.mean(b, 0), sum / static_cast<double>(hi - lo), 1e-12) << b;
    EXPECT_NEAR(env.time(b), 0.05 * (static_cast<double>(lo + hi - 1) / 2), 1e-9) << b;
    seen += env.rows(b);
    top = std::max(top, env.max(b, 0));
  }
  EXPECT_EQ(seen, values.size());
  EXPECT_EQ(top, 50);
}

TEST(Envelope, LeavesOutValuesThatAreNotFinite) {
  Envelope env(2, 8);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 4; ++i) {
    const double row[2] = {static_cast<double>(i), i == 2 ? nan : 1.0};
    env.add(i, row);
  }
  EXPECT_EQ(env.mean(2, 0), 2);
  EXPECT_TRUE(std::isnan(env.mean(2, 1)));
  EXPECT_EQ(env.mean(1, 1), 1);
}

TEST(Envelope, RunningMedianIgnoresASingleSpike) {
  Envelope env(1, 64);
  for (int i = 0; i < 40; ++i) {
    const double v = i == 20 ? 100.0 : 1.0;
    env.add(i, {&v, 1});
  }
  const auto m = env.running_median(0, 2);
  ASSERT_EQ(m.size(), env.bins());
  EXPECT_EQ(m[20], 1.0);
  EXPECT_EQ(env.max(20, 0), 100.0);
}

TEST(Envelope, AddsWithoutAllocating) {
  Envelope env(12, 1024);
  std::vector<double> row(12, 0.5);
#ifdef PLAYFUL_COUNT_MALLOC
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 100000; ++i) env.add(0.01 * i, row);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  // the counter counts
  EXPECT_GT(malloc_counter_probe(), 0);
#else
  for (int i = 0; i < 100000; ++i) env.add(0.01 * i, row);
#endif
  EXPECT_LE(env.bins(), 1024u);
}

TEST(PlotData, FindsTheDrawnColumnsAndFeedsThemToTheEnvelope) {
  const std::vector<std::string> header = {"t",       "x_a",      "x_b",    "y_a",    "E",
                                           "C[0][0]", "feedback", "body_x", "body_y", "ring"};
  sim::PlotData data(header, 16);
  EXPECT_TRUE(data.columns().drawable());
  EXPECT_EQ(data.columns().sensor_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(data.columns().motor_names, (std::vector<std::string>{"a"}));
  EXPECT_EQ(data.columns().model_error, -1);
  // two sensors, a motor, feedback, E, body x and y: seven channels; C[0][0] and ring left out
  EXPECT_EQ(data.envelope().channels(), 7u);
  for (int i = 0; i < 10; ++i) {
    const std::vector<double> row = {0.1 * i, 1, 2, 3, 4, 99, 5, 6, 7, 8};
    data.add_row(row);
  }
  EXPECT_EQ(data.envelope().mean(0, static_cast<std::size_t>(data.channel(4))), 4);
  EXPECT_EQ(data.envelope().mean(0, static_cast<std::size_t>(data.channel(6))), 5);
  EXPECT_EQ(data.channel(5), -1);
  // the script draws the four figures, each from its own data blocks
  const auto parts = sim::plot_scripts(data, {"test", {}});
  ASSERT_EQ(parts.size(), 4u);
  std::string all;
  for (const auto& p : parts) all += p;
  for (const char* f : {"sensors.png", "motors.png", "learning.png", "track.png"})
    EXPECT_NE(all.find(f), std::string::npos) << f;
  EXPECT_EQ(all.find("model error"), std::string::npos) << "no xi_norm column, no panel";
}

TEST(PlotData, SeesTheValuesAsSeriesCsvHoldsThem) {
  // rows fed as the run has them and as they are read back from their series.csv text give the
  // same envelope, bit for bit: playful-plot remakes the run's own plots
  const std::vector<std::string> header = {"t", "x_a", "y_a", "E", "body_x", "body_y"};
  sim::PlotData exact(header, 8), read_back(header, 8);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  double t = 0;
  for (int i = 0; i < 500; ++i) {
    t += 0.05;  // accumulates the binary error of 0.05, as the simulated clock does
    std::vector<double> row = {t, u(rng), u(rng) / 3, std::exp(10 * u(rng)), u(rng), 1 / 3.0};
    exact.add_row(row);
    for (double& v : row) {
      char text[32];
      char* end = sim::format_number(text, v);
      v = std::strtod(std::string(text, end).c_str(), nullptr);
    }
    read_back.add_row(row);
  }
  const Envelope& a = exact.envelope();
  const Envelope& b = read_back.envelope();
  ASSERT_EQ(a.bins(), b.bins());
  EXPECT_EQ(a.width(), b.width());
  for (std::size_t bin = 0; bin < a.bins(); ++bin)
    for (std::size_t c = 0; c < a.channels(); ++c) {
      EXPECT_EQ(a.min(bin, c), b.min(bin, c));
      EXPECT_EQ(a.max(bin, c), b.max(bin, c));
      EXPECT_EQ(a.mean(bin, c), b.mean(bin, c));
    }
  // and the values are the recorded ones, not the exact: 1/3 has more digits than series.csv
  EXPECT_NEAR(a.mean(0, 4), 0.333333333, 1e-15);
  EXPECT_GT(std::abs(a.mean(0, 4) - 1 / 3.0), 1e-10);
}
