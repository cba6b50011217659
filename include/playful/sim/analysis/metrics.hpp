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
/// last last_window seconds; null when the controller has none), path_length_m (path length of the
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

}  // namespace playful::sim
