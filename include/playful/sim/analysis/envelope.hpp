// envelope.hpp (internal): a long series reduced to what a plot can show. Per bin of time and per
// channel it keeps the minimum, the maximum and the mean, so that spikes and bursts stay visible
// where plain subsampling would drop them.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace playful::sim {

/// At most `max_bins` bins of equal width over the rows added so far. The first bins are one row
/// interval wide; when a row falls past the last bin, neighbouring bins merge pairwise and the
/// width doubles, so a run of any length ends with between max_bins / 2 and max_bins bins (fewer
/// for a short run). Sized once: add() does not allocate. Non-finite values are left out.
class Envelope {
 public:
  /// `channels` values per row; `max_bins` >= 2
  Envelope(std::size_t channels, std::size_t max_bins);
  /// adds a row of `channels` values at time `t` (s; rows in time order)
  void add(double t, std::span<const double> values);
  /// the channels per row
  std::size_t channels() const { return channels_; }
  /// bins holding at least one row so far (the last one may be partly filled)
  std::size_t bins() const { return used_; }
  /// the width of each bin, s (0 before the second row)
  double width() const { return width_; }
  /// the time the first bin starts, s
  double start() const { return t0_; }
  /// the mean time of the rows in bin `b`, s
  double time(std::size_t b) const { return rows_[b] ? t_sum_[b] / rows_[b] : 0.0; }
  /// rows in bin `b`
  std::size_t rows(std::size_t b) const { return rows_[b]; }
  /// channel `c`'s smallest value in bin `b` (NaN when it has none)
  double min(std::size_t b, std::size_t c) const;
  /// channel `c`'s largest value in bin `b` (NaN when it has none)
  double max(std::size_t b, std::size_t c) const;
  /// channel `c`'s mean in bin `b` (NaN when it has none)
  double mean(std::size_t b, std::size_t c) const;
  /// channel `c`'s bin means smoothed by a running median over 2 `half` + 1 bins (fewer at the
  /// ends); NaN where a bin has no value
  std::vector<double> running_median(std::size_t c, std::size_t half) const;

 private:
  void merge();
  std::size_t channels_, max_bins_;
  std::size_t used_ = 0;
  bool started_ = false;
  double t0_ = 0, width_ = 0, first_t_ = 0;
  std::vector<double> t_sum_;
  std::vector<std::size_t> rows_;
  std::vector<double> min_, max_, sum_;  // bins x channels
  std::vector<std::size_t> count_;       // bins x channels
};

}  // namespace playful::sim
