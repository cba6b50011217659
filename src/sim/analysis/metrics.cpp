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
  sink.number("distance_m", distance_);
  sink.number("net_displacement_m", std::hypot(prev_x_ - start_x_, prev_y_ - start_y_));
  const double span = time_ - start_time_;
  sink.number("mean_speed_mps", span > 0 ? std::optional<double>(distance_ / span) : std::nullopt);
}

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
  sink.number("head_distance_m", distance_);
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

void RockingConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void RockingConfig::bind(ParamTable& t, const std::string& p) {
  t.real(p + ".rock_angle", rock_angle, Range::open_closed(0, 1.5), "rad",
         "a rock swings the roll from beyond -this to beyond +this");
  t.real(p + ".min_air", min_air, {0, 60}, "s",
         "a stamp: a foot this long off the ground, then down");
}

RockingMetrics::RockingMetrics(const RockingConfig& config) : cfg_(config) { cfg_.validate(); }

void RockingMetrics::observe(const Experiment& e) {
  const auto feet = e.robot().feet();
  if (!started_) {
    // sized once, at the first step
    started_ = true;
    start_ = last_time_ = e.time() - e.control_period();
    lifted_at_.assign(feet.size(), std::numeric_limits<double>::quiet_NaN());
  }
  const double t = e.time();
  const double dt = t - last_time_;
  last_time_ = t;

  // the roll about the main body's own x axis, and the rocks from side to side
  const double roll = roll_about_x(e.robot().main_body().pose().rotation);
  roll_sq_ += roll * roll * dt;
  roll_max_ = std::max(roll_max_, std::abs(roll));
  const int side = roll > cfg_.rock_angle ? 1 : roll < -cfg_.rock_angle ? -1 : 0;
  if (side != 0 && side != side_) {
    if (side_ != 0) {
      ++rocks_;
      if (!first_rock_) first_rock_ = t;
    }
    side_ = side;
  }

  // the feet: lifted off, put down again after min_air (a stamp); none on the ground
  bool any_down = false;
  for (std::size_t f = 0; f < feet.size(); ++f) {
    const bool down = (feet[f]->touching() & physics::category::ground) != 0;
    any_down = any_down || down;
    if (!down && std::isnan(lifted_at_[f])) lifted_at_[f] = t;
    if (down && !std::isnan(lifted_at_[f])) {
      if (t - lifted_at_[f] >= cfg_.min_air) {
        ++stamps_;
        if (!first_stamp_) first_stamp_ = t;
      }
      lifted_at_[f] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  if (!feet.empty() && !any_down) airborne_ += dt;
}

void RockingMetrics::report(MetricsSink& sink) const {
  const double span = last_time_ - start_;
  const double minutes = span / 60;
  constexpr double kDeg = 180 / 3.14159265358979323846;
  sink.number("roll_rms_deg",
              span > 0 ? std::optional<double>(std::sqrt(roll_sq_ / span) * kDeg) : std::nullopt);
  sink.number("roll_max_deg", roll_max_ * kDeg);
  sink.number("rocks", rocks_);
  sink.number("rocks_per_min",
              minutes > 0 ? std::optional<double>(rocks_ / minutes) : std::nullopt);
  sink.number("stamps", stamps_);
  sink.number("stamps_per_min",
              minutes > 0 ? std::optional<double>(stamps_ / minutes) : std::nullopt);
  sink.number("airborne_fraction",
              span > 0 ? std::optional<double>(airborne_ / span) : std::nullopt);
  sink.number("first_rock_s", first_rock_);
  sink.number("first_stamp_s", first_stamp_);
}

void LeggedConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void LeggedConfig::bind(ParamTable& t, const std::string& p) {
  t.real(p + ".jump_min_air", jump_min_air, Range::open_closed(0, 10), "s",
         "a jump: every foot off the ground at least this long");
  t.real(p + ".jump_speed", jump_speed, {0, 100}, "m/s",
         "a jump: the trunk left the ground at least this fast upwards");
  t.real(p + ".rear_min", rear_min, Range::open_closed(0, 60), "s",
         "a rear: both front feet off at least this long");
  t.real(p + ".rear_pitch", rear_pitch, {0, 1.5}, "rad",
         "a rear: the trunk pitched up at least this much");
  t.real(p + ".hop_period", hop_period, Range::open_closed(0, 10), "s",
         "a hop bout: two hind take-offs in a rear closer than this");
}

LeggedMetrics::LeggedMetrics(const LeggedConfig& config) : cfg_(config) { cfg_.validate(); }

void LeggedMetrics::observe(const Experiment& e) {
  const auto feet = e.robot().feet();
  const double t = e.time();
  if (!seen_) {
    seen_ = true;
    legged_ = feet.size() == 4 || feet.size() == 6;
    last_time_ = t - e.control_period();
  }
  const double dt = t - last_time_;
  last_time_ = t;
  if (!legged_) return;
  constexpr std::uint32_t kSupport = physics::category::ground | physics::category::obstacle;
  // front pair first, hind pair last (four or six feet)
  const std::size_t n = feet.size();
  bool down[6] = {false, false, false, false, false, false};
  bool any_down = false;
  for (std::size_t f = 0; f < n; ++f) {
    down[f] = (feet[f]->touching() & kSupport) != 0;
    any_down = any_down || down[f];
  }
  const physics::Body& trunk = e.robot().main_body();
  const double z = trunk.position()[2];
  const double vz = trunk.linear_velocity()[2];

  // flight: from the first step with every foot off to the first one with a foot down again;
  // the trunk's height and upward speed at that first step are the take-off's
  if (!any_down && !flying_) {
    flying_ = true;
    takeoff_ = t;
    takeoff_z_ = z;
    takeoff_vz_ = vz;
    peak_z_ = z;
  }
  if (flying_) peak_z_ = std::max(peak_z_, z);
  if (any_down) {
    if (flying_ && t - takeoff_ >= cfg_.jump_min_air && takeoff_vz_ >= cfg_.jump_speed) {
      ++jumps_;
      max_jump_ = std::max(max_jump_, peak_z_ - takeoff_z_);
      if (!first_jump_) first_jump_ = takeoff_;
    }
    flying_ = false;
  }

  // rear: both front feet off long enough, the trunk's long axis pitched up
  const double pitch = std::asin(std::clamp(column(trunk.pose().rotation, 0)[2], -1.0, 1.0));
  const bool front_off = !down[0] && !down[1] && std::abs(pitch) >= cfg_.rear_pitch;
  if (front_off && !front_up_) front_off_ = t;
  front_up_ = front_off;
  if (front_off && !rearing_ && t - front_off_ >= cfg_.rear_min) {
    rearing_ = true;
    rear_start_ = front_off_;
    ++rears_;
    rear_time_ += t - front_off_;
    if (!first_rear_) first_rear_ = front_off_;
    hind_takeoffs_ = 0;
    hop_in_bout_ = false;
  } else if (rearing_ && front_off) {
    rear_time_ += dt;
  } else if (!front_off) {
    rearing_ = false;
  }

  // hops: in a rear, both hind feet leave the ground twice within hop_period
  const bool hind_down = down[n - 2] || down[n - 1];
  if (rearing_ && hind_down_ && !hind_down) {
    if (hind_takeoffs_ > 0 && t - last_hind_takeoff_ <= cfg_.hop_period && !hop_in_bout_) {
      hop_in_bout_ = true;
      ++hops_;
      if (!first_hop_) first_hop_ = rear_start_;
    }
    ++hind_takeoffs_;
    last_hind_takeoff_ = t;
  }
  hind_down_ = hind_down;
}

void LeggedMetrics::report(MetricsSink& sink) const {
  const auto count = [this](int n) { return legged_ ? std::optional<double>(n) : std::nullopt; };
  sink.number("jumps", count(jumps_));
  sink.number("max_jump_m", legged_ ? std::optional<double>(max_jump_) : std::nullopt);
  sink.number("rears", count(rears_));
  sink.number("rear_s", legged_ ? std::optional<double>(rear_time_) : std::nullopt);
  sink.number("hop_bouts", count(hops_));
  sink.number("first_jump_s", first_jump_);
  sink.number("first_rear_s", first_rear_);
  sink.number("first_hop_s", first_hop_);
}

}  // namespace playful::sim
