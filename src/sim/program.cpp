#include "playful/sim/program.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "frames.hpp"
#include "playful/sim/recorder.hpp"
#include "plots.hpp"

namespace playful::sim {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// installs the SIGINT/SIGTERM handlers for the length of a run, restores the old ones after
class SignalGuard {
 public:
  SignalGuard() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

// writes metric values into a JSON object
class JsonSink : public MetricsSink {
 public:
  explicit JsonSink(nlohmann::json& j) : j_(j) {}
  void number(const std::string& name, std::optional<double> v) override {
    j_[name] = v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
  }
  void numbers(const std::string& name, std::span<const std::optional<double>> vs) override {
    auto a = nlohmann::json::array();
    for (const auto& v : vs)
      a.push_back(v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr));
    j_[name] = a;
  }

 private:
  nlohmann::json& j_;
};

// the parameter values as typed JSON
nlohmann::json params_json(const ParamTable& table) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& p : table.params()) {
    const std::string v = p.get();
    if (p.type == "real")
      j[p.name] = parse_real(v, p.name);
    else if (p.type == "int")
      j[p.name] = parse_int(v, p.name);
    else if (p.type == "bool")
      j[p.name] = parse_bool(v, p.name);
    else
      j[p.name] = v;
  }
  return j;
}

// the output folder must be a folder or creatable under a writable one
void check_output_folder(const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (out.empty()) throw InputError("--out: empty path");
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec))
      throw InputError("--out '" + out.string() + "': exists and is not a folder");
    if (access(out.c_str(), W_OK) != 0)
      throw InputError("--out '" + out.string() + "': folder is not writable");
    return;
  }
  auto parent = fs::absolute(out, ec).parent_path();
  while (!parent.empty() && !fs::exists(parent, ec)) parent = parent.parent_path();
  if (parent.empty() || !fs::is_directory(parent, ec))
    throw InputError("--out '" + out.string() + "': '" + parent.string() +
                     "' is in the way and is not a folder");
  if (access(parent.c_str(), W_OK) != 0)
    throw InputError("--out '" + out.string() + "': '" + parent.string() + "' is not writable");
}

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

}  // namespace

double parse_duration(const std::string& text, double control_period, const std::string& what) {
  // split the number from its unit
  std::size_t i = 0;
  while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.' ||
                             text[i] == 'e' || text[i] == 'E' || text[i] == '+' || text[i] == '-'))
    ++i;
  // a trailing 'e' belongs to no exponent (e.g. "5e" is malformed anyway)
  const std::string number = text.substr(0, i), unit = text.substr(i);
  double v = 0;
  try {
    v = parse_real(number, what);
  } catch (const InputError&) {
    throw InputError(what + ": '" + text + "' is not a duration (e.g. 90s, 10m, 1h, 5000steps)");
  }
  if (v < 0) throw InputError(what + ": '" + text + "' is negative");
  double seconds = 0;
  if (unit.empty() || unit == "s")
    seconds = v;
  else if (unit == "m" || unit == "min")
    seconds = v * 60;
  else if (unit == "h")
    seconds = v * 3600;
  else if (unit == "steps")
    seconds = v * control_period;
  else
    throw InputError(what + ": '" + text + "' has an unknown unit '" + unit +
                     "' (use s, m, h or steps)");
  if (!std::isfinite(seconds) || seconds > 1e8)
    throw InputError(what + ": '" + text + "' is too long");
  return seconds;
}

std::pair<int, int> parse_size(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) throw InputError("--size: '" + text + "' is not WxH (e.g. 640x480)");
  long long w = 0, h = 0;
  try {
    w = parse_int(text.substr(0, x), "--size");
    h = parse_int(text.substr(x + 1), "--size");
  } catch (const InputError&) {
    throw InputError("--size: '" + text + "' is not WxH (e.g. 640x480)");
  }
  if (w < 16 || h < 16 || w > 8192 || h > 8192)
    throw InputError("--size: '" + text + "' is out of range (16..8192 each)");
  return {static_cast<int>(w), static_cast<int>(h)};
}

Program::Program(std::string name, std::string description, std::string default_simtime)
    : name_(std::move(name)),
      description_(std::move(description)),
      default_simtime_(std::move(default_simtime)) {}

