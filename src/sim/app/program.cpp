// program.cpp: the shared command line. Parses and checks every flag and parameter before
// anything is written, creates the output folder, then hands a Run to the program's body.
#include "playful/sim/app/program.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <csignal>
#include <iostream>

#include "playful/sim/output/replay.hpp"
#include "sim/app/run_folder.hpp"

namespace playful::sim {

namespace {

// simulated seconds between rows of series.csv that --record-interval takes (0: every step)
constexpr Range kRecordInterval{0, 1e6};

// the flags as text, before they are checked
struct Flags {
  std::vector<std::string> sets;
  std::string simtime, seed = "1", size = "640x480", out, checkpoint_every, resume;
  std::string series_format = "csv";
  bool list_params = false, no_plots = false;
};

// the shared command line of every program
void add_flags(CLI::App& app, Flags& f, RunOptions& o) {
  // an option that takes a value; given twice, the last one counts
  auto value = [&app](const std::string& name, auto& target, const std::string& what) {
    return app.add_option(name, target, what)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  };
  value("--simtime", f.simtime, "simulated duration: 90s, 10m, 1h or 5000steps")
      ->capture_default_str();
  value("--seed", f.seed, "random seed (0 .. 2^64-1)")->capture_default_str();
  value("--out", f.out, "output folder")->capture_default_str();
  app.add_option("--set", f.sets, "KEY=VALUE: set a parameter (repeatable; see --params)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--params", f.list_params,
               "list every parameter with its value, default, range, unit and description");
  app.add_flag("--frames", o.frames, "write frames/frame_%06d.png");
  app.add_flag("--video", o.video, "write video.mp4 (needs the ffmpeg program)");
  app.add_flag("--overlay", o.overlay,
               "draw the brain panel (C, sensors, motors, E, feedback, mode) beside the view in "
               "the frames and the video (overlay.*; needs --frames or --video)");
  value("--fps", o.fps, "frames per simulated second")->capture_default_str();
  value("--size", f.size, "frame size WxH (sets render.width and render.height)")
      ->capture_default_str();
  value("--record-interval", o.record_interval,
        "simulated seconds between rows of series.csv (0: every control step)")
      ->capture_default_str();
  value("--series-format", f.series_format, "csv, or csv.gz: series.csv.gz, gzip-compressed")
      ->capture_default_str();
  app.add_flag("--replay", o.replay,
               "write replay/: poses, series and brain matrices, with a page to watch them "
               "(docs/viewer.md)");
  value("--replay-fps", o.replay_fps, "replay frames per simulated second (with --replay)")
      ->capture_default_str();
  app.add_flag("--quiet", o.quiet, "no progress line and no closing line");
  app.add_flag("--no-plots", f.no_plots, "do not write plot.gp nor run gnuplot");
  value("--checkpoint-every", f.checkpoint_every,
        "write checkpoint.json every so much simulated time (a duration as for --simtime)");
  value("--resume", f.resume,
        "continue the run saved in this checkpoint.json to --simtime (same program, --seed and "
        "--set)");
  value("--plot-timeout", o.plot_timeout,
        "seconds gnuplot may take to draw the plots before it is stopped")
      ->capture_default_str();
}

// the flags a program without a physics world has nothing to do with
constexpr const char* kWorldFlags[] = {
    "--frames", "--video",      "--overlay",         "--replay",           "--size",
    "--fps",    "--replay-fps", "--record-interval", "--checkpoint-every", "--resume"};

// the seconds gnuplot may take: positive, at most a day
constexpr Range kPlotTimeout = Range::positive(86400);

// a seed is a whole number in 0 .. 2^64-1
std::uint64_t parse_seed(const std::string& text) {
  std::uint64_t seed = 0;
  if (!text.empty() && text[0] == '-') throw InputError("--seed: '" + text + "' is negative");
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw InputError("--seed: '" + text + "' is not an integer in 0 .. 2^64-1");
  return seed;
}

// the output folder must be a folder or creatable under a writable one
void check_output_folder(const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (out.empty()) throw InputError("--out: empty path");
  const std::string head = "--out '" + out.string() + "': ";
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec)) throw InputError(head + "exists and is not a folder");
    if (access(out.c_str(), W_OK) != 0) throw InputError(head + "folder is not writable");
    return;
  }
  auto parent = fs::absolute(out, ec).parent_path();
  while (!parent.empty() && !fs::exists(parent, ec)) parent = parent.parent_path();
  if (parent.empty() || !fs::is_directory(parent, ec))
    throw InputError(head + "'" + parent.string() + "' is in the way and is not a folder");
  if (access(parent.c_str(), W_OK) != 0)
    throw InputError(head + "'" + parent.string() + "' is not writable");
}

