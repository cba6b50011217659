// recorder.hpp: writes series.csv (or series.csv.gz), one row per record interval of simulated
// time: time, every sensor and motor by name, the controller's inspectables, the main body's
// position and the ring.
#pragma once

#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "playful/sim/core/experiment.hpp"

namespace playful::base {
class AtomicFile;
class GzipFile;
}  // namespace playful::base

namespace playful::sim {

/// How a series is stored (--series-format).
enum class SeriesFormat {
  csv,     ///< plain text, series.csv
  csv_gz,  ///< the same text gzip-compressed, series.csv.gz (zcat, Python's gzip and pandas read
           ///< it)
};

/// The format's name on the command line and in summary.json: "csv" or "csv.gz".
std::string_view series_format_name(SeriesFormat format);

/// The format named `name` ("csv" or "csv.gz"), or none.
std::optional<SeriesFormat> parse_series_format(std::string_view name);

/// The file a series of `format` is written to, given its csv name: `csv_path` itself for csv,
/// `csv_path` + ".gz" for csv.gz.
std::filesystem::path series_path(const std::filesystem::path& csv_path, SeriesFormat format);

/// Writes the whole text `csv` to series_path(`csv_path`, `format`), atomically (one_dim's
/// table). Throws std::runtime_error with the path and the reason on failure.
void write_series_file(const std::filesystem::path& csv_path, SeriesFormat format,
                       std::string_view csv);

/// The columns of series.csv for `experiment`: "t", the sensors "x_<name>", the motors
/// "y_<name>", the controller's inspectables, "body_x", "body_y", "body_z", "body_up_z" and
/// "ring".
std::vector<std::string> series_columns(const Experiment& experiment);

/// The current row of series.csv: the values of series_columns(), in order, written into `row`
/// (which must have that many entries; std::invalid_argument otherwise). Allocates nothing.
void series_row(const Experiment& experiment, std::span<double> row);

/// Writes series.csv, or series.csv.gz. The file is written under "<name>.part" (a
/// base::AtomicFile, or a base::GzipFile on one) and renamed when finished, so a crash never
/// leaves a truncated file that looks complete. Rows are formatted into a buffer sized once; the
/// file is written in large blocks.
class SeriesRecorder : public StepObserver {
 public:
  /// opens series_path(`path`, `format`) (as that + ".part") and writes the header; `interval`
  /// in s (0: every step). Throws std::runtime_error if the file cannot be opened.
  SeriesRecorder(const Experiment& experiment, const std::filesystem::path& path, double interval,
                 SeriesFormat format = SeriesFormat::csv);
  /// abandons the series unless finish() was called: an unfinished run (a start-up failure, an
  /// exception) leaves no series under its final name
  ~SeriesRecorder() override;
  SeriesRecorder(const SeriesRecorder&) = delete;
  SeriesRecorder& operator=(const SeriesRecorder&) = delete;
  void observe(const Experiment& experiment) override;
  /// writes the current step's row now, whatever the interval
  void record(const Experiment& experiment);
  /// flushes, closes and renames to the final name; idempotent
  void finish();
  /// closes and removes the part file, writing nothing more (after a failed write, to free the
  /// disk); idempotent
  void abandon();
  /// the file written until finish(): the series' name + ".part"
  const std::filesystem::path& part_path() const { return part_; }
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
  void write_out(const char* data, std::size_t size);
  std::unique_ptr<base::AtomicFile> file_;  // csv; null once finished
  std::unique_ptr<base::GzipFile> gzip_;    // csv.gz; null once finished
  std::filesystem::path part_;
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
