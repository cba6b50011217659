// legged.hpp: what a four- or six-legged body is measured by (the dog, the hippodog, the
// hexapod): its jumps, rears and hops (LeggedMetrics), its gait read from the feet's touch-downs
// (read_gait), and the legged mode rules built on both (LeggedModes, chosen by the bodies'
// set-ups; docs/modes.md).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "playful/params.hpp"
#include "playful/sim/analysis/metrics.hpp"
#include "playful/sim/analysis/modes.hpp"

namespace playful::sim {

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

/// The legged rules' thresholds (bound under "modes.", the events under "modes.legged.").
struct LeggedModesConfig {
  double fall_up_z = 0.3;        ///< fallen: the trunk's up axis z below this ...
  double state_fraction = 0.5;   ///< ... for at least this fraction of the window, -
  double rear_s = 1.0;           ///< rear: at least this long of the window in a rear, s
  double phase_tolerance = 0.1;  ///< a gait: each foot's phase within this of the pattern's, cycle
  double max_stride = 2.0;       ///< a gait's stride is at most this long, s
  double walk_duty = 0.5;        ///< walk: each foot down more than this fraction, -
  double min_swing = 0.04;       ///< a foot lifts only after this long off the ground, s
  double phase_lock = 0.8;       ///< a steady gait: the phases' lock (Gait::lock) at least, -
  LeggedConfig legged;           ///< the jump, rear and hop events (bound as "modes.legged.*")
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "modes") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "modes");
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
Gait read_gait(const Footfalls& feet, const LeggedModesConfig& config);

/// The legged rules: fallen, hop, rear, jump (from LeggedMetrics' events), rest, the gaits (four
/// feet: pronk, bound, trot, pace, walk; six feet: tripod, tetrapod, wave), stand, irregular.
/// The body's feet() are read in the order of Footfalls.
class LeggedModes final : public ModeRulesKind {
 public:
  LeggedModesConfig config;  ///< the thresholds
  std::string_view name() const override { return "legged"; }
  void bind(ParamTable& table, const std::string& prefix) override { config.bind(table, prefix); }
  std::unique_ptr<ModeRules> make(const Experiment& experiment, const ModesConfig& modes,
                                  const WindowShape& window) const override;
  /// the labels for a body of `feet` feet (the six-legged gaits in place of the four-legged)
  static std::span<const char* const> labels(std::size_t feet);
};

}  // namespace playful::sim
