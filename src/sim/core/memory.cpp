#include "playful/sim/core/memory.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "playful/base/files.hpp"
#include "playful/errors.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/core/guide.hpp"
#include "playful/sim/core/reward.hpp"

namespace playful::sim {

namespace {
// the brain whose (C, h) the memory keeps; InputError for another brain
const control::TanhPolicy& remembered_brain(const control::Controller& c) {
  const auto* p = control::capability<const control::TanhPolicy>(c);
  if (!p || !control::capability<const control::Teachable>(c))
    throw InputError(
        "memory.enabled: the behaviour memory needs the homeokinetic brain "
        "(brain.kind=homeokinesis)");
  return *p;
}
}  // namespace

MemoryHook::MemoryHook(std::size_t n, std::size_t m, const control::MemoryConfig& config,
                       std::uint64_t seed)
    : memory_(n, m, config, seed) {}

void MemoryHook::attach(Experiment& e) {
  // the behaviour memory teaches alone: a coupling would fight it for the target
  if (e.find<CouplingHook>())
    throw InputError("memory.enabled: the behaviour memory cannot be used with guide.coupling");
  reward_ = e.find<RewardHook>();
  if (!reward_)
    throw InputError("memory.enabled: the behaviour memory needs a reward (reward.kind)");
  policy_ = &remembered_brain(e.controller());
  TeachingHook::attach(e);
}

void MemoryHook::controller_changed(Experiment& e) {
  policy_ = &remembered_brain(e.controller());
  TeachingHook::controller_changed(e);
}

double MemoryHook::teach_now(const Experiment& e, std::span<double> target) {
  return memory_.teach(e.noisy_sensors(), target);
}

void MemoryHook::after_physics(Experiment& e) {
  // the memory judges the windows by their reward and keeps the brain that earned a high one
  memory_.add(reward_->reward(), policy_->C(), policy_->h(), e.time());
}

std::span<const std::string> MemoryHook::series_names() const {
  static const std::string names[] = {"memory_replay", "memory_gain"};
  return names;
}

void MemoryHook::series_values(std::span<double> out) const {
  out[0] = memory_.active();
  out[1] = memory_.gain();
}

void MemoryHook::report(MetricsSink& sink) const {
  const auto windows = memory_.windows();
  sink.number("memory.windows", static_cast<double>(windows));
  sink.number("memory.replay_fraction",
              windows > 0 ? std::optional<double>(static_cast<double>(memory_.replay_windows()) /
                                                  static_cast<double>(windows))
                          : std::nullopt);
  sink.number("memory.kept", static_cast<double>(memory_.kept()));
  sink.number("memory.snapshots", static_cast<double>(memory_.entries().size()));
  sink.number("memory.baseline", memory_.baseline());
  sink.number("memory.deviation", memory_.deviation());
  // the best snapshot by its stored return and by its value after its replays
  std::optional<double> best_return, best_value;
  for (const auto& entry : memory_.entries()) {
    best_return = std::max(best_return.value_or(entry.stored_return), entry.stored_return);
    best_value = std::max(best_value.value_or(entry.value), entry.value);
  }
  sink.number("memory.best_stored_return", best_return);
  sink.number("memory.best_value", best_value);
}

void MemoryHook::write_files(const std::filesystem::path& folder, const LabelAt& label_at) const {
  std::string text = "slot,start_s,end_s,stored_return,value,replays,mode\n";
  char buf[160];
  int slot = 0;
  for (const auto& entry : memory_.entries()) {
    const std::string mode = label_at ? label_at(0.5 * (entry.start_s + entry.end_s)) : "";
    std::snprintf(buf, sizeof buf, "%d,%.6g,%.6g,%.6g,%.6g,%ld,", slot++, entry.start_s,
                  entry.end_s, entry.stored_return, entry.value, entry.replays);
    text += buf;
    text += mode;
    text += '\n';
  }
  base::write_file_atomically(folder / "memory.csv", text);
}

HookState MemoryHook::state() const {
  const auto s = memory_.state();
  return {{{"numbers", s.numbers}}, {{"rng", s.rng}}};
}

void MemoryHook::restore(const HookState& s) {
  control::MemoryState m;
  m.numbers = s.get_numbers("numbers", kName);
  m.rng = s.get_text("rng", kName);
  memory_.restore(m);
}

}  // namespace playful::sim
