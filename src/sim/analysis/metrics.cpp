#include "playful/sim/analysis/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "playful/errors.hpp"

namespace playful::sim {

void MetricsConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void MetricsConfig::bind(ParamTable& t, const std::string& p) {
  t.real(p + ".rest_window", rest_window, {0.1, 600}, "s",
         "window of the activity measure (sensor RMS about the window mean)");
  t.real(p + ".rest_threshold", rest_threshold, Range::positive(10), "-",
         "left_rest_s is the first time the activity exceeds this");
  t.real(p + ".rest_settle", rest_settle, {0, 600}, "s",
         "the activity is measured from this long after the hold ends");
  t.real(p + ".last_window", last_window, {1, 1e6}, "s",
         "the 'last minute' averages cover this much simulated time");
}

StandardMetrics::StandardMetrics(const Experiment& e, const MetricsConfig& config)
    : cfg_(config), n_(e.robot().sensor_count()) {
  cfg_.validate();
  const double dt = e.control_period();
  window_ = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(cfg_.rest_window / dt)));
  history_.assign(window_ * n_, 0.0);
  sum_.assign(n_, 0.0);
  sum_sq_.assign(n_, 0.0);
  // find the learning inspectables by name
  const auto& names = e.inspectable_names();
  has_inspectables_ = !names.empty();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "E") index_e_ = static_cast<int>(i);
    if (names[i] == "xi_norm") index_xi_ = static_cast<int>(i);
  }
  last_n_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(cfg_.last_window / dt)));
  last_e_.assign(last_n_, 0.0);
  last_xi_.assign(last_n_, 0.0);
}

void StandardMetrics::observe(const Experiment& e) {
  // activity once the body has settled after the hold (a held body sags onto its legs when let go)
  if (e.time() + 1e-9 >= e.config().hold_time + cfg_.rest_settle) observe_activity(e);
  observe_learning(e);
  observe_path(e);
}

void StandardMetrics::observe_activity(const Experiment& e) {
  const auto x = e.sensors();
  // sliding-window variance of each sensor, kept as running sums over a ring buffer
  double* slot = history_.data() + head_ * n_;
  if (filled_ == window_) {
    for (std::size_t i = 0; i < n_; ++i) {
      sum_[i] -= slot[i];
      sum_sq_[i] -= slot[i] * slot[i];
    }
  } else {
    ++filled_;
  }
  for (std::size_t i = 0; i < n_; ++i) {
    slot[i] = x[i];
    sum_[i] += x[i];
    sum_sq_[i] += x[i] * x[i];
  }
  head_ = (head_ + 1) % window_;
  double var = 0;
  for (std::size_t i = 0; i < n_; ++i) {
    const double mean = sum_[i] / static_cast<double>(filled_);
    var += std::max(0.0, sum_sq_[i] / static_cast<double>(filled_) - mean * mean);
  }
  activity_ = std::sqrt(var / static_cast<double>(n_));
  activity_sum_ += activity_;
  ++activity_steps_;
  if (!left_rest_ && filled_ == window_ && activity_ > cfg_.rest_threshold) left_rest_ = e.time();
}

void StandardMetrics::observe_learning(const Experiment& e) {
  // learning measures over the last window, read one by one (the others may be costly)
  if (has_inspectables_) {
    last_e_[last_head_] = index_e_ >= 0 ? e.inspectable(static_cast<std::size_t>(index_e_)) : 0.0;
    last_xi_[last_head_] =
        index_xi_ >= 0 ? e.inspectable(static_cast<std::size_t>(index_xi_)) : 0.0;
    last_head_ = (last_head_ + 1) % last_n_;
    last_filled_ = std::min(last_filled_ + 1, last_n_);
  }
}

void StandardMetrics::observe_path(const Experiment& e) {
  // path of the main body in the ground plane
  const auto p = e.robot().main_body().position();
  if (!started_) {
    start_x_ = prev_x_ = p[0];
    start_y_ = prev_y_ = p[1];
    start_time_ = e.time();
    started_ = true;
  }
  distance_ += std::hypot(p[0] - prev_x_, p[1] - prev_y_);
  prev_x_ = p[0];
  prev_y_ = p[1];
  time_ = e.time();
}

void StandardMetrics::report(MetricsSink& sink) const {
  const auto mean_of = [this](const std::vector<double>& v, int index) -> std::optional<double> {
    if (index < 0 || last_filled_ == 0) return std::nullopt;
    double s = 0;
    for (std::size_t i = 0; i < last_filled_; ++i) s += v[i];
    return s / static_cast<double>(last_filled_);
  };
  sink.number("left_rest_s", left_rest_);
  sink.number("mean_activity",
              activity_steps_
                  ? std::optional<double>(activity_sum_ / static_cast<double>(activity_steps_))
                  : std::nullopt);
  sink.number("mean_tle_last_min", mean_of(last_e_, index_e_));
  sink.number("mean_model_error_last_min", mean_of(last_xi_, index_xi_));
  sink.number("path_length_m", distance_);
  sink.number("net_displacement_m", std::hypot(prev_x_ - start_x_, prev_y_ - start_y_));
  const double span = time_ - start_time_;
  sink.number("mean_speed_mps", span > 0 ? std::optional<double>(distance_ / span) : std::nullopt);
}

FallMetrics::FallMetrics(double fall_up_z, double stand_up_z, bool recovery_median)
    : fall_(fall_up_z), stand_(stand_up_z), recovery_median_(recovery_median) {
  // room for far more falls than an hour has, so that a recovery does not allocate
  if (recovery_median_) recovery_times_.reserve(4096);
}

void FallMetrics::observe(const Experiment& e) {
  // hysteresis between the fall and the stand thresholds on the up axis
  const double up = up_axis(e.robot().main_body().pose().rotation)[2];
  const double dt = e.time() - last_time_;
  last_time_ = e.time();
  total_time_ += dt;
  if (fallen_) {
    fallen_time_ += dt;
    longest_ = std::max(longest_, e.time() - fall_start_);
  }
  if (!fallen_ && up < fall_) {
    fallen_ = true;
    fall_start_ = e.time();
    ++falls_;
  } else if (fallen_ && up > stand_) {
    fallen_ = false;
    ++recoveries_;
    if (recovery_median_) recovery_times_.push_back(e.time() - fall_start_);
  }
  // the activity while it stands (or has not yet fallen far enough to count)
  if (!fallen_ && standard_ && standard_->activity_measured()) {
    standing_sum_ += standard_->activity();
    ++standing_steps_;
  }
}

void FallMetrics::report(MetricsSink& sink) const {
  sink.number("falls", falls_);
  sink.number("recoveries", recoveries_);
  sink.number("fallen_fraction",
              total_time_ > 0 ? std::optional<double>(fallen_time_ / total_time_) : std::nullopt);
  sink.number("longest_fall_s", longest_);
  if (standard_)
    sink.number("mean_activity_standing",
                standing_steps_
                    ? std::optional<double>(standing_sum_ / static_cast<double>(standing_steps_))
                    : std::nullopt);
  if (!recovery_median_) return;
  // the median of the ended falls' durations
  std::optional<double> median;
  if (!recovery_times_.empty()) {
    std::vector<double> sorted = recovery_times_;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    median = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
  }
  sink.number("median_recovery_s", median);
}

}  // namespace playful::sim
