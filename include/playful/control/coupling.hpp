// coupling.hpp: cross-motor coupling, a soft symmetry constraint (docs/guided.md). Each motor i
// is given as a teaching target the last command of its source motor perm(i) (or its opposite),
// when that command is strong enough; a shift perm(i) = (i + k) mod m asks for a travelling wave
// along a chain of motors, another permutation for a gait's pairing of legs. Knows nothing of
// physics.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace playful::control {

/// The motor targets of a cross-motor coupling: target_i = sign y_perm(i) when |y_perm(i)| is at
/// least the threshold, else y_i (no pull), each clipped to [-0.95, 0.95]. A sign of -1 asks each
/// motor for the opposite of its source, which a uniform pose (every motor alike) cannot meet.
class MotorCoupling {
 public:
  /// motor i copies `sign` times motor perm[i]'s command of `delay` steps before (any map of
  /// 0 .. m-1 into itself; delay >= 1; sign +1 or -1); throws std::invalid_argument on an entry
  /// past m-1, no motors, a negative threshold, a delay under 1 or another sign
  MotorCoupling(std::vector<std::size_t> perm, double threshold, int delay = 1, double sign = 1);
  /// the shift coupling of m motors: perm(i) = (i + shift) mod m (shift may be negative)
  static MotorCoupling shift(std::size_t m, long shift, double threshold, int delay = 1,
                             double sign = 1);
  /// the source motor of each motor
  const std::vector<std::size_t>& permutation() const { return perm_; }
  /// the threshold under which a source's command pulls nothing
  double threshold() const { return threshold_; }
  /// how many steps back the source's command is taken from
  int delay() const { return delay_; }
  /// +1: a motor copies its source; -1: it is pulled to the opposite
  double sign() const { return sign_; }
  /// writes the targets for the last motor commands y into `target` (both m values; they may
  /// not be the same storage), the sources' commands taken from y itself (as for delay 1);
  /// no allocation. Throws std::invalid_argument on wrong sizes.
  void targets(std::span<const double> y, std::span<double> target) const;
  /// remembers the last motor commands y (m values) and writes the targets into `target`: the
  /// sources' commands of `delay` steps before (while fewer are remembered, the oldest); no
  /// allocation. Throws std::invalid_argument on wrong sizes.
  void push(std::span<const double> y, std::span<double> target);
  /// the remembered commands, oldest first (delay x m values; fewer before delay pushes), for
  /// checkpoints
  std::vector<double> history() const;
  /// continues from history(); throws std::invalid_argument on a length that is not a multiple
  /// of m up to delay x m
  void restore_history(std::span<const double> values);

 private:
  std::vector<std::size_t> perm_;
  double threshold_;
  int delay_;
  double sign_;
  std::vector<double> ring_;  // delay rows of m commands; row (next_ + k) % delay is k-th oldest
  std::size_t next_ = 0;      // the row the next push writes
  std::size_t filled_ = 0;    // rows written so far, at most delay
  void fill(std::span<const double> sources, std::span<const double> y,
            std::span<double> target) const;
};

}  // namespace playful::control
