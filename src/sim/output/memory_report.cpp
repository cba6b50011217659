#include "sim/output/memory_report.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "playful/base/files.hpp"

namespace playful::sim {

void report_memory(const control::BehaviourMemory& memory, MetricsSink& sink) {
  const auto windows = memory.windows();
  sink.number("memory.windows", static_cast<double>(windows));
  sink.number("memory.replay_fraction",
              windows > 0 ? std::optional<double>(static_cast<double>(memory.replay_windows()) /
                                                  static_cast<double>(windows))
                          : std::nullopt);
  sink.number("memory.kept", static_cast<double>(memory.kept()));
  sink.number("memory.snapshots", static_cast<double>(memory.entries().size()));
  sink.number("memory.baseline", memory.baseline());
  sink.number("memory.deviation", memory.deviation());
  // the best snapshot by its stored return and by its value after its replays
  std::optional<double> best_return, best_value;
  for (const auto& e : memory.entries()) {
    best_return = std::max(best_return.value_or(e.stored_return), e.stored_return);
    best_value = std::max(best_value.value_or(e.value), e.value);
  }
  sink.number("memory.best_stored_return", best_return);
  sink.number("memory.best_value", best_value);
}

void write_memory_csv(const control::BehaviourMemory& memory, const ModesObserver* modes,
                      const std::filesystem::path& folder) {
  std::string text = "slot,start_s,end_s,stored_return,value,replays,mode\n";
  char buf[160];
  int slot = 0;
  for (const auto& e : memory.entries()) {
    const std::string mode = modes ? modes->label_at(0.5 * (e.start_s + e.end_s)) : "";
    std::snprintf(buf, sizeof buf, "%d,%.6g,%.6g,%.6g,%.6g,%ld,", slot++, e.start_s, e.end_s,
                  e.stored_return, e.value, e.replays);
    text += buf;
    text += mode;
    text += '\n';
  }
  base::write_file_atomically(folder / "memory.csv", text);
}

}  // namespace playful::sim