// the output folder, made for a run and locked while it runs (a second run into it is refused);
// removed again, when still empty, if the run's body turns out to have bad input (nothing
// written)
class OutputFolder {
 public:
  explicit OutputFolder(const std::filesystem::path& out) {
    namespace fs = std::filesystem;
    check_output_folder(out);
    // the levels this makes, deepest first, to take back
    std::error_code ec;
    for (auto p = fs::absolute(out, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path())
      made_.push_back(p);
    if (!fs::create_directories(out, ec) && ec)
      throw InputError("--out '" + out.string() + "': cannot create folder (" + ec.message() + ")");
    lock_existed_ = fs::exists(out / kRunLockName, ec);
    lock_.emplace(out);
  }
  void take_back() {
    std::error_code ec;
    if (!lock_existed_) lock_->remove();
    for (const auto& p : made_)
      if (!std::filesystem::remove(p, ec)) break;
  }

 private:
  std::vector<std::filesystem::path> made_;
  bool lock_existed_ = false;
  std::optional<RunLock> lock_;
};

}  // namespace

std::pair<int, int> parse_size(const std::string& text) {
  const auto x = text.find('x');
  const std::string bad = "--size: '" + text + "' is not WxH (e.g. 640x480)";
  if (x == std::string::npos) throw InputError(bad);
  long long w = 0, h = 0;
  try {
    w = parse_int(text.substr(0, x), "--size");
    h = parse_int(text.substr(x + 1), "--size");
  } catch (const InputError&) {
    throw InputError(bad);
  }
  if (w < 1 || h < 1 || w > 1000000 || h > 1000000) throw InputError(bad);
  return {static_cast<int>(w), static_cast<int>(h)};
}

Program::Program(std::string name, std::string description, std::string default_simtime)
    : name_(std::move(name)),
      description_(std::move(description)),
      default_simtime_(std::move(default_simtime)) {}

void Program::bind_shared() {
  if (render_bound_) return;
  render_bound_ = true;
  metrics_.bind(params_, "metrics");
  if (worldless_) return;
  render_.bind(params_, "render");
  camera_.bind(params_, "camera");
  video_.bind(params_, "video");
  overlay_.bind(params_, "overlay");
  modes_.bind(params_, "modes");
  mode_rules_->bind(params_, "modes");
  // the jump, rear and hop thresholds and the stamper's rocks moved under modes
  for (const char* k : {"jump_min_air", "jump_speed", "rear_min", "rear_pitch", "hop_period"})
    params_.renamed(std::string("legged.") + k, std::string("modes.legged.") + k);
  for (const char* k : {"rock_angle", "min_air"})
    params_.renamed(std::string("rocking.") + k, std::string("modes.rocking.") + k);
}

int Program::main(int argc, char** argv, const std::function<int(Run&)>& body) {
  // bad input is one line on stderr and exit 2; any other failure before the run exit 4
  try {
    return execute(argc, argv, body);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_code::bad_input;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_code::failed;
  }
}

