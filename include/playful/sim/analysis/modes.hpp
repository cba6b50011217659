// modes.hpp: the behaviour a body shows, labelled window by window of simulated time from its
// state (docs/modes.md). Every program with a world runs a ModesObserver: it writes modes.csv
// (a row per window: its start, its label and the features behind it) and metrics.modes in
// summary.json (the fraction of the run under each label, mean dwell times, switches, the
// family's event counts).
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playful/params.hpp"
#include "playful/physics/robot.hpp"
#include "playful/sim/analysis/metrics.hpp"

namespace playful::sim {

/// The thresholds of the labels (docs/modes.md gives the reason for each default).
struct ModesConfig {
  bool enabled = true;            ///< false: no modes.csv and no metrics.modes
  double window = 5.0;            ///< each window of this much simulated time gets one label, s
  double sample_interval = 0.05;  ///< the sensors and the body are sampled this often, s
  double pi_window = 30.0;  ///< predictive information is estimated over the last this long, s

  // every family
  double rest_activity = 0.02;  ///< rest: the sensors' RMS deviation over the window below this
  double rest_speed = 0.02;     ///< ... and the main body's mean ground speed below this, m/s
  double rest_turn = 0.1;       ///< ... and its mean angular speed below this, rad/s
  double move_speed = 0.05;     ///< moving: the main body's mean ground speed at least this, m/s

  // legged
  double fall_up_z = 0.3;        ///< fallen: the trunk's up axis z below this ...
  double state_fraction = 0.5;   ///< ... for at least this fraction of the window, -
  double rear_s = 1.0;           ///< rear: at least this long of the window in a rear, s
  double phase_tolerance = 0.1;  ///< a gait: each foot's phase within this of the pattern's, cycle
  double max_stride = 2.0;       ///< a gait's stride is at most this long, s
  double walk_duty = 0.5;        ///< walk: each foot down more than this fraction, -
  double min_swing = 0.04;       ///< a foot lifts only after this long off the ground, s
  double phase_lock = 0.8;       ///< a steady gait: the phases' lock (Gait::lock) at least, -
  LeggedConfig legged;           ///< the jump, rear and hop events (bound as "modes.legged.*")

  // snakes
  double coil_ratio = 0.3;      ///< coiled: head-to-tail distance below this x the chain length, -
  double hurl_factor = 3.0;     ///< hurl: the centre's speed above this x the last window's median
  double hurl_speed = 0.3;      ///< ... and above this, m/s
  double snake_air = 0.05;      ///< jump: every segment off the ground at least this long, s
  double wave_sync = 0.7;       ///< wave: this fraction of the joints share the top frequency, -
  double wave_amplitude = 0.1;  ///< ... with at least this sensor amplitude, -

  // sphere
  double purity = 0.9;         ///< rolling about a body axis: its share of |omega| above this, -
  double roll_fraction = 0.8;  ///< ... in at least this fraction of the window's samples, -
  double spin_index = 0.7;     ///< pirouette: |omega_z| / |omega| above this ...
  double spin_rate = 0.5;      ///< ... and |omega| at least this, rad/s (also the wheeled spin)
  double curve_kappa = 0.5;    ///< curve: the path's median curvature at least this, 1/m

  // wheeled
  double spin_kappa = 5.0;     ///< spin: turning at least this tightly, even if moving, 1/m
  double wall_fraction = 0.2;  ///< wall: a part touching a wall this fraction of the window, -

  // stamper
  double drift_m = 0.02;  ///< drift: the block moved this far over the ground in the window, m
  RockingConfig rocking;  ///< the rock and stamp events (bound as "modes.rocking.*")

  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "modes") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "modes");
};

/// The labels of a body family, in the order they are tried (irregular last: no other fits); a
/// legged body with six feet has the six-legged gaits in place of the four-legged ones.
std::span<const char* const> mode_labels(physics::BodyFamily family, std::size_t feet = 4);

/// The robot-independent features of one window of sensor samples.
struct GenericFeatures {
  double activity = 0;       ///< RMS over channels of each channel's deviation from its mean
  double dominant_hz = 0;    ///< the frequency with the most power summed over channels, Hz
  double dominant_amp = 0;   ///< RMS over channels of the sinusoid amplitude at that frequency
  double sync = 0;           ///< fraction of channels whose own peak is at that frequency, -
  double participation = 0;  ///< (sum l)^2 / sum l^2 of the covariance eigenvalues l, channels
  double pi_nats = 0;        ///< Gaussian predictive information of one sample ahead, nats
  int unstable = -1;         ///< eigenvalues of the controller's L with |l| > 1; -1: none known
};

