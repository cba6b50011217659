#include "playful/sim/analysis/barrier_metrics.hpp"

#include <cstdint>

#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

BarrierMetrics::BarrierMetrics(const physics::Arena& arena)
    : arena_(arena),
      crossed_(static_cast<std::size_t>(arena.barrier_count())),
      ring_time_(static_cast<std::size_t>(arena.barrier_count()) + 1, 0.0),
      ring_touch_time_(ring_time_.size(), 0.0) {}

void BarrierMetrics::observe(const Experiment& e) {
  const auto p = e.robot().main_body().position();
  for (std::size_t i = 0; i < crossed_.size(); ++i)
    if (!crossed_[i] && arena_.crossed(static_cast<int>(i), p)) crossed_[i] = e.time();
  final_ring_ = arena_.ring(p);
  max_ring_ = std::max(max_ring_, final_ring_);
  const double dt = e.time() - last_time_;
  const auto ring = static_cast<std::size_t>(final_ring_);
  ring_time_[ring] += dt;
  // a foot on a barrier (or a wall) in the last physics step
  has_feet_ = !e.robot().feet().empty();
  for (const physics::Body* foot : e.robot().feet())
    if (foot->touching() & physics::category::obstacle) {
      ring_touch_time_[ring] += dt;
      break;
    }
  last_time_ = e.time();
}

void BarrierMetrics::report(MetricsSink& sink) const {
  sink.numbers("barrier_crossed_s", crossed_);
  sink.number("final_ring", final_ring_);
  sink.number("max_ring", max_ring_);
  const std::vector<std::optional<double>> rings(ring_time_.begin(), ring_time_.end());
  sink.numbers("time_in_ring_s", rings);
  // how long it lingered in each ring between two crossings: from barrier i - 1's to barrier i's
  std::vector<std::optional<double>> linger;
  for (std::size_t i = 1; i < crossed_.size(); ++i)
    linger.push_back(crossed_[i] && crossed_[i - 1]
                         ? std::optional<double>(*crossed_[i] - *crossed_[i - 1])
                         : std::nullopt);
  sink.numbers("linger_s", linger);
  // per ring, the fraction of its time with a foot on a barrier (none for a body without feet)
  std::vector<std::optional<double>> touch;
  for (std::size_t r = 0; r < ring_time_.size(); ++r)
    touch.push_back(!has_feet_ || ring_time_[r] <= 0
                        ? std::nullopt
                        : std::optional<double>(ring_touch_time_[r] / ring_time_[r]));
  sink.numbers("foot_on_barrier_fraction", touch);
}

}  // namespace playful::sim