int Program::main(int argc, char** argv, const std::function<int(Run&)>& body) {
  // the renderer's and the metrics' parameters are bound last so that a program can change their
  // defaults first
  if (!render_bound_) {
    render_.bind(params_, "render");
    camera_.bind(params_, "camera");
    video_.bind(params_, "video");
    metrics_.bind(params_, "metrics");
    render_bound_ = true;
  }
  RunOptions opts;
  opts.simtime = default_simtime_;
  opts.out = std::filesystem::path("out") / name_;
  std::vector<std::string> sets;
  std::string seed_text = "1", size_text = "640x480", out_text = opts.out.string();
  bool list_params = false;

  // the shared command line
  CLI::App app(description_, name_);
  app.add_option("--simtime", opts.simtime, "simulated duration: 90s, 10m, 1h or 5000steps")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--seed", seed_text, "random seed (0 .. 2^64-1)")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--out", out_text, "output folder")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--set", sets, "KEY=VALUE: set a parameter (repeatable; see --params)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--params", list_params,
               "list every parameter with default, range, unit, description");
  app.add_flag("--frames", opts.frames, "write frames/frame_%06d.png");
  app.add_flag("--video", opts.video, "write video.mp4 (needs the ffmpeg program)");
  app.add_option("--fps", opts.fps, "frames per simulated second")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--size", size_text, "frame size WxH")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--record-interval", opts.record_interval,
                 "simulated seconds between rows of series.csv (0: every control step)")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_flag("--quiet", opts.quiet, "no progress line and no closing line");
  bool no_plots = false;
  app.add_flag("--no-plots", no_plots, "do not write plot.gp nor run gnuplot");
  app.add_option("--checkpoint-every", opts.checkpoint_every,
                 "write checkpoint.json every so much simulated time (a duration as for --simtime)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  std::string resume_text;
  app.add_option("--resume", resume_text,
                 "continue the run saved in this checkpoint.json to --simtime (same program, "
                 "--seed and --set)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "error: " << e.what() << "\n";
    return exit_code::bad_input;
  }

  try {
    // validate the shared options
    if (!seed_text.empty() && seed_text[0] == '-')
      throw InputError("--seed: '" + seed_text + "' is negative");
    auto [seed_end, seed_ec] =
        std::from_chars(seed_text.data(), seed_text.data() + seed_text.size(), opts.seed);
    if (seed_text.empty() || seed_ec != std::errc() ||
        seed_end != seed_text.data() + seed_text.size())
      throw InputError("--seed: '" + seed_text + "' is not an integer in 0 .. 2^64-1");
    if (!(opts.fps > 0 && opts.fps <= 1000))
      throw InputError("--fps: " + format_real(opts.fps) + " is out of range (0, 1000]");
    if (!(opts.record_interval >= 0 && opts.record_interval <= 1e6))
      throw InputError("--record-interval: " + format_real(opts.record_interval) +
                       " is out of range [0, 1e6]");
    opts.out = out_text;
    opts.plots = !no_plots;
    for (const auto& s : sets) params_.set_assignment(s);
    // --size wins over render.width and render.height
    if (app.count("--size") > 0) std::tie(render_.width, render_.height) = parse_size(size_text);
    opts.width = render_.width;
    opts.height = render_.height;
    if (list_params) {
      std::cout << params_.listing();
      return exit_code::ok;
    }
    parse_duration(opts.simtime, 0.01);
    if (app.count("--checkpoint-every") > 0 &&
        !(parse_duration(opts.checkpoint_every, 0.01, "--checkpoint-every") > 0))
      throw InputError("--checkpoint-every: '" + opts.checkpoint_every +
                       "' is not a positive duration");
    if (opts.video && (opts.width % 2 || opts.height % 2))
      throw InputError("--size: " + std::to_string(opts.width) + "x" + std::to_string(opts.height) +
                       " must be even in both directions for --video");
    check_output_folder(opts.out);
    // a checkpoint to resume must be readable and from this program with these parameters
    std::optional<Checkpoint> resume;
    if (app.count("--resume") > 0) {
      if (resume_text.empty()) throw InputError("--resume: empty path");
      opts.resume = resume_text;
      resume = read_checkpoint(opts.resume);
      check_checkpoint_run(*resume, name_, opts.seed, params_, resume_text);
    }

    // every parameter against its declaration and the checks across members
    params_.validate();
    Run run(name_, opts, params_, render_, camera_, video_, metrics_);
    run.resume_ = std::move(resume);
    return body(run);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_code::bad_input;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_code::failed;
  }
}

double Run::simtime(double control_period) const {
  return parse_duration(opts_.simtime, control_period);
}

