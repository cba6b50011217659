// modes.hpp: the wheeled robot's mode rules (docs/modes.md): along a wall, spinning on the
// spot, straight runs and curves.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "playful/params.hpp"
#include "playful/sim/analysis/modes.hpp"

namespace playful::sim {

/// The wheeled rules' thresholds (bound under "modes.").
struct WheeledModesConfig {
  double spin_rate = 0.5;      ///< spin: turning at least this fast, rad/s ...
  double spin_kappa = 5.0;     ///< ... and on the spot, or at least this tightly if moving, 1/m
  double curve_kappa = 0.5;    ///< curve: turning at least this tightly while moving, 1/m
  double wall_fraction = 0.2;  ///< wall: a part touching a wall this fraction of the window, -
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "modes") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "modes");
};

/// The wheeled rules: wall, rest, spin, straight, curve, irregular. The main body is the
/// chassis; its parts() touching an obstacle are on a wall.
class WheeledModes final : public ModeRulesKind {
 public:
  WheeledModesConfig config;  ///< the thresholds
  std::string_view name() const override { return "wheeled"; }
  void bind(ParamTable& table, const std::string& prefix) override { config.bind(table, prefix); }
  std::unique_ptr<ModeRules> make(const Experiment& experiment, const ModesConfig& modes,
                                  const WindowShape& window) const override;
};

}  // namespace playful::sim
