// video.hpp: frames as numbered PNG files, and H.264 video through the ffmpeg program.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "playful/params.hpp"
#include "playful/render/image.hpp"

namespace playful::base {
class Process;
}  // namespace playful::base

namespace playful::render {

/// Writes frames as `<folder>/frames/frame_%06d.png`, numbered from 0.
class FrameWriter {
 public:
  /// Creates `<folder>/frames` (and parents); throws std::runtime_error if it cannot.
  explicit FrameWriter(const std::filesystem::path& folder);
  /// Writes the next frame and returns its path; throws std::runtime_error on failure.
  std::filesystem::path write(const Image& image);
  /// The folder the frames go into (`<folder>/frames`).
  const std::filesystem::path& frames_dir() const { return dir_; }
  /// How many frames were written.
  long count() const { return count_; }

 private:
  std::filesystem::path dir_;
  long count_ = 0;
};

/// Encoder settings of VideoWriter.
struct VideoConfig {
  int crf = 20;                     ///< x264 constant rate factor: lower is better
  std::string preset = "veryfast";  ///< x264 speed preset: faster encodes give larger files
  /// the encoder program, a name searched in PATH or a path (not bound as a parameter)
  std::string program = "ffmpeg";

  /// Throws InputError naming the first bad member (its full key under `prefix`) and its value.
  void validate(const std::string& prefix = "video") const;
  /// Declares every member in `table` as "<prefix>.<member>".
  void bind(ParamTable& table, const std::string& prefix = "video");
};

/// The frame rates a video and the frames of a run take, frames per second of simulated time.
inline constexpr Range kFrameRate = Range::positive(1000);

/// Throws InputError unless width and height are both even, as H.264 in yuv420p needs; the
/// message names `what`, the option or parameter the size came from. The one such check.
void check_even_size(int width, int height, const std::string& what);

/// Pipes raw rgb24 frames into a spawned ffmpeg (no shell) that encodes H.264 (libx264, yuv420p).
/// The output path may hold any characters. Not copyable.
class VideoWriter {
 public:
  /// Starts ffmpeg writing `path` at `fps` frames per second of width x height pixels (both even).
  /// Throws std::runtime_error("ffmpeg not found: install ffmpeg or run without --video") when the
  /// program is not in PATH, InputError for a bad size or fps, std::runtime_error if spawning
  /// fails.
  VideoWriter(const std::filesystem::path& path, int width, int height, double fps,
              const VideoConfig& config = {});
  /// Closes the pipe and waits for ffmpeg; a failure here is not reported (call close()).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Sends one frame of the writer's size; throws std::runtime_error (with ffmpeg's message) if
  /// ffmpeg has died or the size differs. SIGPIPE is blocked while writing, so no signal kills us.
  void write(const Image& image);

  /// Ends the stream, waits for ffmpeg and throws std::runtime_error with its exit status and
  /// error output if it failed. Calling it again does nothing.
  void close();

  /// Frames sent so far.
  long frames() const { return frames_; }
  /// The output file.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::string error_output() const;
  std::filesystem::path path_;
  int width_;
  int height_;
  long frames_ = 0;
  std::unique_ptr<base::Process> encoder_;  // null once closed
  int log_fd_ = -1;
};

}  // namespace playful::render
