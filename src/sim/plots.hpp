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

/// Runs `gnuplot plot.gp` in `dir`, its output to /dev/null; false when gnuplot is not
/// installed (not in PATH), could not be started or failed.
bool run_gnuplot(const std::filesystem::path& dir);

/// Runs a program (a name searched in PATH, or a path) with an argument vector (no shell) in
/// folder `cwd`, its input and output on /dev/null; returns its exit code, or -1 when it is not
/// installed, could not be started or was killed by a signal.
int run_program(const std::filesystem::path& program, const std::vector<std::string>& args,
                const std::filesystem::path& cwd);

/// Transitional, for src/sim/program.cpp only until it calls run_gnuplot: returns `name`
/// itself, never empty, since run_program lets posix_spawnp search PATH. No code of the library
/// searches PATH any more; remove this with that call.
inline std::filesystem::path find_program(const std::string& name) { return name; }

}  // namespace playful::sim
