// metrics.hpp: what happened in a run, measured while it runs and written into summary.json
// under "metrics".
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playful/params.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

class StandardMetrics;

/// A metric: observes every control step and reports at the end.
class Metric : public StepObserver {
 public:
  /// writes its values
  virtual void report(MetricsSink& sink) const = 0;
  /// shown the run's standard metrics before the first step, for a metric that reads their
  /// current values as it observes (they observe before it); the default ignores them
  virtual void attach(const StandardMetrics& standard) { (void)standard; }
};

/// Parameters of the standard metrics.
struct MetricsConfig {
  double rest_window = 2.0;     ///< window of the activity measure, s
  double rest_threshold = 0.1;  ///< the robot has left rest when the activity first exceeds this, -
  double rest_settle = 3.0;     ///< the activity is measured from this long after the hold ends, s
  double last_window = 60.0;    ///< "last minute" averages over this much simulated time, s
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "metrics") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "metrics");
};

/// Activity and learning: left_rest_s (the first time the activity, the RMS over the sensors of
/// each sensor's deviation from its mean over the last rest_window seconds, exceeded
/// rest_threshold; measured from rest_settle seconds after the hold ends, when a body let go has
/// settled on its legs), mean_activity (over the same span), mean_tle_last_min and
/// mean_model_error_last_min (averages of the controller's inspectables "E" and "xi_norm" over the
/// last last_window seconds; null when the controller has none), distance_m (path length of the
/// main body in the ground plane, sampled every control step), net_displacement_m and
/// mean_speed_mps.
class StandardMetrics : public Metric {
 public:
  /// sized for the experiment's robot and control period
  StandardMetrics(const Experiment& experiment, const MetricsConfig& config = {});
  void observe(const Experiment& experiment) override;
  void report(MetricsSink& sink) const override;
  /// the current activity (see the class comment)
  double activity() const { return activity_; }
  /// true once the activity is measured (from rest_settle after the hold on, every step)
  bool activity_measured() const { return activity_steps_ > 0; }
  /// the time the robot left rest, if it has
  std::optional<double> left_rest() const { return left_rest_; }

 private:
  void observe_activity(const Experiment& e);
  void observe_learning(const Experiment& e);
  void observe_path(const Experiment& e);

  MetricsConfig cfg_;
  std::size_t n_, window_;
  std::vector<double> history_;  // window_ x n ring buffer of sensor vectors
  std::vector<double> sum_, sum_sq_;
  std::size_t filled_ = 0, head_ = 0;
  double activity_ = 0, activity_sum_ = 0;
  std::optional<double> left_rest_;
  bool has_inspectables_ = false;
  int index_e_ = -1, index_xi_ = -1;
  std::size_t last_n_;
  std::vector<double> last_e_, last_xi_;  // ring buffers over the last window
  std::size_t last_filled_ = 0, last_head_ = 0;
  double distance_ = 0;
  double start_x_ = 0, start_y_ = 0, prev_x_ = 0, prev_y_ = 0;
  double start_time_ = 0, time_ = 0;
  bool started_ = false;
  std::size_t activity_steps_ = 0;
};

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

/// For a chain whose first part is its head (the snakes, parts() from head to tail): how the
/// head keeps moving. The head's path in the ground plane is summed over consecutive windows of
/// `window` seconds from the start: head_distance_m (the whole path), head_window_median_m (the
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

/// For bodies that can fall over: falls (times the main body's up axis dropped below fall_up_z
/// after being above stand_up_z), recoveries, the fraction of time spent fallen and the longest
/// single fall in seconds (a brief rear onto the hind legs counts as a fall of a second or two).
/// With `recovery_median`, also median_recovery_s: the median duration of the falls that ended
/// (null if none did; a fall still going on at the end is not counted). Attached to the standard
/// metrics, also mean_activity_standing: the standard activity averaged over the measured steps
/// it was not fallen (null if none), which leaves out the legs that wave in the air while it
/// lies fallen.
class FallMetrics : public Metric {
 public:
  /// thresholds on the z-component of the main body's up axis; recovery_median adds
  /// median_recovery_s to the report
  explicit FallMetrics(double fall_up_z = 0.3, double stand_up_z = 0.7,
                       bool recovery_median = false);
  void observe(const Experiment& experiment) override;
  void report(MetricsSink& sink) const override;
  /// reads the activity of `standard` while the body is not fallen
  void attach(const StandardMetrics& standard) override { standard_ = &standard; }

