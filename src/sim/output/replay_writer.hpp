// replay_writer.hpp (internal): the observer behind --replay (docs/viewer.md). It samples every
// 1/fps of simulated time the robot shapes' poses, the series row and the brain's matrices into a
// chunk buffer sized once, and writes each full chunk quantised and compressed; finish() writes
// the last chunk, the manifest and the viewer page.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "playful/scene.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/output/replay.hpp"

namespace playful::sim {

/// Frames of one chunk file (40 s at the default 25 fps).
inline constexpr std::size_t kReplayChunkFrames = 1000;
/// Quantisation levels over a chunk's range of the first robot shape's position and of the
/// time column "t" (16 bits).
inline constexpr std::uint16_t kReplayBaseLevels = 65535;
/// ... of the other shapes' positions relative to it, and of every quaternion entry (10 bits)
inline constexpr std::uint16_t kReplayPoseLevels = 1023;
/// ... of the series columns (10 bits)
inline constexpr std::uint16_t kReplayColumnLevels = 1023;
/// ... of the series columns of the brain's other matrix and vector entries ("h[0]", "S[1][1]")
/// (8 bits)
inline constexpr std::uint16_t kReplayEntryLevels = 255;
/// ... of the brain's matrices' entries (8 bits: a heat map's colours)
inline constexpr std::uint16_t kReplayMatrixLevels = 255;
/// The brain's matrices are taken about this often per simulated second (every
/// round(fps / rate) frames, at least every frame) and held in between.
inline constexpr double kReplayMatrixRate = 2.5;

/// Writes a run's replay into a folder (created if needed).
class ReplayWriter : public StepObserver {
 public:
  /// sizes every buffer for `experiment` and makes `folder`; `fps` in frames per simulated
  /// second (kReplayFrameRate). Warns on stderr once when three.js is not found.
  ReplayWriter(const Experiment& experiment, std::filesystem::path folder, double fps,
               std::string program);
  ~ReplayWriter() override;
  ReplayWriter(const ReplayWriter&) = delete;
  ReplayWriter& operator=(const ReplayWriter&) = delete;
  /// records a frame when its time has come
  void observe(const Experiment& experiment) override;
  /// records a frame now, whatever the schedule
  void record(const Experiment& experiment);
  /// Writes the last chunk, manifest.json, manifest.js, index.html, viewer.js and three.js;
  /// `modes_csv`, when it names an existing modes.csv, gives the modes timeline. Throws
  /// std::runtime_error when a file cannot be written. Idempotent.
  void finish(const std::filesystem::path& modes_csv = {});
  /// frames recorded so far
  std::size_t frames() const { return frames_; }

 private:
  struct Deflater;
  void write_chunk();
  std::filesystem::path folder_;
  std::string program_;
  double fps_, period_, next_ = 0, start_time_ = 0;
  Scene scene_;                         // the world's shapes, refilled each frame
  std::vector<std::size_t> moving_;     // indices into scene_.shapes of the robot shapes
  std::vector<SceneShape> first_;       // the shapes as first exported
  std::vector<std::size_t> kept_;       // indices into the series row of the columns kept
  std::vector<std::string> columns_;    // their names
  std::vector<ReplayMatrix> matrices_;  // the brain's matrices
  std::vector<double> row_;             // the whole series row, sized once
  std::vector<std::uint16_t> levels_;   // each channel's quantisation levels
  std::vector<float> held_;             // the matrices last taken
  std::size_t matrix_every_ = 1;        // frames between takes of the matrices
  std::size_t channels_ = 0;            // values per frame
  std::vector<float> chunk_;            // kReplayChunkFrames x channels_, frame-major
  std::size_t in_chunk_ = 0;            // frames in chunk_
  std::size_t chunks_ = 0;              // chunk files written
  std::size_t frames_ = 0;              // frames recorded
  std::vector<std::uint8_t> raw_;       // a chunk before compression, sized once
  std::vector<std::uint8_t> packed_;    // after, sized once
  std::string text_;                    // its JavaScript file, reserved once
  std::unique_ptr<Deflater> deflater_;  // zlib's compressor, made once
  std::string three_;                   // three.js' CommonJS build, empty when missing
  bool finished_ = false;
  bool has_ground_ = true;
};

}  // namespace playful::sim
