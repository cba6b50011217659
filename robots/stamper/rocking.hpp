// rocking.hpp: what the rocking stamper is measured by: its roll, its rocks from side to side
// and its stamps, a foot off the ground and down again.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "playful/params.hpp"
#include "playful/sim/analysis/metrics.hpp"

namespace playful::sim {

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

}  // namespace playful::sim