int Run::write_outputs(const std::vector<std::string>& columns,
                       const std::vector<std::vector<double>>& rows, double simulated_s,
                       std::uint64_t steps, double wall_s,
                       const std::function<void(MetricsSink&)>& metrics,
                       const std::string& plot_script) {
  namespace fs = std::filesystem;
  fs::create_directories(opts_.out);
  // the table
  std::string csv;
  for (std::size_t i = 0; i < columns.size(); ++i) csv += (i ? "," : "") + columns[i];
  csv += '\n';
  char buf[32];
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      auto [p, ec] = std::to_chars(buf, buf + sizeof buf, row[i], std::chars_format::general, 9);
      (void)ec;
      if (i) csv += ',';
      csv.append(buf, p);
    }
    csv += '\n';
  }
  write_file_atomically(opts_.out / "series.csv", csv);
  // the summary
  nlohmann::json summary;
  summary["program"] = program_;
  summary["status"] = "ok";
  summary["exit_code"] = 0;
  summary["seed"] = opts_.seed;
  summary["simulated_s"] = simulated_s;
  summary["wall_s"] = wall_s;
  summary["realtime_factor"] = wall_s > 0 ? simulated_s / wall_s : 0.0;
  summary["control_steps"] = steps;
  summary["options"] = {{"simtime", opts_.simtime}};
  summary["parameters"] = params_json(params_);
  nlohmann::json m = nlohmann::json::object();
  JsonSink sink(m);
  if (metrics) metrics(sink);
  for (auto& f : metric_functions_) f(sink);
  summary["metrics"] = m;
  write_file_atomically(opts_.out / "summary.json", summary.dump(2) + "\n");
  // the plots
  if (opts_.plots) {
    write_file_atomically(opts_.out / "plot.gp", plot_script);
    const auto gnuplot = find_program("gnuplot");
    if (!gnuplot.empty()) run_program(gnuplot, {"plot.gp"}, opts_.out);
  }
  if (!opts_.quiet)
    std::printf("%s: %s simulated in %.2f s, status ok, outputs in %s\n", program_.c_str(),
                format_seconds(simulated_s).c_str(), wall_s, opts_.out.string().c_str());
  return exit_code::ok;
}

