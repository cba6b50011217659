// recorder.hpp: writes series.csv, one row per record interval of simulated time: time, every
// sensor and motor by name, the controller's inspectables, the main body's position and the ring.
#pragma once

#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "playful/sim/experiment.hpp"

namespace playful::base {
class AtomicFile;
}  // namespace playful::base

namespace playful::sim {

/// Writes series.csv. The file is written under "<name>.part" (a base::AtomicFile) and renamed
/// when finished, so a crash never leaves a truncated file that looks complete. Rows are formatted
/// into a buffer sized once; the file is written in large blocks.
class SeriesRecorder : public StepObserver {
 public:
  /// opens `path` (as path + ".part") and writes the header; `interval` in s (0: every step).
  /// Throws std::runtime_error if the file cannot be opened.
  SeriesRecorder(const Experiment& experiment, const std::filesystem::path& path, double interval);
  ~SeriesRecorder() override;
  SeriesRecorder(const SeriesRecorder&) = delete;
  SeriesRecorder& operator=(const SeriesRecorder&) = delete;
  void observe(const Experiment& experiment) override;
  /// writes the current step's row now, whatever the interval
  void record(const Experiment& experiment);
  /// flushes, closes and renames to the final name; idempotent
  void finish();
  /// the column names, in order
  const std::vector<std::string>& columns() const { return columns_; }
  /// rows written so far
  std::size_t rows() const { return rows_; }
  /// the simulated time of the next row, s (saved in checkpoints)
  double next_time() const { return next_time_; }
  /// continues the row schedule of a checkpointed run
  void set_next_time(double t) { next_time_ = t; }
  /// the simulated time of the last row written, s (NaN before the first)
  double last_row_time() const { return last_row_time_; }
  /// calls `listener` with every row written from now on, its values in the columns' order
  /// (the plots reduce the rows as they are recorded); it must not allocate
  void set_listener(std::function<void(std::span<const double>)> listener) {
    listener_ = std::move(listener);
  }

 private:
  void append(double v);
  void flush_buffer();
  std::unique_ptr<base::AtomicFile> file_;  // null once finished
  double interval_;
  double next_time_ = 0;
  std::vector<std::string> columns_;
  std::vector<char> buffer_;
  std::vector<double> row_;  // the row's values, sized once
  std::function<void(std::span<const double>)> listener_;
  std::size_t used_ = 0;
  std::size_t rows_ = 0;
  double last_row_time_ = std::numeric_limits<double>::quiet_NaN();
};

/// Writes `v` exactly as std::to_chars(first, first + 32, v, std::chars_format::general, 9)
/// does (nine significant digits, fixed or exponent form as printf's %.9g), a few times faster
/// for the magnitudes a series holds. Needs 32 bytes at `first`; returns the end of the text.
char* format_number(char* first, double v);

}  // namespace playful::sim
