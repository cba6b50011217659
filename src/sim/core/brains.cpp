#include "playful/sim/core/brains.hpp"

namespace playful::sim {

void BrainConfig::validate() const { validate_bound(*this); }

void BrainConfig::bind(ParamTable& t) {
  t.choice("brain.kind", kind,
           {{"homeokinesis", BrainKind::homeokinesis},
            {"dep", BrainKind::dep},
            {"sine", BrainKind::sine},
            {"constant", BrainKind::constant}},
           "which brain drives the robot: the homeokinetic controller (brain.homeokinesis.*), DEP "
           "(brain.dep.*), or a fixed sine (brain.sine.*) or constant for comparison");
  homeokinesis.bind(t, "brain.homeokinesis");
  dep.bind(t, "brain.dep");
  sine.bind(t, "brain.sine");
  t.real("brain.constant.value", constant, {-1, 1}, "-",
         "every motor's value when brain.kind=constant");
  // the keys before the brains moved under brain.
  t.renamed("controller.kind", "brain.kind");
  t.renamed("constant.value", "brain.constant.value");
  t.renamed_prefix("controller.", "brain.homeokinesis.");
  t.renamed_prefix("dep.", "brain.dep.");
  t.renamed_prefix("sine.", "brain.sine.");
}

void use_root_normalisation(BrainConfig& brain) {
  brain.homeokinesis.ctrl_norm = control::ErrorNorm::root;
  brain.homeokinesis.model_norm = control::ErrorNorm::root;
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