/// Computes GenericFeatures of a window (features other than pi_nats and unstable) and of a
/// longer span (pi_nats); sized once for n channels and the largest sample counts.
class FeatureWorkspace {
 public:
  /// for n channels, windows of up to `window` samples and PI spans of up to `pi_span` samples
  FeatureWorkspace(std::size_t n, std::size_t window, std::size_t pi_span);
  ~FeatureWorkspace();
  FeatureWorkspace(const FeatureWorkspace&) = delete;
  FeatureWorkspace& operator=(const FeatureWorkspace&) = delete;
  /// the features of `samples` (k x n, row-major, oldest first; k <= window) taken every `dt`
  /// seconds; `phase` receives each channel's phase at the dominant frequency (n entries), rad
  GenericFeatures window(std::span<const double> samples, std::size_t k, double dt,
                         std::span<double> phase);
  /// the predictive information of x_{t+1} about x_t over `samples` (k x n, k <= pi_span):
  /// 0.5 (log det Cov x - log det Cov(x_{t+1} | x_t)), with a ridge of 1e-6 on both, nats
  double predictive_information(std::span<const double> samples, std::size_t k);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Touch-down times of four or six feet and their duty factors over a window; what the gait is
/// read from. Four feet: front left, front right, hind left, hind right; six: front left, front
/// right, middle left, middle right, hind left, hind right.
struct Footfalls {
  std::size_t feet = 4;                           ///< 4 or 6
  std::array<std::vector<double>, 6> touchdowns;  ///< per foot, in time order, s
  std::array<double, 6> duty{};                   ///< per foot, fraction of the window down
  double flight = 0;                              ///< fraction of the window with no foot down
};

/// The result of reading a gait from footfalls.
struct Gait {
  std::optional<double> stride_s;  ///< the front left foot's median touch-down interval
  /// each other foot's phase in its order (front right, then the rest), cycles after front left
  std::array<double, 5> phase{};
  /// how steady the phases are: the mean, over the other feet, of the mean resultant length of
  /// each foot's touch-down phases (1: every touch-down at the same phase, near 0: scattered)
  double lock = 0;
  /// four feet: "walk", "trot", "pace", "bound", "pronk"; six: "tripod", "tetrapod", "wave";
  /// or null
  const char* label = nullptr;
};

/// Reads the gait: the stride from the front left foot's touch-downs (at least three, the
/// median interval at most max_stride), each other foot's circular mean phase after the front
/// left's, then the first pattern they all fit within phase_tolerance. Four feet (front right,
/// hind left, hind right): pronk (0, 0, 0) with a flight phase, bound (0, .5, .5), trot
/// (.5, .5, 0), pace (.5, 0, .5), walk (the three quarter phases in any order, each foot down
/// more than walk_duty). Six feet: tripod (front and hind of one side with the middle of the
/// other, the two tripods half a cycle apart), tetrapod (three pairs, one leg of each side, a
/// third of a cycle apart), wave (every foot at its own sixth of the cycle).
Gait read_gait(const Footfalls& feet, const ModesConfig& config);

/// Labels windows of a run (see the file comment). On by default in every program.
class ModesObserver : public Metric {
 public:
  /// sized once for the experiment's robot, control period and `simtime_s`
  ModesObserver(const Experiment& experiment, const ModesConfig& config, double simtime_s);
  ~ModesObserver() override;
  ModesObserver(const ModesObserver&) = delete;
  ModesObserver& operator=(const ModesObserver&) = delete;
  void observe(const Experiment& experiment) override;
  /// writes metrics.modes ("modes." before every name)
  void report(MetricsSink& sink) const override;
  /// writes modes.csv into `folder` (the windows completed so far)
  void write_csv(const std::filesystem::path& folder) const;
  /// the labels of the windows completed so far, in time order
  std::vector<std::string> labels() const;
  /// the label of the completed window that holds simulated time `time_s`, or "" if none does
  std::string label_at(double time_s) const;
  /// the label of the last window completed, or null before the first (allocates nothing: for
  /// the brain panel's every frame)
  const char* last_label() const;
  /// the family the body was labelled as
  physics::BodyFamily family() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace playful::sim
