// mechanisms.hpp: the mechanisms every program offers, as hooks: the reward (reward.*), the
// teaching by a cross-motor coupling (guide.*) and the behaviour memory (memory.*). Their
// configs are bound together; add_hooks() adds the hooks that the values ask for.
#pragma once

#include <cstdint>

#include "playful/control/memory.hpp"
#include "playful/params.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/core/guide.hpp"
#include "playful/sim/core/reward.hpp"

namespace playful::sim {

/// The standard mechanisms' parameters. A new mechanism is a hook of its own (hook.hpp), a
/// member here and a line in bind() and add_hooks().
struct MechanismsConfig {
  RewardConfig reward;           ///< the reward that scales the brain's learning (docs/guided.md)
  GuideConfig guide;             ///< the teaching by cross-motor coupling (docs/guided.md)
  control::MemoryConfig memory;  ///< the behaviour memory: replays paying windows (docs/guided.md)
  /// declares the reward under "reward.", the teaching under "guide." and the behaviour memory
  /// under "memory."
  void bind(ParamTable& table);
  /// throws InputError naming the bad member
  void validate() const;
  /// adds to `experiment`, in this order, the reward hook (unless reward.kind is none), the
  /// coupling hook (unless guide.coupling is none) and the memory hook (with memory.enabled);
  /// throws InputError when one does not fit the experiment
  void add_hooks(Experiment& experiment, std::uint64_t seed) const;
};

}  // namespace playful::sim
