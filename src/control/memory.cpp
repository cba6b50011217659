#include "playful/control/memory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "playful/errors.hpp"

namespace playful::control {

void MemoryConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void MemoryConfig::bind(ParamTable& t, const std::string& p) {
  t.flag(p + ".enabled", enabled,
         "keep snapshots (C, h) of windows of high return and replay them when the return falls");
  t.integer(p + ".window", window, {1, 1000000}, "control steps", "control steps per window");
  t.integer(p + ".size", size, {1, 1000}, "snapshots", "snapshots kept at most");
  t.real(p + ".baseline_rate", baseline_rate, Range::positive(1), "-",
         "the return's running mean and variance move this far per window");
  t.integer(p + ".warmup", warmup, {0, 1000000}, "windows",
            "windows judged before the first snapshot is kept");
  t.real(p + ".gain", gain, {0, 1000}, "-",
         "the replay's teaching gain at full confidence, times the controller's epsC");
  t.real(p + ".explore", explore, {0, 1}, "-",
         "the chance of replaying a random snapshot instead of the best valued one");
  t.real(p + ".value_rate", value_rate, {0, 1}, "-",
         "a snapshot's value moves this far towards the return of a window it is replayed in");
}

BehaviourMemory::BehaviourMemory(std::size_t n, std::size_t m, const MemoryConfig& config,
                                 std::uint64_t seed)
    : cfg_(config), n_(n), m_(m), rng_(seed), x_(n), a_(m) {
  cfg_.validate();
  // every slot sized once: keeping a snapshot copies into it
  entries_.resize(static_cast<std::size_t>(cfg_.size));
  for (auto& e : entries_) {
    e.C = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
    e.h = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m));
  }
}

double BehaviourMemory::deviation() const { return std::sqrt(variance_); }

double BehaviourMemory::teach(std::span<const double> x, std::span<double> target) {
  if (x.size() != n_ || target.size() != m_)
    throw std::invalid_argument("memory: teach needs " + std::to_string(n_) + " sensors and " +
                                std::to_string(m_) + " motor targets");
  if (active_ < 0 || gain_ <= 0) return 0;
  // the replayed snapshot's command for these sensors
  const MemoryEntry& e = entries_[static_cast<std::size_t>(active_)];
  for (std::size_t i = 0; i < n_; ++i) x_[static_cast<Eigen::Index>(i)] = x[i];
  a_.noalias() = e.C * x_;
  for (std::size_t i = 0; i < m_; ++i)
    target[i] = std::tanh(a_[static_cast<Eigen::Index>(i)] + e.h[static_cast<Eigen::Index>(i)]);
  return gain_;
}

void BehaviourMemory::add(double reward, const Eigen::MatrixXd& C, const Eigen::VectorXd& h,
                          double time_s) {
  if (C.rows() != static_cast<Eigen::Index>(m_) || C.cols() != static_cast<Eigen::Index>(n_) ||
      h.size() != static_cast<Eigen::Index>(m_))
    throw std::invalid_argument("memory: the controller is not " + std::to_string(m_) + " x " +
                                std::to_string(n_));
  sum_ += reward;
  if (++steps_ < cfg_.window) return;
  // the window's return
  const double ret = sum_ / static_cast<double>(steps_);
  ++windows_;
  // the replay that ran in this window earns its return
  if (active_ >= 0) {
    MemoryEntry& e = entries_[static_cast<std::size_t>(active_)];
    e.value += cfg_.value_rate * (ret - e.value);
    ++e.replays;
    ++replay_windows_;
  }
  active_ = -1;
  gain_ = 0;
  // judged against the baseline before it moves: keep a paying window, replay after a poor one
  if (windows_ > cfg_.warmup) {
    const double sigma = deviation();
    if (ret > baseline_ + sigma)
      keep(C, h, ret, time_s);
    else if (ret < baseline_ && count_ > 0)
      choose_replay();
  }
  // the running mean and variance of the return
  if (windows_ == 1) {
    baseline_ = ret;
  } else {
    const double d = ret - baseline_;
    baseline_ += cfg_.baseline_rate * d;
    variance_ = (1 - cfg_.baseline_rate) * (variance_ + cfg_.baseline_rate * d * d);
  }
  sum_ = 0;
  steps_ = 0;
  window_start_ = time_s;
}

