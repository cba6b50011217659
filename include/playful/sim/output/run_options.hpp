// run_options.hpp: the shared options of a run as parsed from the command line (how long, which
// seed, what to write and how often), and the programs' exit codes; what the outputs read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "playful/sim/core/duration.hpp"
#include "playful/sim/output/recorder.hpp"

namespace playful::sim {

/// Exit codes of the experiment programs.
namespace exit_code {
inline constexpr int ok = 0;         ///< the run finished
inline constexpr int bad_input = 2;  ///< a flag, --set value or file was wrong; nothing written
inline constexpr int diverged = 3;   ///< the numbers went bad; summary and series written up to it
inline constexpr int failed = 4;     ///< an output could not be written, or another runtime error
inline constexpr int interrupted = 130;  ///< SIGINT or SIGTERM; outputs flushed
}  // namespace exit_code

/// The shared options of every program, as parsed.
struct RunOptions {
  Duration simtime;           ///< --simtime, resolved against the control period
  std::uint64_t seed = 1;     ///< --seed
  std::filesystem::path out;  ///< --out, default out/<program>
  bool frames = false;        ///< --frames: write frames/frame_%06d.png
  bool video = false;         ///< --video: write video.mp4 through ffmpeg
  /// --overlay: the brain panel (overlay.*) beside the view in the frames and the video
  bool overlay = false;
  double fps = 25;                ///< --fps, frames per simulated second
  int width = 640;                ///< frame width, pixels (render.width, or --size)
  int height = 480;               ///< frame height, pixels (render.height, or --size)
  bool quiet = false;             ///< --quiet: no progress line, no closing line
  double record_interval = 0.05;  ///< --record-interval, s of simulated time between rows
  /// --series-format: series.csv as text (csv) or gzip-compressed as series.csv.gz (csv.gz)
  SeriesFormat series_format = SeriesFormat::csv;
  bool plots = true;                         ///< write plot.gp and, with gnuplot, the PNG plots
  double plot_timeout = 120;                 ///< --plot-timeout: s gnuplot may take to draw
  std::optional<Duration> checkpoint_every;  ///< --checkpoint-every; none: no checkpoints
  std::filesystem::path resume;              ///< --resume FILE; empty: a fresh run
  bool replay = false;                       ///< --replay: write replay/ (docs/viewer.md)
  double replay_fps = 25;                    ///< --replay-fps, replay frames per simulated second
};

}  // namespace playful::sim
