// modes.hpp: the behaviour a body shows, labelled window by window of simulated time from its
// state (docs/modes.md). Every program with a world runs a ModesObserver: it writes modes.csv
// (a row per window: its start, its label and the features behind it) and metrics.modes in
// summary.json (the fraction of the run under each label, mean dwell times, switches, the rules'
// event counts). The labels come from the mode rules that the body's set-up chooses (legged.hpp
// for legs, robots/<name>/modes.hpp for the others); a body without any gets rest or irregular.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "playful/math.hpp"
#include "playful/params.hpp"
#include "playful/sim/analysis/metrics.hpp"

namespace playful::sim {

/// The observer's settings and the thresholds every body's rules share (docs/modes.md gives the
/// reason for each default); the rules' own thresholds are bound beside them under "modes.".
struct ModesConfig {
  bool enabled = true;            ///< false: no modes.csv and no metrics.modes
  double window = 5.0;            ///< each window of this much simulated time gets one label, s
  double sample_interval = 0.05;  ///< the sensors and the body are sampled this often, s
  double pi_window = 30.0;      ///< predictive information is estimated over the last this long, s
  double rest_activity = 0.02;  ///< rest: the sensors' RMS deviation over the window below this
  double rest_speed = 0.02;     ///< ... and the main body's mean ground speed below this, m/s
  double rest_turn = 0.1;       ///< ... and its mean angular speed below this, rad/s
  double move_speed = 0.05;     ///< moving: the main body's mean ground speed at least this, m/s
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "modes") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "modes");
};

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

/// What the rules see of one window when they label it.
struct WindowView {
  const GenericFeatures& generic;  ///< the generic features
  std::span<const double> phase;   ///< per channel at the dominant frequency, rad
  double speed;                    ///< mean ground speed of the main body, m/s
  double turn;                     ///< mean |angular velocity| of the main body, rad/s
  double displacement;             ///< start to end, in the ground plane, m
  double seconds;                  ///< the window's length, s
  bool rest;                       ///< the sensors and the main body hardly moved
  /// the net progress over the window, m/s: sway or wobble on the way does not count
  double travel() const { return displacement / std::max(seconds, 1e-12); }
};

/// The size of a window, for rules that size their buffers once.
struct WindowShape {
  std::size_t steps = 0;    ///< control steps in a window
  std::size_t samples = 0;  ///< samples in a window
  double seconds = 0;       ///< its length, s
};

/// The most features the rules add to a row of modes.csv.
inline constexpr std::size_t kMaxModeFeatures = 12;

/// A body's mode rules for one run: events every control step, state every sample, a label
/// every window. Made by a ModeRulesKind; must not allocate after construction.
class ModeRules {
 public:
  virtual ~ModeRules() = default;
  /// the labels in the order they are tried, "irregular" (none fits) last
  virtual std::span<const char* const> labels() const = 0;
  /// the rules' own columns in modes.csv (at most kMaxModeFeatures)
  virtual std::span<const char* const> feature_names() const = 0;
  /// every control step (dt: since the last)
  virtual void step(const Experiment& experiment, double dt) {
    (void)experiment;
    (void)dt;
  }
  /// every sample (dt: since the last sample)
  virtual void sample(const Experiment& experiment, double dt) {
    (void)experiment;
    (void)dt;
  }
  /// the window's label (one of labels()), its features written to `features`; then the
  /// window's own state is cleared
  virtual const char* label(const WindowView& window, std::span<double> features) = 0;
  /// the rules' counts, under metrics.modes
  virtual void report(MetricsSink& sink) const { (void)sink; }
};

/// A kind of mode rules, as a body's set-up chooses it: its thresholds (bound beside the
/// observer's under "modes.") and how it makes the rules for one experiment.
class ModeRulesKind {
 public:
  virtual ~ModeRulesKind() = default;
  /// a short name: "generic", "legged", "snake", ...
  virtual std::string_view name() const = 0;
  /// declares its thresholds under "<prefix>.<member>" (none by default)
  virtual void bind(ParamTable& table, const std::string& prefix) {
    (void)table;
    (void)prefix;
  }
  /// the rules for `experiment`'s body with the observer's `config`; throws InputError on a bad
  /// threshold
  virtual std::unique_ptr<ModeRules> make(const Experiment& experiment, const ModesConfig& config,
                                          const WindowShape& window) const = 0;
};

/// The rules of a body without its own: rest, or irregular.
class GenericModes final : public ModeRulesKind {
 public:
  std::string_view name() const override { return "generic"; }
  std::unique_ptr<ModeRules> make(const Experiment& experiment, const ModesConfig& config,
                                  const WindowShape& window) const override;
};

/// The median of a buffer's first k values (reordered in place); 0 for none.
double median_of(std::vector<double>& values, std::size_t k);

/// A speed in the ground plane: |(v_x, v_y)|.
inline double ground_speed(const Vec3& v) { return std::hypot(v[0], v[1]); }

/// Labels windows of a run (see the file comment). On by default in every program.
class ModesObserver : public Metric {
 public:
  /// sized once for the experiment's robot, control period and `simtime_s`, with the rules of
  /// `rules` (not kept)
  ModesObserver(const Experiment& experiment, const ModesConfig& config, double simtime_s,
                const ModeRulesKind& rules = GenericModes{});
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
  /// the labels the rules can give, in the order they are tried
  std::span<const char* const> mode_labels() const;
  /// the name of the rules' kind
  const std::string& rules() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace playful::sim
