// modes.hpp: the rocking stamper's mode rules (docs/modes.md): rocks from foot to foot, stamps,
// a drift over the ground.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "playful/params.hpp"
#include "playful/robots/stamper/rocking.hpp"
#include "playful/sim/analysis/modes.hpp"

namespace playful::sim {

/// The stamper rules' thresholds (bound under "modes.", the events under "modes.rocking.").
struct StamperModesConfig {
  double drift_m = 0.02;  ///< drift: the block moved this far over the ground in the window, m
  RockingConfig rocking;  ///< the rock and stamp events (bound as "modes.rocking.*")
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "modes") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "modes");
};

/// The stamper rules: rest, rock, stamp, drift, irregular, from RockingMetrics' events. The body
/// names its two feet() left and right.
class StamperModes final : public ModeRulesKind {
 public:
  StamperModesConfig config;  ///< the thresholds
  std::string_view name() const override { return "stamper"; }
  void bind(ParamTable& table, const std::string& prefix) override { config.bind(table, prefix); }
  std::unique_ptr<ModeRules> make(const Experiment& experiment, const ModesConfig& modes,
                                  const WindowShape& window) const override;
};

}  // namespace playful::sim
