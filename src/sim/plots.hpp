// plots.hpp (internal): the gnuplot script written next to series.csv, and running it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "playful/physics/arena.hpp"

namespace playful::sim {

/// Writes `dir`/plot.gp for a series.csv with these columns (t, n sensors, m motors, the
/// inspectables, body_x, body_y, body_z, body_up_z, ring) and, when the gnuplot program is on the
/// PATH, runs it in `dir` to make sensors.png, motors.png, learning.png and track.png.
/// Returns false when gnuplot is missing or failed (the script is written anyway).
bool write_plots(const std::filesystem::path& dir, const std::vector<std::string>& columns,
                 std::size_t n, std::size_t m, const physics::Arena* arena);

/// Writes `dir`/plot.gp with a program's own gnuplot commands and runs it in `dir` when gnuplot
/// is installed. Returns false when gnuplot is missing or failed.
bool write_plot_script(const std::filesystem::path& dir, const std::string& script);

/// Runs `gnuplot plot.gp` in `dir`, its output to /dev/null; false when gnuplot is not
/// installed (not in PATH), could not be started or failed.
bool run_gnuplot(const std::filesystem::path& dir);

}  // namespace playful::sim
