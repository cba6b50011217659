#include "playful/sim/core/reward.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "playful/errors.hpp"
#include "playful/math.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

void RewardConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void RewardConfig::bind(ParamTable& t, const std::string& p) {
  t.choice(p + ".kind", kind,
           {{"none", RewardKind::none},
            {"speed", RewardKind::speed},
            {"heading", RewardKind::heading},
            {"spin", RewardKind::spin},
            {"pirouette", RewardKind::pirouette},
            {"axis", RewardKind::axis},
            {"outward", RewardKind::outward}},
           "the reward that scales the brain's learning (none: plain learning)");
  t.real(p + ".scale", scale, Range::positive(1000), "m/s or rad/s",
         "speed, heading, spin, pirouette, outward: the speed or turning rate that is worth a "
         "reward of 0");
  t.real(p + ".direction_deg", direction_deg, {-360, 360}, "deg",
         "heading: the rewarded direction, from +x towards +y");
  t.integer(p + ".axis", axis, {0, 2}, "-", "axis: the body axis to roll about (0 x, 1 y, 2 z)");
  t.real(p + ".average", average, Range::open_closed(0, 1), "1/step",
         "rate of the reward's running mean; 1: the last step's reward alone");
  t.real(p + ".gain", gain, {0, 1}, "-", "learning factor f = 1 - gain tanh(mean reward)");
}

RewardFunction make_reward(const RewardConfig& c) {
  c.validate();
  const double s = c.scale;
  switch (c.kind) {
    case RewardKind::none:
      return {};
    case RewardKind::speed:
      return [s](const Experiment& e) {
        return norm(e.robot().main_body().linear_velocity()) / s - 1;
      };
    case RewardKind::heading: {
      const double a = c.direction_deg * std::numbers::pi / 180;
      const double dx = std::cos(a), dy = std::sin(a);
      return [s, dx, dy](const Experiment& e) {
        const Vec3 v = e.robot().main_body().linear_velocity();
        return (v[0] * dx + v[1] * dy) / s - 1;
      };
    }
    case RewardKind::spin:
      return [s](const Experiment& e) {
        return std::abs(e.robot().main_body().angular_velocity()[2]) / s - 1;
      };
    case RewardKind::pirouette:
      return [s](const Experiment& e) {
        // the turn about the vertical less the roll about the horizontal, world frame
        const Vec3 w = e.robot().main_body().angular_velocity();
        return (std::abs(w[2]) - std::hypot(w[0], w[1])) / s - 1;
      };
    case RewardKind::axis: {
      const int i = c.axis;
      return [i](const Experiment& e) {
        // the angular velocity in the body's frame: R^T omega
        const auto& body = e.robot().main_body();
        const Vec3 w = rotate(transpose(body.pose().rotation), body.angular_velocity());
        const double along = std::abs(w[i]);
        const double across = std::abs(w[(i + 1) % 3]) + std::abs(w[(i + 2) % 3]);
        return 1 - across / (along + 0.01);
      };
    }
    case RewardKind::outward:
      return [s](const Experiment& e) {
        // the main body's speed away from the vertical axis through the origin
        const auto& body = e.robot().main_body();
        const Vec3 p = body.pose().position, v = body.linear_velocity();
        const double r = std::hypot(p[0], p[1]);
        const double radial = r > 1e-9 ? (p[0] * v[0] + p[1] * v[1]) / r : 0.0;
        return radial / s - 1;
      };
  }
  return {};
}

double learning_factor(const RewardConfig& c, double mean_reward) {
  return 1 - c.gain * std::tanh(mean_reward);
}

RewardHook::RewardHook(const RewardConfig& config) : RewardHook(config, make_reward(config)) {}

RewardHook::RewardHook(const RewardConfig& config, RewardFunction reward)
    : cfg_(config), fn_(std::move(reward)) {
  cfg_.validate();
  if (!fn_) throw std::invalid_argument("reward hook: no reward function");
}

void RewardHook::attach(Experiment& e) {
  brain_ = control::capability<control::LearningModulated>(e.controller());
}

void RewardHook::controller_changed(Experiment& e) {
  brain_ = control::capability<control::LearningModulated>(e.controller());
  factor_ = brain_ ? learning_factor(cfg_, mean_) : 1.0;
  if (brain_) brain_->set_learning_factor(factor_);
}

void RewardHook::detach(Experiment&) {
  if (brain_) brain_->set_learning_factor(1);
}

void RewardHook::set_function(RewardFunction reward) {
  if (!reward) throw std::invalid_argument("reward hook: no reward function");
  fn_ = std::move(reward);
  reward_ = mean_ = 0;
  factor_ = 1;
  if (brain_) brain_->set_learning_factor(1);
}

void RewardHook::after_physics(Experiment& e) {
  // the reward of the state reached scales the next learning step
  reward_ = fn_(e);
  if (!std::isfinite(reward_))
    throw NumericalError("reward: not finite at t = " + std::to_string(e.time()) + " s");
  mean_ += cfg_.average * (reward_ - mean_);
  // the factor scales a brain whose learning can be scaled; another keeps the plain 1
  if (!brain_) return;
  factor_ = learning_factor(cfg_, mean_);
  brain_->set_learning_factor(factor_);
}

std::span<const std::string> RewardHook::series_names() const {
  static const std::string names[] = {"reward", "learning_factor"};
  return names;
}

void RewardHook::series_values(std::span<double> out) const {
  out[0] = reward_;
  out[1] = factor_;
}

HookState RewardHook::state() const { return {{{"reward", {reward_}}, {"mean", {mean_}}}, {}}; }

void RewardHook::restore(const HookState& s) {
  const double r = s.get_number("reward", kName), m = s.get_number("mean", kName);
  if (!std::isfinite(r) || !std::isfinite(m))
    throw InputError("reward state: a value that is not finite");
  // the learning factor of the saved mean, for the first step after the restore
  reward_ = r;
  mean_ = m;
  if (!brain_) return;
  factor_ = learning_factor(cfg_, mean_);
  brain_->set_learning_factor(factor_);
}

}  // namespace playful::sim
