// brains.hpp: the choice of controller an experiment program offers by --set brain.kind=...:
// the homeokinetic brain (default), the DEP brain, a sine wave or constant motors (for
// comparisons).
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
  control::HomeokinesisConfig homeokinesis;  ///< bound as "controller.*"
  control::DepConfig dep;                    ///< bound as "dep.*"
  control::SineConfig sine;                  ///< bound as "sine.*"
  double constant = 0.0;                     ///< every motor's value for kind constant, -
  /// throws InputError naming the bad member
  void validate() const;
  /// binds the kind as "brain.kind", the homeokinetic parameters under "controller.",
  /// DEP's under "dep.", the sine's under "sine." and the constant as "constant.value"
  void bind(ParamTable& table);
};

/// Makes the chosen controller for n sensors and m motors.
std::unique_ptr<control::Controller> make_brain(std::size_t n, std::size_t m,
                                                const BrainConfig& config);

}  // namespace playful::sim
