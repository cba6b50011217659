// reward.hpp: behaviour-based reinforcement (docs/guided.md). A reward r, computed from the
// robot's state after every control step, scales the homeokinetic brain's next learning step by
// f = 1 - gain tanh(r_mean): a high reward slows the search and keeps the behaviour (f -> 0.01),
// a low one speeds it (f -> 1.99). The rewards are small functions of the main body's motion.
#pragma once

#include <functional>
#include <string>

#include "playful/params.hpp"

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

}  // namespace playful::sim
