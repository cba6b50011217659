// brains.hpp: the choice of controller an experiment program offers by --set brain.kind=...:
// the homeokinetic brain (default), the DEP brain, a sine wave or constant motors (for
// comparisons). Every brain's parameters are under "brain.<kind>."; a body's set-up gives each
// its own defaults.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "playful/control/controller.hpp"
#include "playful/control/dep.hpp"
#include "playful/control/homeokinesis.hpp"
#include "playful/params.hpp"

namespace playful::sim {

/// Which controller drives the robot.
enum class BrainKind { homeokinesis, dep, sine, constant };

/// The controller choice and the parameters of each kind.
struct BrainConfig {
  BrainKind kind = BrainKind::homeokinesis;  ///< homeokinesis|dep|sine|constant
  control::HomeokinesisConfig homeokinesis;  ///< bound as "brain.homeokinesis.*"
  control::DepConfig dep;                    ///< bound as "brain.dep.*"
  control::SineConfig sine;                  ///< bound as "brain.sine.*"
  double constant = 0.0;  ///< every motor's value for kind constant ("brain.constant.value"), -
  /// throws InputError naming the bad member
  void validate() const;
  /// binds the kind as "brain.kind", the homeokinetic parameters under "brain.homeokinesis.",
  /// DEP's under "brain.dep.", the sine's under "brain.sine." and the constant as
  /// "brain.constant.value"; the keys they had before ("controller.*", "dep.*", "sine.*",
  /// "constant.value") answer with the new names
  void bind(ParamTable& table);
};

/// Sets the "root" normalisation on both learning steps of the homeokinetic brain, which keeps
/// them bounded (docs/controller.md): what every bundled program's set-up uses.
void use_root_normalisation(BrainConfig& brain);

/// Makes the chosen controller for n sensors and m motors.
std::unique_ptr<control::Controller> make_brain(std::size_t n, std::size_t m,
                                                const BrainConfig& config);

}  // namespace playful::sim
