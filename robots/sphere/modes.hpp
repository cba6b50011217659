// modes.hpp: the sphere's mode rules (docs/modes.md): rolling about one of its body axes, a
// pirouette about the vertical, a curved path.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "playful/params.hpp"
#include "playful/sim/analysis/modes.hpp"

namespace playful::sim {

/// The sphere rules' thresholds (bound under "modes.").
struct SphereModesConfig {
  double purity = 0.9;         ///< rolling about a body axis: its share of |omega| above this, -
  double roll_fraction = 0.8;  ///< ... in at least this fraction of the window's samples, -
  double spin_index = 0.7;     ///< pirouette: |omega_z| / |omega| above this ...
  double spin_rate = 0.5;      ///< ... and |omega| at least this, rad/s
  double curve_kappa = 0.5;    ///< curve: the path's median curvature at least this, 1/m
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "modes") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "modes");
};

/// The sphere rules: rest, roll_x+ ... roll_z- (the shell's body axis and sense), pirouette,
/// curve, irregular. The main body is the shell.
class SphereModes final : public ModeRulesKind {
 public:
  SphereModesConfig config;  ///< the thresholds
  std::string_view name() const override { return "sphere"; }
  void bind(ParamTable& table, const std::string& prefix) override { config.bind(table, prefix); }
  std::unique_ptr<ModeRules> make(const Experiment& experiment, const ModesConfig& modes,
                                  const WindowShape& window) const override;
};

}  // namespace playful::sim
