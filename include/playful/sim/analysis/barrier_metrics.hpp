// barrier_metrics.hpp: what a body does in an arena of barrier rings (the dog's): when it
// crossed each barrier, the time in each ring, its feet on the barriers.
#pragma once

#include <optional>
#include <vector>

#include "playful/physics/arena.hpp"
#include "playful/sim/analysis/metrics.hpp"

namespace playful::sim {

/// For an arena with barriers: barrier_crossed_s (the first simulated second each of its N
/// barriers was crossed, null if never), final_ring, max_ring, time_in_ring_s (the time spent
/// in each of its N + 1 rings), linger_s (N - 1 entries: from barrier i - 1's crossing to barrier
/// i's, null unless both happened) and foot_on_barrier_fraction (per ring, the fraction of its
/// time with one of the robot's feet() touching a barrier or a wall; null for a ring never
/// entered and for a body without feet).
class BarrierMetrics : public Metric {
 public:
  /// watches the main body in `arena`; sized once for its barriers and rings
  explicit BarrierMetrics(const physics::Arena& arena);
  void observe(const Experiment& experiment) override;
  void report(MetricsSink& sink) const override;
  /// when barrier i (0 .. N - 1) was first crossed; throws std::out_of_range for another i
  std::optional<double> crossed(int i) const { return crossed_.at(static_cast<std::size_t>(i)); }

 private:
  const physics::Arena& arena_;
  std::vector<std::optional<double>> crossed_;  // per barrier
  int final_ring_ = 0, max_ring_ = 0;
  std::vector<double> ring_time_;        // per ring, s
  std::vector<double> ring_touch_time_;  // per ring, s with a foot on a wall or barrier
  bool has_feet_ = false;
  double last_time_ = 0;
};

}  // namespace playful::sim
