// memory.hpp: the behaviour memory (control::BehaviourMemory, docs/guided.md) as a hook. After
// every control step it judges the step's reward (of the reward hook) and may keep a snapshot
// of the brain's C and h; before every step it teaches the snapshot being replayed. It needs the
// reward hook before it, no coupling, and a brain that acts as y = tanh(C x + h) and can be
// taught (the homeokinetic brain).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "playful/control/memory.hpp"
#include "playful/sim/core/hook.hpp"

namespace playful::sim {

class RewardHook;

/// The behaviour memory as a hook. Adds "memory_replay" (the snapshot replayed, -1: none) and
/// "memory_gain" to series.csv, metrics.memory to summary.json and memory.csv to the run's files.
class MemoryHook final : public TeachingHook {
 public:
  /// the hook's name
  static constexpr std::string_view kName = "memory";
  /// a memory for n sensors and m motors; throws InputError on a bad config
  MemoryHook(std::size_t n, std::size_t m, const control::MemoryConfig& config, std::uint64_t seed);
  std::string_view name() const override { return kName; }
  /// finds the reward hook, the brain's C and h and its teaching; InputError without them, or
  /// with a coupling hook (both would teach)
  void attach(Experiment& experiment) override;
  /// the new brain must have C and h and be teachable as well (InputError)
  void controller_changed(Experiment& experiment) override;
  void after_physics(Experiment& experiment) override;
  std::span<const std::string> series_names() const override;
  void series_values(std::span<double> out) const override;
  /// metrics.memory: windows judged, the fraction replayed in, snapshots kept and held, the
  /// baseline and deviation of the return, the best stored return and value
  void report(MetricsSink& sink) const override;
  /// memory.csv: each held snapshot's slot, window, stored return, value, replays and the mode
  /// label of its window
  void write_files(const std::filesystem::path& folder, const LabelAt& label_at) const override;
  HookState state() const override;
  void restore(const HookState& state) override;
  /// the memory
  const control::BehaviourMemory& memory() const { return memory_; }

 protected:
  double teach_now(const Experiment& experiment, std::span<double> target) override;
  std::string needs() const override { return "memory.enabled: the behaviour memory needs"; }

 private:
  control::BehaviourMemory memory_;
  const RewardHook* reward_ = nullptr;
  const control::TanhPolicy* policy_ = nullptr;
};

}  // namespace playful::sim
