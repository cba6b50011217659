// modes.hpp: the snakes' mode rules (docs/modes.md): a jump (every segment off the ground),
// a hurl of the centre, coiling, rest, a travelling wave along the joints.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "playful/params.hpp"
#include "playful/sim/analysis/modes.hpp"

namespace playful::sim {

/// The snake rules' thresholds (bound under "modes.").
struct SnakeModesConfig {
  double coil_ratio = 0.3;      ///< coiled: head-to-tail distance below this x the chain length, -
  double hurl_factor = 3.0;     ///< hurl: the centre's speed above this x the last window's median
  double hurl_speed = 0.3;      ///< ... and above this, m/s
  double snake_air = 0.05;      ///< jump: every segment off the ground at least this long, s
  double wave_sync = 0.7;       ///< wave: this fraction of the joints share the top frequency, -
  double wave_amplitude = 0.1;  ///< ... with at least this sensor amplitude, -
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "modes") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "modes");
};

/// The snake rules: jump, hurl, coiled, rest, wave, irregular. The body lists its parts() from
/// head to tail; joints whose sensors alternate yaw and pitch are compared with the next of
/// their kind.
class SnakeModes final : public ModeRulesKind {
 public:
  SnakeModesConfig config;  ///< the thresholds
  std::string_view name() const override { return "snake"; }
  void bind(ParamTable& table, const std::string& prefix) override { config.bind(table, prefix); }
  std::unique_ptr<ModeRules> make(const Experiment& experiment, const ModesConfig& modes,
                                  const WindowShape& window) const override;
};

}  // namespace playful::sim
