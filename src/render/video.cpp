// video.cpp: numbered PNG frames, and the ffmpeg pipe (posix_spawn with an argument vector, never a
// shell, so any output path works).
#include "playful/render/video.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace playful::render {

namespace {

// a file descriptor closed on destruction
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  int release() {
    int f = fd_;
    fd_ = -1;
    return f;
  }

 private:
  int fd_;
};

std::string errno_text(int e) { return std::strerror(e); }

bool is_executable_file(const std::filesystem::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}

// blocks SIGPIPE in this thread while alive; a SIGPIPE raised meanwhile is consumed, not delivered
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_set_);
    sigaddset(&pipe_set_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_set_, &old_);
  }
  ~SigpipeBlock() {
    sigset_t pending;
    sigpending(&pending);
    if (!was_pending_ && sigismember(&pending, SIGPIPE) == 1) {
      timespec zero{0, 0};
      while (sigtimedwait(&pipe_set_, nullptr, &zero) == -1 && errno == EINTR) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;

 private:
  sigset_t pipe_set_;
  sigset_t old_;
  bool was_pending_ = false;
};

// posix_spawn attributes and file actions, destroyed on scope exit
struct SpawnSetup {
  posix_spawnattr_t attributes;
  posix_spawn_file_actions_t actions;
  SpawnSetup() {
    posix_spawnattr_init(&attributes);
    posix_spawn_file_actions_init(&actions);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

std::string format_fps(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", fps);
  return buf;
}

}  // namespace

std::optional<std::filesystem::path> find_program(const std::string& program) {
  if (program.empty()) return std::nullopt;
  if (program.find('/') != std::string::npos) {
    if (is_executable_file(program)) return std::filesystem::path(program);
    return std::nullopt;
  }
  const char* path_env = std::getenv("PATH");
  std::string path = path_env ? path_env : "/usr/local/bin:/usr/bin:/bin";
  // each entry of PATH in order; an empty entry means the current folder
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find(':', start);
    if (end == std::string::npos) end = path.size();
    std::string dir = path.substr(start, end - start);
    std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (is_executable_file(candidate)) return candidate;
    start = end + 1;
  }
  return std::nullopt;
}

FrameWriter::FrameWriter(const std::filesystem::path& folder) : dir_(folder / "frames") {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_))
    throw std::runtime_error("FrameWriter: cannot create the folder '" + dir_.string() +
                             "': " + ec.message());
}

std::filesystem::path FrameWriter::write(const Image& image) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06ld.png", count_);
  std::filesystem::path p = dir_ / name;
  write_png(p, image);
  ++count_;
  return p;
}

void VideoConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void VideoConfig::bind(ParamTable& table, const std::string& prefix) {
  table.integer(prefix + ".crf", crf, {0, 51}, "-",
                "x264 constant rate factor: lower is better quality");
  // the preset is a word from x264's list
  std::vector<std::pair<std::string, std::string>> presets;
  for (const char* w : {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow",
                        "slower", "veryslow"})
    presets.emplace_back(w, w);
  table.choice(prefix + ".preset", preset, presets,
               "x264 speed preset: faster encodes give larger files");
  // the program is not a parameter, but a config made in code must name one
  table.check([this, prefix] {
    if (program.empty()) throw InputError(prefix + ".program: empty (the encoder to run)");
  });
}

