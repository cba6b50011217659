#include "playful/sim/core/hook.hpp"

#include <cmath>

#include "playful/errors.hpp"
#include "playful/params.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

const std::vector<double>& HookState::get_numbers(const std::string& name,
                                                  std::string_view hook) const {
  for (const auto& [n, v] : numbers)
    if (n == name) return v;
  throw InputError(std::string(hook) + " state: no numbers '" + name + "'");
}

double HookState::get_number(const std::string& name, std::string_view hook) const {
  const auto& v = get_numbers(name, hook);
  if (v.size() != 1)
    throw InputError(std::string(hook) + " state: '" + name + "' has " + std::to_string(v.size()) +
                     " values, expected 1");
  return v[0];
}

const std::string& HookState::get_text(const std::string& name, std::string_view hook) const {
  for (const auto& [n, t] : texts)
    if (n == name) return t;
  throw InputError(std::string(hook) + " state: no text '" + name + "'");
}

void TeachingHook::attach(Experiment& e) {
  brain_ = control::capability<control::Teachable>(e.controller());
  if (!brain_) throw InputError(needs() + " a brain that can be taught (brain.kind=homeokinesis)");
  target_.assign(e.robot().motor_count(), 0.0);
  gain_ = 0;
}

void TeachingHook::controller_changed(Experiment& e) {
  brain_ = control::capability<control::Teachable>(e.controller());
}

void TeachingHook::before_control(Experiment& e) {
  // the teaching starts with the second step: the first has no last output to pull
  gain_ = 0;
  if (e.control_steps() == 0) return;
  gain_ = teach_now(e, target_);
  if (!std::isfinite(gain_) || gain_ < 0)
    throw NumericalError(std::string(name()) + ": teaching gain " + format_real(gain_) +
                         " at t = " + format_real(e.time()) + " s is not a finite number >= 0");
  if (brain_ && (gain_ > 0 || overrides_)) brain_->set_motor_teaching(target_, gain_);
}

}  // namespace playful::sim
