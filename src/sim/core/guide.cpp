#include "playful/sim/core/guide.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "playful/errors.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

void GuideConfig::validate(const std::string& prefix) const {
  validate_bound(*this, prefix);
  if (sign == 0) throw InputError(prefix + ".sign: 0 is neither 1 nor -1");
}

void GuideConfig::bind(ParamTable& t, const std::string& p) {
  t.choice(
      p + ".coupling", coupling,
      {{"none", CouplingKind::none}, {"shift", CouplingKind::shift}, {"perm", CouplingKind::perm}},
      "cross-motor coupling that teaches the brain (none: no teaching)");
  t.integer(p + ".shift", shift, {-64, 64}, "motors",
            "shift: motor i is pulled towards motor (i + shift) mod m's last command");
  t.reals(p + ".perm", perm, {0, 63}, {0, 64}, "motors",
          "perm: the source motor of each motor, m whole numbers (e.g. 1,0,3,2)");
  t.integer(p + ".delay", delay, {1, 1000}, "control steps",
            "the source motor's command of this many control steps before (1: the last one)");
  t.integer(
      p + ".sign", sign, {-1, 1}, "-",
      "1: a motor copies its source's command; -1: it is pulled to the opposite (0 is refused)");
  t.real(p + ".threshold", threshold, {0, 1}, "-",
         "a source motor's command weaker than this pulls nothing");
  t.real(p + ".gain", gain, {0, 1000}, "-",
         "the teaching step's strength, times the controller's epsC");
}

std::optional<control::MotorCoupling> GuideConfig::coupling_for(std::size_t m,
                                                                const std::string& p) const {
  validate(p);
  switch (coupling) {
    case CouplingKind::none:
      return std::nullopt;
    case CouplingKind::shift:
      return control::MotorCoupling::shift(m, shift, threshold, delay, sign);
    case CouplingKind::perm: {
      // m whole numbers below m
      if (perm.size() != m)
        throw InputError(p + ".perm: " + std::to_string(perm.size()) + " values for " +
                         std::to_string(m) + " motors");
      std::vector<std::size_t> sources(m);
      for (std::size_t i = 0; i < m; ++i) {
        if (perm[i] != std::floor(perm[i]) || perm[i] >= static_cast<double>(m))
          throw InputError(p + ".perm: " + format_real(perm[i]) + " is not a motor of 0.." +
                           std::to_string(m - 1));
        sources[i] = static_cast<std::size_t>(perm[i]);
      }
      return control::MotorCoupling(std::move(sources), threshold, delay, sign);
    }
  }
  return std::nullopt;
}

namespace {
// the coupling of a config, which must have one
control::MotorCoupling required_coupling(const GuideConfig& c, std::size_t m) {
  auto coupling = c.coupling_for(m);
  if (!coupling) throw InputError("guide.coupling: none to teach with");
  return std::move(*coupling);
}
}  // namespace

CouplingHook::CouplingHook(const GuideConfig& config, std::size_t m)
    : cfg_(config), coupling_(required_coupling(config, m)) {}

double CouplingHook::teach_now(const Experiment& e, std::span<double> target) {
  coupling_.push(e.motors(), target);
  return cfg_.gain;
}

HookState CouplingHook::state() const { return {{{"history", coupling_.history()}}, {}}; }

void CouplingHook::restore(const HookState& s) {
  try {
    coupling_.restore_history(s.get_numbers("history", kName));
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("coupling state: ") + e.what());
  }
}

TeacherHook::TeacherHook(TeacherFunction teacher) : TeachingHook(true), fn_(std::move(teacher)) {
  if (!fn_) throw std::invalid_argument("teacher hook: no teacher function");
}

double TeacherHook::teach_now(const Experiment& e, std::span<double> target) {
  return fn_(e, target);
}

}  // namespace playful::sim
