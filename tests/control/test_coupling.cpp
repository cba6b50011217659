// cross-motor coupling: the shift and permutation maps, the threshold, the clip and the sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "playful/control/coupling.hpp"

namespace pc = playful::control;

TEST(MotorCoupling, ShiftMapsEachMotorToItsSourceEitherWay) {
  const auto up = pc::MotorCoupling::shift(5, 2, 0.4);
  EXPECT_EQ(up.permutation(), (std::vector<std::size_t>{2, 3, 4, 0, 1}));
  const auto down = pc::MotorCoupling::shift(5, -1, 0.4);
  EXPECT_EQ(down.permutation(), (std::vector<std::size_t>{4, 0, 1, 2, 3}));
  const auto round = pc::MotorCoupling::shift(4, 9, 0.4);
  EXPECT_EQ(round.permutation(), (std::vector<std::size_t>{1, 2, 3, 0}));
}

TEST(MotorCoupling, StrongSourcesPullWeakOnesLeaveTheMotorAlone) {
  const auto c = pc::MotorCoupling::shift(4, 1, 0.4);
  const std::vector<double> y{0.1, -0.5, 0.39, 0.99};
  std::vector<double> t(4);
  c.targets(y, t);
  // motor 0 copies motor 1 (-0.5), motor 1 copies motor 2 (0.39, too weak: keeps -0.5),
  // motor 2 copies motor 3 (0.99, clipped to 0.95), motor 3 copies motor 0 (0.1, too weak)
  EXPECT_EQ(t, (std::vector<double>{-0.5, -0.5, 0.95, 0.95}));
  // a threshold 0 always pulls
  const auto always = pc::MotorCoupling::shift(4, 1, 0.0);
  always.targets(y, t);
  EXPECT_EQ(t, (std::vector<double>{-0.5, 0.39, 0.95, 0.1}));
}

TEST(MotorCoupling, SignMinusOnePullsToTheOppositeOfTheSource) {
  const auto c = pc::MotorCoupling::shift(4, 1, 0.4, 1, -1);
  EXPECT_EQ(c.sign(), -1);
  const std::vector<double> y{0.1, -0.5, 0.39, 0.99};
  std::vector<double> t(4);
  c.targets(y, t);
  // as the plain coupling, the strong sources negated: motor 0 gets 0.5, motor 2 -0.95
  EXPECT_EQ(t, (std::vector<double>{0.5, -0.5, -0.95, 0.95}));
  // a uniform pose meets the plain coupling and is pulled away from itself by the opposite one
  const std::vector<double> coil(4, 0.6);
  pc::MotorCoupling::shift(4, 1, 0.4).targets(coil, t);
  EXPECT_EQ(t, coil);
  c.targets(coil, t);
  EXPECT_EQ(t, (std::vector<double>(4, -0.6)));
  EXPECT_THROW(pc::MotorCoupling::shift(4, 1, 0.4, 1, 0), std::invalid_argument);
  EXPECT_THROW(pc::MotorCoupling::shift(4, 1, 0.4, 1, 0.5), std::invalid_argument);
}

TEST(MotorCoupling, PermutationPairsAndBadInput) {
  const pc::MotorCoupling pairs({1, 0, 3, 2}, 0.2);
  const std::vector<double> y{0.3, -0.6, 0.7, 0.1};
  std::vector<double> t(4);
  pairs.targets(y, t);
  // motor 2's source (0.1) is under the threshold 0.2: it keeps its own 0.7
  EXPECT_EQ(t, (std::vector<double>{-0.6, 0.3, 0.7, 0.7}));
  EXPECT_THROW(pc::MotorCoupling({0, 4, 1, 2}, 0.4), std::invalid_argument);
  EXPECT_THROW(pc::MotorCoupling({}, 0.4), std::invalid_argument);
  EXPECT_THROW(pc::MotorCoupling({0, 1}, -0.1), std::invalid_argument);
  std::vector<double> three(3);
  EXPECT_THROW(pairs.targets(y, three), std::invalid_argument);
}

TEST(MotorCoupling, DelayedSourcesComeFromTheRememberedCommands) {
  auto c = pc::MotorCoupling::shift(2, 1, 0.0, 3);
  EXPECT_EQ(c.delay(), 3);
  std::vector<double> t(2);
  // pushes of (k, -k) / 10: motor 0 copies motor 1 and motor 1 motor 0, three pushes back
  for (int k = 1; k <= 6; ++k) {
    const std::vector<double> y{0.1 * k, -0.1 * k};
    c.push(y, t);
    const int back = std::max(1, k - 2);  // the oldest remembered while fewer than 3
    EXPECT_DOUBLE_EQ(t[0], -0.1 * back) << k;
    EXPECT_DOUBLE_EQ(t[1], 0.1 * back) << k;
  }
  // the history, oldest first, and a copy restored from it gives the same targets on
  const auto h = c.history();
  ASSERT_EQ(h.size(), 6u);
  EXPECT_DOUBLE_EQ(h[0], 0.4);
  EXPECT_DOUBLE_EQ(h[5], -0.6);
  auto d = pc::MotorCoupling::shift(2, 1, 0.0, 3);
  d.restore_history(h);
  std::vector<double> t2(2);
  for (int k = 7; k <= 9; ++k) {
    const std::vector<double> y{0.1 * k, -0.1 * k};
    c.push(y, t);
    d.push(y, t2);
    EXPECT_EQ(t, t2) << k;
  }
  EXPECT_THROW(d.restore_history(std::vector<double>(5)), std::invalid_argument);
  EXPECT_THROW(d.restore_history(std::vector<double>(8)), std::invalid_argument);
  EXPECT_THROW(pc::MotorCoupling::shift(2, 1, 0.0, 0), std::invalid_argument);
  // delay 1 is targets() of the last commands
  auto one = pc::MotorCoupling::shift(3, 1, 0.4, 1);
  const std::vector<double> y{0.5, -0.2, 0.9};
  std::vector<double> a(3), b(3);
  one.push(y, a);
  one.targets(y, b);
  EXPECT_EQ(a, b);
}
