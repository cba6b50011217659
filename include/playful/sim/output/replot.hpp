// replot.hpp: the plots of a finished run, remade from what it wrote.
#pragma once

#include <filesystem>
#include <string>

namespace playful::sim {

/// Remakes the plots of a run's output folder from its series (series.csv, or
/// series.csv.gz) and summary.json,
/// exactly as the run draws them: the series is reduced to the same time bins and plot.gp is
/// written again. A series without a body (one_dim's) is drawn by the plot.gp the run wrote.
/// Returns "" when the plots are drawn, else why not (gnuplot missing, failed, or stopped after
/// its time); throws InputError when `run_dir` is not a run's output folder (no series,
/// unreadable, malformed).
std::string remake_plots(const std::filesystem::path& run_dir);

}  // namespace playful::sim