void check_even_size(int width, int height, const std::string& what) {
  if (width % 2 != 0 || height % 2 != 0)
    throw InputError(what + ": " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be even in both directions for a video (H.264 in yuv420p)");
}

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height, double fps,
                         const VideoConfig& config)
    : path_(path), width_(width), height_(height) {
  config.validate();
  if (width < 2 || height < 2) throw std::invalid_argument("VideoWriter: a frame of no size");
  check_even_size(width, height, "video size");
  if (!kFrameRate.contains(fps))
    throw InputError("video fps: " + format_fps(fps) + " is out of range " + kFrameRate.text());
  // find the program before spawning, to fail early and clearly
  auto program = find_program(config.program);
  if (!program) {
    if (config.program == "ffmpeg")
      throw std::runtime_error("ffmpeg not found: install ffmpeg or run without --video");
    throw std::runtime_error("video encoder '" + config.program +
                             "' not found: install ffmpeg or run without --video");
  }
  // ffmpeg's error output goes to an anonymous temporary file, read back if it fails
  std::FILE* log = std::tmpfile();
  if (!log)
    throw std::runtime_error("VideoWriter: cannot create a temporary file: " + errno_text(errno));
  Fd log_fd(::dup(fileno(log)));
  std::fclose(log);
  if (log_fd.get() < 0) throw std::runtime_error("VideoWriter: dup failed: " + errno_text(errno));
  ::fcntl(log_fd.get(), F_SETFD, FD_CLOEXEC);
  // the frame pipe; both ends close on exec, ffmpeg gets the read end as its stdin
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0)
    throw std::runtime_error("VideoWriter: pipe failed: " + errno_text(errno));
  Fd read_end(ends[0]);
  Fd write_end(ends[1]);
  // the argument vector: raw rgb24 frames on stdin, H.264 out; "file:" keeps odd names literal
  std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::string rate = format_fps(fps);
  std::string output = "file:" + path.string();
  std::vector<std::string> args = {program->string(),
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-video_size",
                                   size,
                                   "-framerate",
                                   rate,
                                   "-i",
                                   "pipe:0",
                                   "-an",
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   config.preset,
                                   "-crf",
                                   std::to_string(config.crf),
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-r",
                                   rate,
                                   "-movflags",
                                   "+faststart",
                                   output};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // the child: stdin from the pipe, stdout to /dev/null, stderr to the log, default signals
  SpawnSetup setup;
  posix_spawn_file_actions_adddup2(&setup.actions, read_end.get(), 0);
  posix_spawn_file_actions_addopen(&setup.actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&setup.actions, log_fd.get(), 2);
  sigset_t none;
  sigemptyset(&none);
  sigset_t pipe_default;
  sigemptyset(&pipe_default);
  sigaddset(&pipe_default, SIGPIPE);
  posix_spawnattr_setsigmask(&setup.attributes, &none);
  posix_spawnattr_setsigdefault(&setup.attributes, &pipe_default);
  posix_spawnattr_setflags(&setup.attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  int rc = ::posix_spawn(&pid, argv[0], &setup.actions, &setup.attributes, argv.data(), environ);
  if (rc != 0)
    throw std::runtime_error("VideoWriter: cannot start '" + program->string() +
                             "': " + errno_text(rc));
  pid_ = pid;
  pipe_fd_ = write_end.release();
  log_fd_ = log_fd.release();
}

VideoWriter::~VideoWriter() {
  try {
    close();
  } catch (...) {
    // a failure is reported only through close(); a destructor must not throw
  }
  if (log_fd_ >= 0) ::close(log_fd_);
}

std::string VideoWriter::error_output() const {
  if (log_fd_ < 0) return {};
  // the last few hundred bytes of what ffmpeg printed
  off_t end = ::lseek(log_fd_, 0, SEEK_END);
  if (end <= 0) return {};
  off_t start = end > 600 ? end - 600 : 0;
  std::string text(static_cast<std::size_t>(end - start), '\0');
  ssize_t n = ::pread(log_fd_, text.data(), text.size(), start);
  if (n <= 0) return {};
  text.resize(static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

void VideoWriter::write(const Image& image) {
  if (pipe_fd_ < 0)
    throw std::runtime_error("VideoWriter '" + path_.string() + "': already closed");
  if (image.width != width_ || image.height != height_ ||
      image.rgb.size() != static_cast<std::size_t>(width_) * height_ * 3)
    throw std::runtime_error("VideoWriter '" + path_.string() + "': frame is " +
                             std::to_string(image.width) + "x" + std::to_string(image.height) +
                             ", the video is " + std::to_string(width_) + "x" +
                             std::to_string(height_));
  SigpipeBlock no_sigpipe;
  const std::uint8_t* p = image.rgb.data();
  std::size_t left = image.rgb.size();
  while (left > 0) {
    ssize_t n = ::write(pipe_fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      std::string detail = error_output();
      throw std::runtime_error("ffmpeg stopped accepting frames for '" + path_.string() + "' (" +
                               errno_text(e) + ")" + (detail.empty() ? "" : ": " + detail));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoWriter::close() {
  if (pid_ < 0) return;
  // end of stream, then wait for the encoder to finish the file
  if (pipe_fd_ >= 0) {
    ::close(pipe_fd_);
    pipe_fd_ = -1;
  }
  int status = 0;
  pid_t r;
  do {
    r = ::waitpid(pid_, &status, 0);
  } while (r < 0 && errno == EINTR);
  pid_ = -1;
  if (r < 0)
    throw std::runtime_error("VideoWriter: waiting for ffmpeg failed: " + errno_text(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  std::string how = WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                      : "signal " + std::to_string(WTERMSIG(status));
  std::string detail = error_output();
  throw std::runtime_error("ffmpeg failed (" + how + ") writing '" + path_.string() + "'" +
                           (detail.empty() ? "" : ": " + detail));
}

}  // namespace playful::render
