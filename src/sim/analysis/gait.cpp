// gait.cpp: the gait read from the touch-downs of four or six feet: the stride, each foot's
// phase after the front left's, the pattern they fit.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "playful/sim/analysis/legged.hpp"

namespace playful::sim {

namespace {

// the distance between two phases on the unit circle, cycles (0 .. 0.5)
double phase_distance(double a, double b) {
  const double d = std::abs(a - b) - std::floor(std::abs(a - b));
  return std::min(d, 1 - d);
}

// the median of a few values (the footfalls' intervals), sorted in place
double median_in_place(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

}  // namespace

namespace {

// the first of the six-legged patterns the phases (front right, middle left, middle right, hind
// left, hind right after front left) fit, or null
const char* six_legged(const Gait& g, double tol) {
  const auto near = [tol](double phase, double target) {
    return phase_distance(phase, target) <= tol;
  };
  // tripod: front left, middle right, hind left at 0; front right, middle left, hind right at .5
  const double tripod[5] = {0.5, 0.5, 0, 0, 0.5};
  bool fits = true;
  for (std::size_t i = 0; i < 5; ++i) fits = fits && near(g.phase[i], tripod[i]);
  if (fits) return "tripod";
  // every foot's phase as the nearest third and sixth of the cycle (front left at 0)
  int third[6] = {0, 0, 0, 0, 0, 0}, sixth[6] = {0, 0, 0, 0, 0, 0};
  bool thirds = true, sixths = true;
  for (std::size_t f = 1; f < 6; ++f) {
    const double p = g.phase[f - 1];
    third[f] = static_cast<int>(std::lround(p * 3)) % 3;
    sixth[f] = static_cast<int>(std::lround(p * 6)) % 6;
    thirds = thirds && near(p, third[f] / 3.0);
    sixths = sixths && near(p, sixth[f] / 6.0);
  }
  // tetrapod: each third held by one left (even) and one right (odd) foot
  if (thirds) {
    int left[3] = {0, 0, 0}, right[3] = {0, 0, 0};
    for (std::size_t f = 0; f < 6; ++f) ++(f % 2 == 0 ? left : right)[third[f]];
    const auto one = [](int c) { return c == 1; };
    if (std::all_of(left, left + 3, one) && std::all_of(right, right + 3, one)) return "tetrapod";
  }
  // wave: one foot at a time, every sixth taken once
  if (sixths) {
    bool seen[6] = {false, false, false, false, false, false};
    for (int k : sixth) seen[k] = true;
    if (std::all_of(seen, seen + 6, [](bool b) { return b; })) return "wave";
  }
  return nullptr;
}

}  // namespace

Gait read_gait(const Footfalls& feet, const LeggedModesConfig& cfg) {
  Gait g;
  const std::size_t count = feet.feet == 6 ? 6 : 4;
  const auto& lead = feet.touchdowns[0];
  if (lead.size() < 3) return g;

  // the stride: the front left foot's median touch-down interval
  thread_local std::vector<double> intervals;
  intervals.clear();
  for (std::size_t i = 1; i < lead.size(); ++i) intervals.push_back(lead[i] - lead[i - 1]);
  const double stride = median_in_place(intervals);
  if (stride <= 0 || stride > cfg.max_stride) return g;
  g.stride_s = stride;

  // each other foot's circular mean phase after the latest front left touch-down before it, in
  // that touch-down's cycle
  for (std::size_t f = 1; f < count; ++f) {
    double sx = 0, sy = 0;
    int n = 0;
    for (double t : feet.touchdowns[f]) {
      const auto after = std::upper_bound(lead.begin(), lead.end(), t);
      if (after == lead.begin()) continue;
      // the phase within the front left's own cycle around it (the median one after the last)
      const double cycle = after != lead.end() ? *after - *(after - 1) : stride;
      const double phi = (t - *(after - 1)) / cycle;
      sx += std::cos(2 * std::numbers::pi * phi);
      sy += std::sin(2 * std::numbers::pi * phi);
      ++n;
    }
    if (n == 0) return g;
    g.lock += std::hypot(sx, sy) / n / static_cast<double>(count - 1);
    double mean = std::atan2(sy, sx) / (2 * std::numbers::pi);
    g.phase[f - 1] = mean < 0 ? mean + 1 : mean;
  }
  if (count == 6) {
    g.label = six_legged(g, cfg.phase_tolerance);
    return g;
  }

  // the first four-legged pattern all three phases fit
  const auto fits = [&](double fr, double hl, double hr) {
    const double tol = cfg.phase_tolerance;
    return phase_distance(g.phase[0], fr) <= tol && phase_distance(g.phase[1], hl) <= tol &&
           phase_distance(g.phase[2], hr) <= tol;
  };
  if (fits(0, 0, 0) && feet.flight > 0) {
    g.label = "pronk";
  } else if (fits(0, 0.5, 0.5)) {
    g.label = "bound";
  } else if (fits(0.5, 0.5, 0)) {
    g.label = "trot";
  } else if (fits(0.5, 0, 0.5)) {
    g.label = "pace";
  } else {
    // walk: the three quarter phases, one foot each, every foot down most of the time
    const double q[3] = {0.25, 0.5, 0.75};
    int perm[3] = {0, 1, 2};
    bool walk = false;
    do {
      walk = walk || fits(q[perm[0]], q[perm[1]], q[perm[2]]);
    } while (std::next_permutation(perm, perm + 3));
    const bool duty = std::all_of(feet.duty.begin(), feet.duty.begin() + 4,
                                  [&](double d) { return d > cfg.walk_duty; });
    if (walk && duty) g.label = "walk";
  }
  return g;
}

}  // namespace playful::sim
