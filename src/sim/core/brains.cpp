#include "playful/sim/core/brains.hpp"

namespace playful::sim {

void BrainConfig::validate() const { validate_bound(*this); }

void BrainConfig::bind(ParamTable& t) {
  t.choice("brain.kind", kind,
           {{"homeokinesis", BrainKind::homeokinesis},
            {"dep", BrainKind::dep},
            {"sine", BrainKind::sine},
            {"constant", BrainKind::constant}},
           "which brain drives the robot: the homeokinetic controller (controller.*), DEP (dep.*), "
           "or a fixed sine or constant for comparison");
  t.renamed("controller.kind", "brain.kind");
  homeokinesis.bind(t, "controller");
  dep.bind(t, "dep");
  sine.bind(t, "sine");
  t.real("constant.value", constant, {-1, 1}, "-", "every motor's value when brain.kind=constant");
}

std::unique_ptr<control::Controller> make_brain(std::size_t n, std::size_t m,
                                                const BrainConfig& config) {
  config.validate();
  switch (config.kind) {
    case BrainKind::sine:
      return std::make_unique<control::SineController>(n, m, config.sine);
    case BrainKind::constant:
      return std::make_unique<control::ConstantController>(n, m, config.constant);
    case BrainKind::dep:
      return std::make_unique<control::Dep>(n, m, config.dep);
    case BrainKind::homeokinesis:
      break;
  }
  return std::make_unique<control::Homeokinesis>(n, m, config.homeokinesis);
}

}  // namespace playful::sim
