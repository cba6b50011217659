#include "playful/sim/core/mechanisms.hpp"

#include <memory>

#include "playful/sim/core/memory.hpp"

namespace playful::sim {

void MechanismsConfig::bind(ParamTable& t) {
  reward.bind(t, "reward");
  guide.bind(t, "guide");
  memory.bind(t, "memory");
}

void MechanismsConfig::validate() const {
  reward.validate();
  guide.validate();
  memory.validate();
}

void MechanismsConfig::add_hooks(Experiment& e, std::uint64_t seed) const {
  validate();
  if (reward.kind != RewardKind::none) e.add_hook(std::make_unique<RewardHook>(reward));
  if (guide.coupling != CouplingKind::none)
    e.add_hook(std::make_unique<CouplingHook>(guide, e.robot().motor_count()));
  if (memory.enabled)
    e.add_hook(std::make_unique<MemoryHook>(e.robot().sensor_count(), e.robot().motor_count(),
                                            memory, seed ^ 0x6a09e667f3bcc909ull));
}

}  // namespace playful::sim
