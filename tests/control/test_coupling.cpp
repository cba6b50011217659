// cross-motor coupling: the shift and permutation maps, the threshold, the clip and the sizes.
#include <gtest/gtest.h>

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
