#include "sim/app/run_loop.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "playful/errors.hpp"
#include "playful/params.hpp"

namespace playful::sim {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) {
  if (!g_stop_signal) g_stop_signal = sig;
}

// a simulated time for a message: seconds to the millisecond
std::string time_text(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3f s", t);
  return buf;
}

// simulated times closer than this count as equal (the step sum drifts by rounding)
constexpr double kTimeSlack = 1e-9;

}  // namespace

StopSignals::StopSignals() {
  g_stop_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

int StopSignals::received() { return g_stop_signal; }

std::string format_seconds(double s) {
  char buf[32];
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.1fm", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.2fh", s / 3600);
  return buf;
}

CheckpointSchedule::CheckpointSchedule(std::optional<double> interval, double now) {
  if (!interval) return;
  interval_ = *interval;
  index_ = std::floor(now / interval_ + kTimeSlack) + 1;
}

bool CheckpointSchedule::due(double t) {
  if (!active() || t + kTimeSlack < index_ * interval_) return false;
  while (index_ * interval_ <= t + kTimeSlack) index_ += 1;
  return true;
}

RunLoop::RunLoop(Experiment& e, std::string program, double end_s, CheckpointSchedule checkpoints,
                 std::function<void()> write_checkpoint, bool progress)
    : e_(e),
      program_(std::move(program)),
      end_s_(end_s),
      checkpoints_(checkpoints),
      write_checkpoint_(std::move(write_checkpoint)),
      progress_(progress) {}

Outcome RunLoop::run() {
  const auto start = std::chrono::steady_clock::now();
  auto last_print = start;
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  Outcome out;
  try {
    while (e_.time() + kTimeSlack < end_s_) {
      // a stop signal ends the run; one that checkpoints saves where it stopped
      if (StopSignals::received()) {
        out.status = "interrupted";
        out.code = exit_code::interrupted;
        out.message = std::string("stopped by signal ") +
                      (StopSignals::received() == SIGINT ? "SIGINT" : "SIGTERM");
        if (checkpoints_.active()) write_checkpoint_();
        break;
      }
      e_.step();
      if (checkpoints_.due(e_.time())) write_checkpoint_();
      // the progress line, at most twice a second
      if (progress_ && (e_.control_steps() & 255) == 0) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_print > std::chrono::milliseconds(500)) {
          last_print = now;
          print_progress(elapsed());
        }
      }
    }
  } catch (const physics::DivergenceError& d) {
    // the world's message names the body and the time
    out.status = "diverged";
    out.code = exit_code::diverged;
    out.message = d.what();
  } catch (const NumericalError& d) {
    out.status = "diverged";
    out.code = exit_code::diverged;
    out.message = "t = " + time_text(e_.time()) + ": " + d.what();
  } catch (const std::exception& x) {
    out.status = "failed";
    out.code = exit_code::failed;
    out.message = "t = " + time_text(e_.time()) + ": " + x.what();
  }
  if (progress_) std::fprintf(stderr, "\r%80s\r", "");
  wall_s_ = elapsed();
  return out;
}

void RunLoop::print_progress(double wall_s) const {
  const double factor = e_.time() / std::max(wall_s, 1e-9);
  std::fprintf(stderr, "\r%s: t = %s of %s, %.0fx real time, ETA %s   ", program_.c_str(),
               format_seconds(e_.time()).c_str(), format_seconds(end_s_).c_str(), factor,
               format_seconds((end_s_ - e_.time()) / std::max(factor, 1e-9)).c_str());
}

}  // namespace playful::sim