void BehaviourMemory::keep(const Eigen::MatrixXd& C, const Eigen::VectorXd& h, double ret,
                           double end_s) {
  // a free slot, else the lowest valued snapshot if this window beats it
  std::size_t slot = count_;
  if (count_ == entries_.size()) {
    slot = 0;
    for (std::size_t k = 1; k < count_; ++k)
      if (entries_[k].value < entries_[slot].value) slot = k;
    if (entries_[slot].value >= ret) return;
  } else {
    ++count_;
  }
  MemoryEntry& e = entries_[slot];
  e.C = C;
  e.h = h;
  e.stored_return = ret;
  e.value = ret;
  e.start_s = window_start_;
  e.end_s = end_s;
  e.replays = 0;
  ++kept_;
}

void BehaviourMemory::choose_replay() {
  // epsilon-greedy over the values: uniform numbers from the top 53 bits, the same everywhere
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  std::size_t k = 0;
  if (u < cfg_.explore) {
    k = static_cast<std::size_t>(rng_() % count_);
  } else {
    for (std::size_t i = 1; i < count_; ++i)
      if (entries_[i].value > entries_[k].value) k = i;
  }
  // the gain grows with how far the snapshot's value stands above the baseline, in deviations
  const double sigma = deviation();
  const double confidence =
      sigma > 0 ? std::clamp((entries_[k].value - baseline_) / sigma, 0.0, 1.0) : 0.0;
  gain_ = cfg_.gain * confidence;
  if (gain_ > 0) active_ = static_cast<int>(k);
}

MemoryState BehaviourMemory::state() const {
  MemoryState s;
  auto& v = s.numbers;
  v = {sum_,
       static_cast<double>(steps_),
       window_start_,
       baseline_,
       variance_,
       static_cast<double>(windows_),
       static_cast<double>(replay_windows_),
       static_cast<double>(kept_),
       static_cast<double>(active_),
       gain_,
       static_cast<double>(count_)};
  for (std::size_t k = 0; k < count_; ++k) {
    const MemoryEntry& e = entries_[k];
    v.insert(v.end(),
             {e.stored_return, e.value, e.start_s, e.end_s, static_cast<double>(e.replays)});
    v.insert(v.end(), e.C.data(), e.C.data() + e.C.size());
    v.insert(v.end(), e.h.data(), e.h.data() + e.h.size());
  }
  std::ostringstream rng;
  rng << rng_;
  s.rng = rng.str();
  return s;
}

void BehaviourMemory::restore(const MemoryState& s) {
  const auto& v = s.numbers;
  const std::size_t head = 11, per_entry = 5 + m_ * n_ + m_;
  auto bad = [](const std::string& what) { throw InputError("memory state: " + what); };
  if (v.size() < head) bad("too few numbers");
  for (double d : v)
    if (!std::isfinite(d)) bad("a value that is not finite");
  const auto count = static_cast<std::size_t>(v[10]);
  if (v[10] != static_cast<double>(count) || count > entries_.size() ||
      v.size() != head + count * per_entry)
    bad(std::to_string(v.size()) + " numbers do not fit " + std::to_string(entries_.size()) +
        " snapshots of " + std::to_string(m_) + " x " + std::to_string(n_));
  const int active = static_cast<int>(v[8]);
  if (active < -1 || active >= static_cast<int>(count)) bad("replays a snapshot it does not have");
  std::istringstream rng(s.rng);
  std::mt19937_64 g;
  rng >> g;
  if (rng.fail()) bad("the generator's state is malformed");
  // the numbers in the order state() wrote them
  rng_ = g;
  sum_ = v[0];
  steps_ = static_cast<long>(v[1]);
  window_start_ = v[2];
  baseline_ = v[3];
  variance_ = v[4];
  windows_ = static_cast<long>(v[5]);
  replay_windows_ = static_cast<long>(v[6]);
  kept_ = static_cast<long>(v[7]);
  active_ = active;
  gain_ = v[9];
  count_ = count;
  const double* p = v.data() + head;
  for (std::size_t k = 0; k < count_; ++k) {
    MemoryEntry& e = entries_[k];
    e.stored_return = p[0];
    e.value = p[1];
    e.start_s = p[2];
    e.end_s = p[3];
    e.replays = static_cast<long>(p[4]);
    p += 5;
    std::copy(p, p + e.C.size(), e.C.data());
    p += e.C.size();
    std::copy(p, p + e.h.size(), e.h.data());
    p += e.h.size();
  }
}

}  // namespace playful::control
