// reward.hpp: behaviour-based reinforcement (docs/guided.md), a hook. A reward r, computed from
// the robot's state after every control step, scales the brain's next learning step by
// f = 1 - gain tanh(r_mean): a high reward slows the search and keeps the behaviour (f -> 0.01),
// a low one speeds it (f -> 1.99). The rewards are small functions of the main body's motion.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "playful/control/capabilities.hpp"
#include "playful/params.hpp"
#include "playful/sim/core/hook.hpp"

namespace playful::sim {

class Experiment;

/// Which built-in reward drives the learning factor.
enum class RewardKind {
  none,     ///< no reward: the learning factor stays 1
  speed,    ///< |v| / scale - 1: the main body's speed
  heading,  ///< (v . d) / scale - 1: its velocity along the direction d (reward.direction_deg)
  spin,     ///< |omega_z| / scale - 1: turning about the vertical (the original's pirouette reward)
  pirouette,  ///< (|omega_z| - |omega_xy|) / scale - 1: turning about the vertical, not rolling
  axis,       ///< 1 - (|w_j| + |w_k|) / (|w_i| + 0.01): rolling about body axis i (reward.axis)
  outward     ///< v_r / scale - 1: moving away from the arena's centre (across the barrier rings)
};

/// Parameters of the reward and of how it scales the learning (the `reward.` keys).
struct RewardConfig {
  RewardKind kind = RewardKind::none;  ///< the built-in reward; none: no reward
  double scale = 0.5;                  ///< the speed (m/s) or turning rate (rad/s) worth r = 0
  double direction_deg = 0;            ///< heading: the rewarded direction, from +x towards +y, deg
  int axis = 0;                        ///< axis: the body axis to roll about, 0 (x), 1 (y), 2 (z)
  double average = 1;  ///< r_mean <- r_mean + average (r - r_mean) each step; 1: no averaging
  double gain = 0.99;  ///< f = 1 - gain tanh(r_mean)
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "reward") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "reward");
};

/// A reward: the experiment's state after a control step -> r. It must not allocate.
using RewardFunction = std::function<double(const Experiment&)>;

/// The built-in reward of `config` (empty for RewardKind::none).
RewardFunction make_reward(const RewardConfig& config);

/// The learning factor of a mean reward: 1 - gain tanh(mean).
double learning_factor(const RewardConfig& config, double mean_reward);

/// The reward as a hook: after the physics of every control step it computes the reward, its
/// running mean and the learning factor, which it hands to the brain's LearningModulated
/// capability for the next step. A brain without that capability (DEP, the sine) is not scaled:
/// its reward is only recorded, as a baseline. Adds "reward" and "learning_factor" to
/// series.csv; saves the last reward and the mean.
class RewardHook final : public Hook {
 public:
  /// the hook's name
  static constexpr std::string_view kName = "reward";
  /// the reward of `config` (its built-in reward, with its averaging and gain)
  explicit RewardHook(const RewardConfig& config);
  /// `reward` in place of config's built-in one, with config's averaging and gain
  RewardHook(const RewardConfig& config, RewardFunction reward);
  std::string_view name() const override { return kName; }
  /// finds the brain's LearningModulated capability
  void attach(Experiment& experiment) override;
  /// the new brain, if its learning can be scaled, gets the factor reached so far
  void controller_changed(Experiment& experiment) override;
  /// gives the brain the plain factor 1 back
  void detach(Experiment& experiment) override;
  void after_physics(Experiment& experiment) override;
  std::span<const std::string> series_names() const override;
  void series_values(std::span<double> out) const override;
  HookState state() const override;
  void restore(const HookState& state) override;

  /// replaces the reward function (not empty); the mean and the factor start again from 0 and 1
  void set_function(RewardFunction reward);
  /// the settings
  const RewardConfig& config() const { return cfg_; }
  /// the reward of the last step
  double reward() const { return reward_; }
  /// its running mean
  double mean() const { return mean_; }
  /// the learning factor the brain's next step uses (1 for a brain whose learning cannot be
  /// scaled)
  double factor() const { return factor_; }

 private:
  RewardConfig cfg_;
  RewardFunction fn_;
  control::LearningModulated* brain_ = nullptr;
  double reward_ = 0, mean_ = 0, factor_ = 1;
};

}  // namespace playful::sim