int Run::execute(Experiment& e) {
  namespace fs = std::filesystem;
  const double simtime = parse_duration(opts_.simtime, e.control_period());
  const double checkpoint_every =
      opts_.checkpoint_every.empty()
          ? 0.0
          : parse_duration(opts_.checkpoint_every, e.control_period(), "--checkpoint-every");
  // a resumed run restores everything before it writes anything
  if (resume_) restore_checkpoint(*resume_, e, opts_.resume.string());
  fs::create_directories(opts_.out);

  // observers: the series, the standard metrics, the program's metrics, the frames
  SeriesRecorder series(e, opts_.out / "series.csv", opts_.record_interval);
  if (resume_) series.set_next_time(resume_->next_record);
  StandardMetrics standard(e, metrics_config_);
  e.add_observer(series);
  e.add_observer(standard);
  for (auto* m : metrics_) e.add_observer(*m);
  std::unique_ptr<FrameObserver> frames;
  if (opts_.frames || opts_.video) {
    frames = std::make_unique<FrameObserver>(e, opts_, render_, camera_, video_);
    e.add_observer(*frames);
  }

  // the loop, with a progress line on a terminal
  const bool progress = !opts_.quiet && isatty(STDERR_FILENO);
  const auto wall_start = std::chrono::steady_clock::now();
  auto last_print = wall_start;
  std::string status = "ok", message;
  int code = exit_code::ok;
  SignalGuard signals;
  // the first row; a resumed run writes it only where the saved run wrote one
  if (!resume_ || resume_->row_at_checkpoint) series.record(e);
  // checkpoints at whole multiples of the interval, counted so that no rounding accumulates
  double checkpoint_index =
      checkpoint_every > 0 ? std::floor(e.time() / checkpoint_every + 1e-9) + 1 : 0;
  auto write_checkpoint = [&] {
    const auto c = capture_checkpoint(e, program_, opts_.seed, params_, series.next_time(),
                                      series.last_row_time() == e.time());
    write_file_atomically(opts_.out / "checkpoint.json", checkpoint_json(c));
  };
  try {
    while (e.time() + 1e-9 < simtime) {
      if (g_stop_signal) {
        status = "interrupted";
        message =
            std::string("stopped by signal ") + (g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM");
        code = exit_code::interrupted;
        // a run that checkpoints saves where it stopped, so that it can be resumed from there
        if (checkpoint_every > 0) write_checkpoint();
        break;
      }
      e.step();
      if (checkpoint_every > 0 && e.time() + 1e-9 >= checkpoint_index * checkpoint_every) {
        write_checkpoint();
        while (checkpoint_index * checkpoint_every <= e.time() + 1e-9) checkpoint_index += 1;
      }
      if (progress && (e.control_steps() & 255) == 0) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_print > std::chrono::milliseconds(500)) {
          last_print = now;
          const double wall = std::chrono::duration<double>(now - wall_start).count();
          const double factor = e.time() / std::max(wall, 1e-9);
          std::fprintf(stderr, "\r%s: t = %s of %s, %.0fx real time, ETA %s   ", program_.c_str(),
                       format_seconds(e.time()).c_str(), format_seconds(simtime).c_str(), factor,
                       format_seconds((simtime - e.time()) / std::max(factor, 1e-9)).c_str());
        }
      }
    }
  } catch (const physics::DivergenceError& d) {
    status = "diverged";
    message = d.what();
    code = exit_code::diverged;
  } catch (const std::domain_error& d) {
    status = "diverged";
    message = std::string("t = ") + format_real(e.time()) + " s: " + d.what();
    code = exit_code::diverged;
  } catch (const std::exception& x) {
    status = "failed";
    message = std::string("t = ") + format_real(e.time()) + " s: " + x.what();
    code = exit_code::failed;
  }
  if (progress) std::fprintf(stderr, "\r%80s\r", "");
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  e.clear_observers();

  // close the outputs: series, frames, summary, plots
  series.finish();
  if (frames) {
    try {
      frames->finish();
    } catch (const std::exception& ex) {
      if (code == exit_code::ok) {
        status = "failed";
        code = exit_code::failed;
      }
      message += (message.empty() ? "" : "; ") + std::string(ex.what());
    }
  }
  nlohmann::json summary;
  summary["program"] = program_;
  summary["status"] = status;
  summary["exit_code"] = code;
  if (!message.empty()) summary["message"] = message;
  summary["seed"] = opts_.seed;
  summary["simulated_s"] = e.time();
  summary["requested_s"] = simtime;
  summary["wall_s"] = wall;
  summary["realtime_factor"] = wall > 0 ? e.time() / wall : 0.0;
  summary["physics_steps"] = e.world().steps();
  summary["control_steps"] = e.control_steps();
  summary["robot"] = {{"name", e.robot().name()},
                      {"sensors", e.robot().sensor_names()},
                      {"motors", e.robot().motor_names()},
                      {"mass_kg", e.robot().mass()},
                      {"dof", e.robot().dof()}};
  summary["arena"] = e.arena() ? e.arena()->name() : "none";
  if (resume_)
    summary["resumed"] = {{"checkpoint", opts_.resume.string()},
                          {"from_s", resume_->world.time},
                          {"note", "metrics cover the resumed part only"}};
  summary["options"] = {{"simtime", opts_.simtime},
                        {"record_interval", opts_.record_interval},
                        {"frames", opts_.frames},
                        {"video", opts_.video},
                        {"fps", opts_.fps},
                        {"size", std::to_string(opts_.width) + "x" + std::to_string(opts_.height)},
                        {"checkpoint_every", opts_.checkpoint_every}};
  summary["parameters"] = params_json(params_);
  nlohmann::json metrics = nlohmann::json::object();
  JsonSink sink(metrics);
  standard.report(sink);
  for (auto* m : metrics_) m->report(sink);
  for (auto& f : metric_functions_) f(sink);
  summary["metrics"] = metrics;
  write_file_atomically(opts_.out / "summary.json", summary.dump(2) + "\n");
  if (opts_.plots)
    write_plots(opts_.out, series.columns(), e.robot().sensor_count(), e.robot().motor_count(),
                e.arena());

  if (!opts_.quiet) {
    std::printf("%s: %s simulated in %.2f s (%.0fx real time), status %s, outputs in %s\n",
                program_.c_str(), format_seconds(e.time()).c_str(), wall,
                wall > 0 ? e.time() / wall : 0.0, status.c_str(), opts_.out.string().c_str());
  }
  if (code != exit_code::ok) std::fprintf(stderr, "error: %s\n", message.c_str());
  return code;
}

}  // namespace playful::sim
