// memory_report.hpp (internal): what the behaviour memory did in a run, for summary.json
// (metrics.memory) and memory.csv (one row per kept snapshot, with the mode of its window).
#pragma once

#include <filesystem>

#include "playful/control/memory.hpp"
#include "playful/sim/analysis/metrics.hpp"
#include "playful/sim/analysis/modes.hpp"

namespace playful::sim {

/// writes metrics.memory: windows judged, the fraction replayed in, snapshots kept and held,
/// the baseline and deviation of the return, and the snapshots' best stored return and value
void report_memory(const control::BehaviourMemory& memory, MetricsSink& sink);

/// writes `folder`/memory.csv: each held snapshot's slot, window, stored return, value,
/// replays and the mode label of its window (empty without the modes, or when no completed
/// modes window holds it)
void write_memory_csv(const control::BehaviourMemory& memory, const ModesObserver* modes,
                      const std::filesystem::path& folder);

}  // namespace playful::sim
