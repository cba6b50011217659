#include "playful/robots/snake/head_motion.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "playful/errors.hpp"
#include "playful/params.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

void HeadMotionMetrics::Config::validate() const {
  auto bad = [](const char* name, double value) {
    throw InputError(std::string("head motion metrics: ") + name + " = " + std::to_string(value) +
                     " is out of range");
  };
  if (!(window >= 1)) bad("window", window);
  if (!(still_fraction >= 0 && still_fraction <= 1)) bad("still_fraction", still_fraction);
  if (!(jam_distance >= 0)) bad("jam_distance", jam_distance);
  if (!(burst_span > 0 && burst_span <= window)) bad("burst_span", burst_span);
  if (!(burst_speed >= 0)) bad("burst_speed", burst_speed);
  if (!(burst_factor >= 1)) bad("burst_factor", burst_factor);
  if (last_windows < 1) bad("last_windows", last_windows);
}

HeadMotionMetrics::HeadMotionMetrics(const Config& config)
    : cfg_((config.validate(), config)),
      seconds_(static_cast<std::size_t>(std::max(1.0, std::round(config.window))), 0.0),
      span_speeds_(static_cast<std::size_t>(std::ceil(config.window / config.burst_span)) + 2),
      last_span_speeds_(span_speeds_.size()) {
  window_paths_.reserve(256);
  window_burst_counts_.reserve(256);
}

void HeadMotionMetrics::observe(const Experiment& e) {
  const auto parts = e.robot().parts();
  if (parts.empty()) return;
  const auto p = parts.front()->position();
  if (!started_) {
    started_ = true;
    last_x_ = p[0];
    last_y_ = p[1];
    return;
  }
  const double d = std::hypot(p[0] - last_x_, p[1] - last_y_);
  const double dt = e.control_period();
  last_x_ = p[0];
  last_y_ = p[1];
  distance_ += d;
  span_path_ += d;
  span_time_ += dt;
  second_path_ += d;
  second_time_ += dt;
  window_path_ += d;
  window_time_ += dt;

  // a burst: a span's mean speed rising past the bar set by the previous window
  if (span_time_ >= cfg_.burst_span - 1e-9) {
    const double v = span_path_ / span_time_;
    const double bar = std::max(cfg_.burst_speed, cfg_.burst_factor * last_median_speed_);
    if (has_median_ && v > bar && last_span_speed_ <= bar) {
      ++bursts_;
      ++window_bursts_;
    }
    last_span_speed_ = v;
    if (spans_ < span_speeds_.size()) span_speeds_[spans_++] = v;
    span_path_ = span_time_ = 0;
  }
  // the sliding window, a second at a time
  if (second_time_ >= 1.0 - 1e-9) {
    seconds_[seconds_head_] = second_path_;
    seconds_head_ = (seconds_head_ + 1) % seconds_.size();
    seconds_filled_ = std::min(seconds_filled_ + 1, seconds_.size());
    if (seconds_filled_ == seconds_.size()) {
      double sum = 0;
      for (double x : seconds_) sum += x;
      sliding_min_ = sliding_min_ < 0 ? sum : std::min(sliding_min_, sum);
    }
    second_path_ = second_time_ = 0;
  }
  // a full window: its path, its bursts, and its median span speed for the next window's bar
  if (window_time_ >= cfg_.window - 1e-9) {
    window_paths_.push_back(window_path_);
    window_burst_counts_.push_back(window_bursts_);
    std::copy(span_speeds_.begin(), span_speeds_.begin() + static_cast<std::ptrdiff_t>(spans_),
              last_span_speeds_.begin());
    last_spans_ = spans_;
    auto mid = last_span_speeds_.begin() + static_cast<std::ptrdiff_t>(last_spans_ / 2);
    std::nth_element(last_span_speeds_.begin(), mid,
                     last_span_speeds_.begin() + static_cast<std::ptrdiff_t>(last_spans_));
    last_median_speed_ = last_spans_ > 0 ? *mid : 0;
    has_median_ = last_spans_ > 0;
    spans_ = 0;
    window_bursts_ = 0;
    window_path_ = window_time_ = 0;
  }
}

void HeadMotionMetrics::report(MetricsSink& sink) const {
  if (!started_) return;
  sink.number("head_path_length_m", distance_);
  std::optional<double> median, ratio;
  int still = 0, jammed = 0;
  for (double w : window_paths_) jammed += w < cfg_.jam_distance;
  if (!window_paths_.empty()) {
    std::vector<double> sorted = window_paths_;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    median = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
    for (double w : window_paths_) still += w < cfg_.still_fraction * *median;
    if (n >= 2 && *median > 0 && sliding_min_ >= 0) ratio = sliding_min_ / *median;
  }
  sink.number("head_window_median_m", median);
  sink.number("head_window_min_ratio", ratio);
  sink.number("head_still_windows", still);
  sink.number("head_jammed_windows", jammed);
  const std::vector<std::optional<double>> paths(window_paths_.begin(), window_paths_.end());
  sink.numbers("head_window_paths_m", paths);
  sink.number("head_bursts", bursts_);
  int last = 0;
  const std::size_t n = window_burst_counts_.size();
  const std::size_t k = std::min(n, static_cast<std::size_t>(cfg_.last_windows));
  for (std::size_t i = n - k; i < n; ++i) last += window_burst_counts_[i];
  sink.number("head_bursts_last", last);
}

}  // namespace playful::sim
