// memory.hpp: the behaviour memory (docs/guided.md), reward-gated self-imitation on top of
// homeokinesis. The run is cut into windows of control steps; a window whose mean reward (its
// return) stands out above a running baseline keeps a snapshot of the controller (C, h). When a
// later window's return falls below the baseline, one snapshot is chosen (the best valued, or a
// random one now and then) and replayed for the next window as a teaching target
// y_G = tanh(C_k x + h_k): the brain is pulled back towards a behaviour that paid, while its own
// learning goes on. A snapshot's value follows the returns of the windows it is replayed in, so a
// snapshot that no longer pays is chosen less and replaced first. Knows nothing of physics.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "playful/params.hpp"

namespace playful::control {

/// Parameters of the behaviour memory (the `memory.` keys).
struct MemoryConfig {
  bool enabled = false;         ///< keep snapshots of paying windows and replay them
  int window = 100;             ///< control steps per window
  int size = 8;                 ///< snapshots kept at most
  double baseline_rate = 0.05;  ///< the return's running mean and variance move this far per window
  int warmup = 20;              ///< windows judged before the first snapshot (the baseline settles)
  double gain = 0.1;            ///< the replay's teaching gain at full confidence (times epsC)
  double explore = 0.1;         ///< the chance of replaying a random snapshot, not the best valued
  double value_rate = 0.2;      ///< a snapshot's value moves this far to a replayed window's return
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "memory") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "memory");
};

/// One kept snapshot of the controller.
struct MemoryEntry {
  Eigen::MatrixXd C;         ///< the controller matrix at the end of its window (m x n)
  Eigen::VectorXd h;         ///< the controller bias (m)
  double stored_return = 0;  ///< the return of the window it was kept from
  double value = 0;          ///< its value: the stored return, then the replayed windows' returns
  double start_s = 0;        ///< the simulated time its window began, s
  double end_s = 0;          ///< the simulated time its window ended, s
  long replays = 0;          ///< windows it was replayed in
};

/// The memory's state for checkpoints: its numbers in a fixed order and its generator's state.
struct MemoryState {
  std::vector<double> numbers;  ///< counters, baseline, current window and entries, flattened
  std::string rng;              ///< the generator's state (std::mt19937_64 text form)
};

/// Keeps and replays snapshots of a controller y = tanh(C x + h) of n sensors and m motors.
/// Allocates only at construction: every entry is sized then.
class BehaviourMemory {
 public:
  /// a memory for n sensors and m motors; throws InputError on a bad config
  BehaviourMemory(std::size_t n, std::size_t m, const MemoryConfig& config, std::uint64_t seed);

  /// the teaching target of the snapshot being replayed for sensors x (n values) into `target`
  /// (m values): tanh(C_k x + h_k); returns its gain, 0 (target untouched) when none replays.
  /// Throws std::invalid_argument on wrong sizes.
  double teach(std::span<const double> x, std::span<double> target);
  /// adds a control step's reward; the controller (C, h) and the simulated time after the step
  /// are kept if this step ends a window that pays. At a window's end: the replay that ran in it
  /// is valued, the window is kept or a replay chosen for the next window, the baseline moves.
  void add(double reward, const Eigen::MatrixXd& C, const Eigen::VectorXd& h, double time_s);

  /// the kept snapshots (entries().size() of them are in use)
  std::span<const MemoryEntry> entries() const { return {entries_.data(), count_}; }
  /// the index of the snapshot replayed in the current window, or -1
  int active() const { return active_; }
  /// the teaching gain of the current window's replay (0 when none)
  double gain() const { return gain_; }
  /// the return's running mean over the windows
  double baseline() const { return baseline_; }
  /// the return's running standard deviation
  double deviation() const;
  /// windows judged so far
  long windows() const { return windows_; }
  /// of them, windows in which a snapshot was replayed
  long replay_windows() const { return replay_windows_; }
  /// windows kept as snapshots (including those that later replaced each other)
  long kept() const { return kept_; }
  /// the settings
  const MemoryConfig& config() const { return cfg_; }

  /// the state for checkpoints
  MemoryState state() const;
  /// continues from a saved state(); throws InputError when it does not fit this memory
  void restore(const MemoryState& state);

 private:
  MemoryConfig cfg_;
  std::size_t n_, m_;
  std::vector<MemoryEntry> entries_;  // size() slots, the first count_ in use
  std::size_t count_ = 0;
  std::mt19937_64 rng_;
  Eigen::VectorXd x_, a_;  // the sensors and the activation of teach(), sized once
  double sum_ = 0;         // the current window's reward sum
  long steps_ = 0;         // the current window's steps
  double window_start_ = 0;
  double baseline_ = 0, variance_ = 0;
  long windows_ = 0, replay_windows_ = 0, kept_ = 0;
  int active_ = -1;
  double gain_ = 0;
  void keep(const Eigen::MatrixXd& C, const Eigen::VectorXd& h, double ret, double end_s);
  void choose_replay();
};

}  // namespace playful::control
