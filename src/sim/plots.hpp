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
/// is on the PATH. Returns false when gnuplot is missing or failed.
bool write_plot_script(const std::filesystem::path& dir, const std::string& script);

/// Finds a program on the PATH; empty when missing.
std::filesystem::path find_program(const std::string& name);

/// Runs a program with an argument vector (no shell) in folder `cwd`, its output to /dev/null;
/// returns its exit status, or -1 when it could not be started.
int run_program(const std::filesystem::path& program, const std::vector<std::string>& args,
                const std::filesystem::path& cwd);

}  // namespace playful::sim