 private:
  double fall_, stand_;
  bool recovery_median_;
  bool fallen_ = false;
  int falls_ = 0, recoveries_ = 0;
  double fallen_time_ = 0, total_time_ = 0, last_time_ = 0;
  double fall_start_ = 0, longest_ = 0;
  std::vector<double> recovery_times_;  // durations of the ended falls, s
  const StandardMetrics* standard_ = nullptr;
  double standing_sum_ = 0;
  std::size_t standing_steps_ = 0;
};

/// Parameters of RockingMetrics.
struct RockingConfig {
  /// a rock is the main body's roll swinging from beyond -rock_angle to beyond +rock_angle (or
  /// back), rad
  double rock_angle = 0.05;
  /// a stamp is a foot off the ground at least this long, then down again, s
  double min_air = 0.05;
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "rocking") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "rocking");
};

/// For a body that rocks from foot to foot (the stamper): roll_rms_deg and roll_max_deg (the
/// main body's roll about its own x axis), rocks and rocks_per_min (swings from one side beyond
/// rock_angle to the other), stamps and stamps_per_min (a foot off the ground for at least
/// min_air, then down again), airborne_fraction (no foot on the ground), and first_rock_s and
/// first_stamp_s (null if none). Reads the robot's feet() and their contact flags.
class RockingMetrics : public Metric {
 public:
  /// the thresholds
  explicit RockingMetrics(const RockingConfig& config = {});
  void observe(const Experiment& experiment) override;
  void report(MetricsSink& sink) const override;
  /// rocks so far
  int rocks() const { return rocks_; }
  /// stamps so far
  int stamps() const { return stamps_; }

 private:
  RockingConfig cfg_;
  int side_ = 0;  // the side the roll was last beyond rock_angle on: -1, 0 (not yet), 1
  int rocks_ = 0, stamps_ = 0;
  std::optional<double> first_rock_, first_stamp_;
  std::vector<double> lifted_at_;  // per foot: when it left the ground (NaN: on the ground)
  double roll_sq_ = 0, roll_max_ = 0, airborne_ = 0;
  double start_ = 0, last_time_ = 0;
  bool started_ = false;
};

/// Parameters of LeggedMetrics.
struct LeggedConfig {
  double jump_min_air = 0.1;  ///< a jump: every foot off the ground at least this long, s
  double jump_speed = 0.5;    ///< ... having left it at least this fast upwards (the trunk), m/s
  double rear_min = 0.5;      ///< a rear: both front feet off at least this long, s
  double rear_pitch = 0.52;   ///< ... with the trunk pitched up at least this much, rad
  double hop_period = 1.0;  ///< a hop bout: in a rear, two hind-foot take-offs closer than this, s
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "legged") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "legged");
};

/// For a four- or six-legged body (feet() front left, front right, [middle left, middle right,]
/// hind left, hind right; a foot is down when it touches the ground or an obstacle): jumps (every
/// foot off for jump_min_air after an upward take-off faster than jump_speed), max_jump_m (the
/// trunk's rise above its take-off height), rears and rear_s (both front feet off for rear_min with
/// the trunk pitched up by rear_pitch; the whole bout counts), hop_bouts (rears in which both hind
/// feet left the ground twice within hop_period), and first_jump_s, first_rear_s, first_hop_s (null
/// if none). Null throughout for a body without four or six feet.
class LeggedMetrics : public Metric {
 public:
  /// the thresholds
  explicit LeggedMetrics(const LeggedConfig& config = {});
  void observe(const Experiment& experiment) override;
  void report(MetricsSink& sink) const override;
  /// jumps so far
  int jumps() const { return jumps_; }
  /// hop bouts so far
  int hop_bouts() const { return hops_; }
  /// time spent in rears so far, s
  double rear_time() const { return rear_time_; }

 private:
  LeggedConfig cfg_;
  bool legged_ = false, seen_ = false;
  // flight: every foot off since `takeoff_`, the trunk's height and upward speed then, its peak
  double takeoff_ = 0, takeoff_z_ = 0, takeoff_vz_ = 0, peak_z_ = 0;
  bool flying_ = false;
  // rear: both front feet off since `front_off_`, and the bout it makes
  double front_off_ = 0, rear_start_ = 0, last_hind_takeoff_ = 0;
  bool front_up_ = false, rearing_ = false, hop_in_bout_ = false;
  bool hind_down_ = true;
  int hind_takeoffs_ = 0;
  int jumps_ = 0, rears_ = 0, hops_ = 0;
  double max_jump_ = 0, rear_time_ = 0, last_time_ = 0;
  std::optional<double> first_jump_, first_rear_, first_hop_;
};

}  // namespace playful::sim