int Program::execute(int argc, char** argv, const std::function<int(Run&)>& body) {
  const auto started = std::chrono::steady_clock::now();
  // a file grown past the size limit (ulimit -f) is a failed write, reported, not a kill
  std::signal(SIGXFSZ, SIG_IGN);
  // the renderer's and the metrics' parameters are bound last so that a program can change their
  // defaults first
  bind_shared();
  RunOptions opts;
  Flags flags;
  flags.simtime = default_simtime_;
  flags.out = (std::filesystem::path("out") / name_).string();
  CLI::App app(description_, name_);
  add_flags(app, flags, opts);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    throw InputError(e.what());
  }

  // the shared options
  opts.seed = parse_seed(flags.seed);
  opts.simtime = Duration::parse(flags.simtime);
  if (app.count("--checkpoint-every") > 0) {
    opts.checkpoint_every = Duration::parse(flags.checkpoint_every, "--checkpoint-every");
    if (opts.checkpoint_every->seconds(1.0) <= 0)
      throw InputError("--checkpoint-every: '" + flags.checkpoint_every +
                       "' is not a positive duration");
  }
  if (!render::kFrameRate.contains(opts.fps))
    throw InputError("--fps: " + format_real(opts.fps) + " is out of range " +
                     render::kFrameRate.text());
  if (!kReplayFrameRate.contains(opts.replay_fps))
    throw InputError("--replay-fps: " + format_real(opts.replay_fps) + " is out of range " +
                     kReplayFrameRate.text());
  if (!kPlotTimeout.contains(opts.plot_timeout))
    throw InputError("--plot-timeout: " + format_real(opts.plot_timeout) + " is out of range " +
                     kPlotTimeout.text());
  if (worldless_)
    for (const char* flag : kWorldFlags)
      if (app.count(flag) > 0)
        throw InputError(std::string(flag) + ": " + name_ +
                         " has no physics world, so nothing to draw, replay or checkpoint");
  if (!kRecordInterval.contains(opts.record_interval))
    throw InputError("--record-interval: " + format_real(opts.record_interval) +
                     " is out of range " + kRecordInterval.text());
  const auto format = parse_series_format(flags.series_format);
  if (!format)
    throw InputError("--series-format: '" + flags.series_format + "' is not one of csv|csv.gz");
  opts.series_format = *format;
  opts.out = flags.out;
  opts.plots = !flags.no_plots;

  // the parameters: --set, then --size into render.width and render.height, then every
  // value against its declaration and the checks across members
  for (const auto& s : flags.sets) params_.set_assignment(s);
  if (app.count("--size") > 0) {
    const auto [w, h] = parse_size(flags.size);
    try {
      params_.set("render.width", std::to_string(w));
      params_.set("render.height", std::to_string(h));
    } catch (const InputError& e) {
      throw InputError("--size: '" + flags.size + "': " + e.what());
    }
  }
  params_.validate();
  if (flags.list_params) {
    std::cout << params_.listing();
    return exit_code::ok;
  }
  opts.width = render_.width;
  opts.height = render_.height;
  if (opts.video)
    render::check_even_size(opts.width, opts.height,
                            app.count("--size") > 0 ? "--size" : "render.width x render.height");
  // the panel is drawn into frames: alone it would make nothing
  if (opts.overlay && !opts.frames && !opts.video)
    throw InputError("--overlay: draws into the frames or the video; add --frames or --video");
  if (opts.overlay && (opts.width + overlay_.width) * render_.antialias > 8192)
    throw InputError("--overlay: overlay.width " + std::to_string(overlay_.width) + " beside a " +
                     std::to_string(opts.width) + "-pixel view at render.antialias " +
                     std::to_string(render_.antialias) + " exceeds the 8192 pixel drawing limit");

  // a checkpoint to resume must be readable and from this program with these parameters
  std::optional<Checkpoint> resume;
  if (app.count("--resume") > 0) {
    if (flags.resume.empty()) throw InputError("--resume: empty path");
    opts.resume = flags.resume;
    resume = read_checkpoint(opts.resume);
    check_checkpoint_run(*resume, name_, opts.seed, params_, flags.resume);
  }

  // the folder, last: bad input found by the body still leaves nothing behind
  OutputFolder folder(opts.out);
  Run run(name_, opts, params_, render_, camera_, video_, overlay_, metrics_, modes_, *mode_rules_);
  run.resume_ = std::move(resume);
  run.started_ = started;
  try {
    return body(run);
  } catch (const InputError&) {
    folder.take_back();
    throw;
  }
}

}  // namespace playful::sim
