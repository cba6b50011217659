// head_motion.hpp: whether a snake's head keeps moving (the hurling snake's jams): its path
// over windows of a minute and its bursts of speed.
#pragma once

#include <cstddef>
#include <vector>

#include "playful/sim/analysis/metrics.hpp"

namespace playful::sim {

/// For a chain whose first part is its head (the snakes, parts() from head to tail): how the
/// head keeps moving. The head's path in the ground plane is summed over consecutive windows of
/// `window` seconds from the start: head_path_length_m (the whole path), head_window_median_m (the
/// median path of a full window), head_window_min_ratio (the least path of any `window` seconds,
/// the window sliding in steps of a second, over that median), head_still_windows (full windows
/// whose path is under `still_fraction` of the median), head_jammed_windows (full windows whose
/// path is under `jam_distance`, whatever the median: a head that jams for most of the run has a
/// median at the jammed level) and head_window_paths_m (every full window's path). Bursts: the
/// head's mean speed over each `burst_span` rising past the larger of `burst_speed` and
/// `burst_factor` x the median span speed of the previous full window; head_bursts counts them all,
/// head_bursts_last those in the last `last_windows` full windows (the last 10 minutes, with the
/// defaults). The ratios are null before two full windows.
class HeadMotionMetrics : public Metric {
 public:
  /// head motion measures; window and burst_span in s, burst_speed in m/s
  struct Config {
    double window = 60.0;          ///< the window of the path sums, s
    double still_fraction = 0.05;  ///< a window is still below this x the median, -
    double jam_distance = 0.35;    ///< a window is jammed below this path (a ball's diameter), m
    double burst_span = 0.5;       ///< a burst's speed is the mean over this long, s
    double burst_speed = 0.3;      ///< a burst is faster than this, m/s
    double burst_factor = 3.0;     ///< ... and this x the previous window's median span speed, -
    int last_windows = 10;         ///< head_bursts_last counts the bursts of this many windows
    /// throws InputError naming the first bad member and its value
    void validate() const;
  };
  /// watches the robot's first part (nothing is reported for a robot without parts); validates
  /// `config` first
  explicit HeadMotionMetrics(const Config& config);
  /// with the default Config
  HeadMotionMetrics() : HeadMotionMetrics(Config{}) {}
  void observe(const Experiment& experiment) override;
  void report(MetricsSink& sink) const override;

 private:
  Config cfg_;
  bool started_ = false;
  double last_x_ = 0, last_y_ = 0, distance_ = 0;
  // spans of burst_span, seconds (for the sliding window), windows
  double span_path_ = 0, span_time_ = 0, last_span_speed_ = 0;
  double second_path_ = 0, second_time_ = 0;
  double window_path_ = 0, window_time_ = 0;
  std::vector<double> seconds_;  // ring buffer of the last window's per-second paths
  std::size_t seconds_filled_ = 0, seconds_head_ = 0;
  double sliding_min_ = -1;  // least sliding window path so far (-1: none yet)
  std::vector<double> span_speeds_, last_span_speeds_;
  std::size_t spans_ = 0, last_spans_ = 0;
  double last_median_speed_ = 0;
  bool has_median_ = false;
  int window_bursts_ = 0, bursts_ = 0;
  std::vector<double> window_paths_;  // one entry per full window
  std::vector<int> window_burst_counts_;
};

}  // namespace playful::sim
