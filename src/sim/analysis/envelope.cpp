#include "playful/sim/analysis/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace playful::sim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

Envelope::Envelope(std::size_t channels, std::size_t max_bins)
    : channels_(channels), max_bins_(max_bins) {
  if (channels == 0 || max_bins < 2) throw std::invalid_argument("Envelope: empty");
  t_sum_.assign(max_bins, 0.0);
  rows_.assign(max_bins, 0);
  min_.assign(max_bins * channels, kInf);
  max_.assign(max_bins * channels, -kInf);
  sum_.assign(max_bins * channels, 0.0);
  count_.assign(max_bins * channels, 0);
}

void Envelope::add(double t, std::span<const double> values) {
  if (values.size() != channels_) throw std::invalid_argument("Envelope: wrong row size");
  // the first row starts the first bin; the second sets the width to one row interval
  if (!started_) {
    started_ = true;
    t0_ = first_t_ = t;
  } else if (width_ == 0 && t > first_t_) {
    width_ = t - first_t_;
  }
  std::size_t b = 0;
  if (width_ > 0) {
    double k = std::floor((t - t0_) / width_ + 1e-9);
    while (k >= static_cast<double>(max_bins_)) {
      merge();
      k = std::floor((t - t0_) / width_ + 1e-9);
    }
    b = static_cast<std::size_t>(std::max(0.0, k));
  }
  used_ = std::max(used_, b + 1);

  // the row into its bin
  t_sum_[b] += t;
  ++rows_[b];
  const std::size_t o = b * channels_;
  for (std::size_t c = 0; c < channels_; ++c) {
    const double v = values[c];
    if (!std::isfinite(v)) continue;
    min_[o + c] = std::min(min_[o + c], v);
    max_[o + c] = std::max(max_[o + c], v);
    sum_[o + c] += v;
    ++count_[o + c];
  }
}

void Envelope::merge() {
  // bins 2i and 2i + 1 become bin i
  const std::size_t n = channels_;
  for (std::size_t i = 0; i < max_bins_ / 2; ++i) {
    const std::size_t a = 2 * i, b = 2 * i + 1;
    t_sum_[i] = t_sum_[a] + t_sum_[b];
    rows_[i] = rows_[a] + rows_[b];
    for (std::size_t c = 0; c < n; ++c) {
      min_[i * n + c] = std::min(min_[a * n + c], min_[b * n + c]);
      max_[i * n + c] = std::max(max_[a * n + c], max_[b * n + c]);
      sum_[i * n + c] = sum_[a * n + c] + sum_[b * n + c];
      count_[i * n + c] = count_[a * n + c] + count_[b * n + c];
    }
  }
  // an odd last bin and the freed half start empty
  for (std::size_t i = max_bins_ / 2; i < max_bins_; ++i) {
    if (2 * i < max_bins_) continue;
    t_sum_[i] = 0;
    rows_[i] = 0;
    for (std::size_t c = 0; c < n; ++c) {
      min_[i * n + c] = kInf;
      max_[i * n + c] = -kInf;
      sum_[i * n + c] = 0;
      count_[i * n + c] = 0;
    }
  }
  used_ = (used_ + 1) / 2;
  width_ *= 2;
}

double Envelope::min(std::size_t b, std::size_t c) const {
  return count_[b * channels_ + c] ? min_[b * channels_ + c] : kNaN;
}

double Envelope::max(std::size_t b, std::size_t c) const {
  return count_[b * channels_ + c] ? max_[b * channels_ + c] : kNaN;
}

double Envelope::mean(std::size_t b, std::size_t c) const {
  const std::size_t k = count_[b * channels_ + c];
  return k ? sum_[b * channels_ + c] / static_cast<double>(k) : kNaN;
}

std::vector<double> Envelope::running_median(std::size_t c, std::size_t half) const {
  std::vector<double> out(used_, kNaN), window;
  for (std::size_t b = 0; b < used_; ++b) {
    window.clear();
    const std::size_t lo = b >= half ? b - half : 0, hi = std::min(used_, b + half + 1);
    for (std::size_t i = lo; i < hi; ++i)
      if (count_[i * channels_ + c]) window.push_back(mean(i, c));
    if (window.empty() || !count_[b * channels_ + c]) continue;
    const auto mid = window.begin() + static_cast<std::ptrdiff_t>(window.size() / 2);
    std::nth_element(window.begin(), mid, window.end());
    out[b] = *mid;
  }
  return out;
}

}  // namespace playful::sim
