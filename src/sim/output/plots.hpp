// plots.hpp (internal): the plots of a run. The rows of series.csv are reduced, as they are
// recorded, to an envelope of a thousand-odd time bins (the minimum, maximum and mean of each
// plotted column per bin); gnuplot draws that small table, so the plots cost the same at any run
// length. The same reduction runs over a series.csv read back (the playful-plot program).
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "playful/physics/arena.hpp"
#include "playful/sim/analysis/envelope.hpp"

namespace playful::base {
class Process;
}  // namespace playful::base

namespace playful::sim {

/// The columns of series.csv the plots draw, found by name: the sensors (x_*), the motors (y_*),
/// the controller's feedback, E and xi_norm when it has them, and the main body's x and y.
struct PlotColumns {
  std::vector<std::size_t> sensors;       ///< indices of the sensor columns
  std::vector<std::size_t> motors;        ///< indices of the motor columns
  std::vector<std::string> sensor_names;  ///< their names without "x_"
  std::vector<std::string> motor_names;   ///< their names without "y_"
  long feedback = -1;                     ///< index of "feedback", or -1
  long tle = -1;                          ///< index of "E", or -1
  long model_error = -1;                  ///< index of "xi_norm", or -1
  long body_x = -1;                       ///< index of "body_x", or -1
  long body_y = -1;                       ///< index of "body_y", or -1
  /// finds the columns in a header; a series without sensors or motors gives empty lists
  static PlotColumns find(const std::vector<std::string>& header);
  /// true when the header is a body's series (sensors, motors and the body's position)
  bool drawable() const;
};

/// The rows of a series reduced to what the plots draw. Sized once: add_row() does not allocate.
class PlotData {
 public:
  /// bins for a series with this header (column 0 is the time)
  explicit PlotData(const std::vector<std::string>& header, std::size_t max_bins = 1024);
  /// adds one row of the series (every column, in the header's order), each value rounded as
  /// series.csv holds it
  void add_row(std::span<const double> row);
  /// the columns drawn
  const PlotColumns& columns() const { return cols_; }
  /// the envelope: sensors, then motors, feedback, E, xi_norm, body x and y (those present)
  const Envelope& envelope() const { return env_; }
  /// the envelope channel of a series column, or -1 when it is not drawn
  long channel(long column) const;

 private:
  PlotColumns cols_;
  std::vector<std::size_t> picked_;  // series column of each envelope channel
  std::vector<double> values_;       // one row of the envelope's channels
  Envelope env_;
};

/// What the plots show besides the series: the program and the arena's rings.
struct PlotContext {
  std::string program;               ///< for the titles
  std::vector<physics::Ring> rings;  ///< the arena's walls, from the inside out (none: no arena)
};

/// The gnuplot scripts that draw sensors.png, motors.png, learning.png and track.png, one part
/// each; each part holds its own reduced table (data blocks), so that the parts, one after the
/// other, are plot.gp, which alone remakes the plots.
std::vector<std::string> plot_scripts(const PlotData& data, const PlotContext& context);

/// How long gnuplot may take to draw a run's plots, s, unless told otherwise (--plot-timeout).
inline constexpr double kPlotTimeout = 120;

/// gnuplot processes, started before a run so that their start-up overlaps the simulation; each
/// reads its commands from a pipe, and at the end they draw their shares of the figures at the
/// same time. When gnuplot is not installed they are inactive and draw nothing.
class Gnuplot {
 public:
  /// starts `count` gnuplot processes in `dir` (the plots are written there); their standard
  /// error is kept, for the message of a failure
  explicit Gnuplot(const std::filesystem::path& dir, std::size_t count = 2);
  ~Gnuplot();
  Gnuplot(const Gnuplot&) = delete;
  Gnuplot& operator=(const Gnuplot&) = delete;
  /// Hands the parts to the processes in turn and waits until every one has drawn, at most
  /// `timeout_s` seconds (a process still drawing then is killed). Returns "" when every one
  /// drew, else why not: gnuplot not found, or how a process ended with its last error line.
  /// Once only.
  std::string draw(const std::vector<std::string>& parts, double timeout_s = kPlotTimeout);

 private:
  std::vector<std::unique_ptr<base::Process>> processes_;
  std::vector<int> errors_;  // a memory file per process that holds its standard error
  std::string missing_;      // why no process started, or ""
};

/// Writes `dir`/plot.gp with the parts one after the other and draws them with `gnuplot` (a
/// fresh one when null), as Gnuplot::draw; returns "" or why the plots are missing (plot.gp is
/// written anyway).
std::string write_plot_script(const std::filesystem::path& dir,
                              const std::vector<std::string>& parts, Gnuplot* gnuplot = nullptr,
                              double timeout_s = kPlotTimeout);

}  // namespace playful::sim
