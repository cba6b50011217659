// coupling.hpp: cross-motor coupling, a soft symmetry constraint (docs/guided.md). Each motor i
// is given as a teaching target the last command of its source motor perm(i), when that command
// is strong enough; a shift perm(i) = (i + k) mod m asks for a travelling wave along a chain of
// motors, another permutation for a gait's pairing of legs. Knows nothing of physics.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace playful::control {

/// The motor targets of a cross-motor coupling: target_i = y_perm(i) when |y_perm(i)| is at
/// least the threshold, else y_i (no pull), each clipped to [-0.95, 0.95].
class MotorCoupling {
 public:
  /// motor i copies motor perm[i] (any map of 0 .. m-1 into itself); throws
  /// std::invalid_argument on an entry past m-1, no motors or a negative threshold
  MotorCoupling(std::vector<std::size_t> perm, double threshold);
  /// the shift coupling of m motors: perm(i) = (i + shift) mod m (shift may be negative)
  static MotorCoupling shift(std::size_t m, long shift, double threshold);
  /// the source motor of each motor
  const std::vector<std::size_t>& permutation() const { return perm_; }
  /// the threshold under which a source's command pulls nothing
  double threshold() const { return threshold_; }
  /// writes the targets for the last motor commands y into `target` (both m values; they may
  /// not be the same storage); no allocation. Throws std::invalid_argument on wrong sizes.
  void targets(std::span<const double> y, std::span<double> target) const;

 private:
  std::vector<std::size_t> perm_;
  double threshold_;
};

}  // namespace playful::control
