#include "plots.hpp"

#include <sstream>

#include "playful/base/files.hpp"
#include "playful/base/process.hpp"

namespace playful::sim {

bool run_gnuplot(const std::filesystem::path& dir) {
  base::ProcessOptions options;
  options.working_dir = dir;
  try {
    return base::run({"gnuplot", "plot.gp"}, options).ok();
  } catch (const std::runtime_error&) {
    // not installed (base::ProgramNotFound), or it could not be started
    return false;
  }
}

bool write_plot_script(const std::filesystem::path& dir, const std::string& script) {
  base::write_file_atomically(dir / "plot.gp", script);
  return run_gnuplot(dir);
}

namespace {

// a gnuplot column reference by 1-based index
std::string col(std::size_t index0) { return std::to_string(index0 + 1); }

}  // namespace

bool write_plots(const std::filesystem::path& dir, const std::vector<std::string>& columns,
                 std::size_t n, std::size_t m, const physics::Arena* arena) {
  // where each group of columns is
  const std::size_t first_x = 1, first_y = 1 + n, first_inspect = 1 + n + m;
  const std::size_t body_x = columns.size() - 5;
  auto index_of = [&](const std::string& name) -> long {
    for (std::size_t i = first_inspect; i < body_x; ++i)
      if (columns[i] == name) return static_cast<long>(i);
    return -1;
  };

  std::ostringstream gp;
  gp << "# gnuplot script for series.csv; run in this folder: gnuplot plot.gp\n"
     << "set datafile separator ','\n"
     << "set terminal pngcairo size 1000,600 noenhanced\n"
     << "set key outside right top\n"
     << "set grid\n"
     << "set xlabel 't [s]'\n";
  // sensors and motors over time
  gp << "set output 'sensors.png'\nset title 'sensors x over time'\nset ylabel 'x'\n"
     << "plot for [i=" << col(first_x) << ":" << col(first_x + n - 1)
     << "] 'series.csv' using 1:i with lines title columnhead(i)\n";
  gp << "set output 'motors.png'\nset title 'motors y over time'\nset ylabel 'y'\n"
     << "plot for [i=" << col(first_y) << ":" << col(first_y + m - 1)
     << "] 'series.csv' using 1:i with lines title columnhead(i)\n";
  // learning: feedback strength, time loop error, model error
  const long e = index_of("E"), xi = index_of("xi_norm"), fb = index_of("feedback");
  if (e >= 0 || xi >= 0 || fb >= 0) {
    gp << "set output 'learning.png'\nset title 'feedback strength, time loop error E and model "
          "error |xi|'\n"
       << "set ylabel 'feedback strength'\nset y2label 'E, |xi|'\nset y2tics\nset logscale "
          "y2\nplot ";
    std::string sep;
    if (fb >= 0) {
      gp << "'series.csv' using 1:" << col(static_cast<std::size_t>(fb))
         << " axes x1y1 with lines lw 2 title 'feedback'";
      sep = ", ";
    }
    if (e >= 0) {
      gp << sep << "'series.csv' using 1:(column(" << col(static_cast<std::size_t>(e))
         << ") > 0 ? column(" << col(static_cast<std::size_t>(e))
         << ") : NaN) axes x1y2 with lines title 'E'";
      sep = ", ";
    }
    if (xi >= 0)
      gp << sep << "'series.csv' using 1:(column(" << col(static_cast<std::size_t>(xi))
         << ") > 0 ? column(" << col(static_cast<std::size_t>(xi))
         << ") : NaN) axes x1y2 with lines title '|xi|'";
    gp << "\nunset logscale y2\nunset y2tics\nunset y2label\n";
  }
  // the track from above, over the arena's rings
  gp << "set output 'track.png'\nset terminal pngcairo size 800,800 noenhanced\nset title 'track "
        "of the main body seen from above'\n"
     << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\nunset key\n";
  double extent = 3;
  if (arena && !arena->rings().empty()) {
    int k = 1;
    for (const physics::Ring& ring : arena->rings()) {
      const double r = ring.half_size;
      gp << "set object " << k++ << " rect from " << -r << "," << -r << " to " << r << "," << r
         << " fillstyle empty border lc rgb '#b05030' lw 2\n";
      extent = std::max(extent, r + 0.5);
    }
    gp << "set xrange [" << -extent << ":" << extent << "]\nset yrange [" << -extent << ":"
       << extent << "]\n";
  } else {
    // a square window around the track, at least 1 m wide
    gp << "stats 'series.csv' using " << col(body_x) << ":" << col(body_x + 1) << " nooutput\n"
       << "half = 0.5 + 0.5 * ((STATS_max_x - STATS_min_x) > (STATS_max_y - STATS_min_y) ? "
          "(STATS_max_x - STATS_min_x) : (STATS_max_y - STATS_min_y))\n"
       << "cx = 0.5 * (STATS_max_x + STATS_min_x)\ncy = 0.5 * (STATS_max_y + STATS_min_y)\n"
       << "set xrange [cx - half : cx + half]\nset yrange [cy - half : cy + half]\n";
  }
  gp << "plot 'series.csv' using " << col(body_x) << ":" << col(body_x + 1)
     << " with lines lc rgb '#2060c0' title 'track'\n";

  base::write_file_atomically(dir / "plot.gp", gp.str());
  return run_gnuplot(dir);
}

}  // namespace playful::sim
