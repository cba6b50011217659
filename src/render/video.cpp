// video.cpp: numbered PNG frames, and the ffmpeg pipe (base::Process: posix_spawnp with an
// argument vector, never a shell, so any output path works).
#include "playful/render/video.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "playful/base/files.hpp"
#include "playful/base/process.hpp"

namespace playful::render {

namespace {

std::string errno_text(int e) { return std::strerror(e); }

std::string format_fps(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", fps);
  return buf;
}

}  // namespace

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
  // ffmpeg's error output goes to an anonymous temporary file, read back if it fails
  std::FILE* log = std::tmpfile();
  if (!log)
    throw std::runtime_error("VideoWriter: cannot create a temporary file: " + errno_text(errno));
  base::UniqueFd log_fd(::dup(fileno(log)));
  std::fclose(log);
  if (log_fd.get() < 0) throw std::runtime_error("VideoWriter: dup failed: " + errno_text(errno));
  ::fcntl(log_fd.get(), F_SETFD, FD_CLOEXEC);
  // the argument vector: raw rgb24 frames on stdin, H.264 out; "file:" keeps odd names literal
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = format_fps(fps);
  std::vector<std::string> args = {config.program, "-hide_banner", "-loglevel", "error", "-y"};
  args.insert(args.end(), {"-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size", size, "-framerate",
                           rate, "-i", "pipe:0"});
  args.insert(args.end(), {"-an", "-c:v", "libx264", "-preset", config.preset, "-crf",
                           std::to_string(config.crf), "-pix_fmt", "yuv420p", "-r", rate,
                           "-movflags", "+faststart", "file:" + path.string()});
  // the child: stdin from a pipe we write frames to, stdout to /dev/null, stderr to the log; a
  // missing program fails here, early and clearly
  base::ProcessOptions options;
  options.input = base::Input::pipe;
  options.error = base::Output::to(log_fd.get());
  try {
    encoder_ = std::make_unique<base::Process>(args, options);
  } catch (const base::ProgramNotFound&) {
    if (config.program == "ffmpeg")
      throw std::runtime_error("ffmpeg not found: install ffmpeg or run without --video");
    throw std::runtime_error("video encoder '" + config.program +
                             "' not found: install ffmpeg or run without --video");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("VideoWriter: ") + e.what());
  }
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
  if (!encoder_) throw std::runtime_error("VideoWriter '" + path_.string() + "': already closed");
  if (image.width != width_ || image.height != height_ ||
      image.rgb.size() != static_cast<std::size_t>(width_) * height_ * 3)
    throw std::runtime_error("VideoWriter '" + path_.string() + "': frame is " +
                             std::to_string(image.width) + "x" + std::to_string(image.height) +
                             ", the video is " + std::to_string(width_) + "x" +
                             std::to_string(height_));
  if (const int e = encoder_->write_input(image.rgb.data(), image.rgb.size()); e != 0) {
    std::string detail = error_output();
    throw std::runtime_error("ffmpeg stopped accepting frames for '" + path_.string() + "' (" +
                             errno_text(e) + ")" + (detail.empty() ? "" : ": " + detail));
  }
  ++frames_;
}

void VideoWriter::close() {
  if (!encoder_) return;
  // end of stream, then wait for the encoder to finish the file
  const std::unique_ptr<base::Process> encoder = std::move(encoder_);
  base::ExitStatus status;
  try {
    status = encoder->wait();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("VideoWriter: ") + e.what());
  }
  if (status.ok()) return;
  std::string detail = error_output();
  throw std::runtime_error("ffmpeg failed (" + status.text() + ") writing '" + path_.string() +
                           "'" + (detail.empty() ? "" : ": " + detail));
}

}  // namespace playful::render
