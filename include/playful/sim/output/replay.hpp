// replay.hpp: the replay of a run (--replay, docs/viewer.md) read back. A replay folder holds
// manifest.json (and the same as manifest.js for the page), the frames in chunks of
// chunks/chunk_NNNNNN.js and the viewer page. Each frame has the pose of every robot shape, the
// series row (without the brain's matrix entries) and the brain's matrices (taken 5 times per
// simulated second), each channel quantised between its minimum and maximum in the chunk
// (docs/viewer.md has the format and the precision of each part).
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "playful/params.hpp"
#include "playful/scene.hpp"

namespace playful::sim {

/// --replay-fps's range: frames per simulated second.
inline constexpr Range kReplayFrameRate = Range::positive(1000);

/// The version of the replay format that this library writes and reads.
inline constexpr int kReplayFormatVersion = 1;

/// One matrix of the brain stored in every frame (homeokinesis: C and A; DEP: C and M).
struct ReplayMatrix {
  std::string name;  ///< "C", "A" or "M"
  int rows = 0;      ///< rows
  int cols = 0;      ///< columns
};

/// A replay read back with read_replay().
struct Replay {
  int version = 0;                      ///< the format version (kReplayFormatVersion)
  std::string program;                  ///< the program that wrote it
  double fps = 0;                       ///< frames per simulated second
  double start_time = 0;                ///< the first frame's simulated time, s
  std::size_t frames = 0;               ///< frames stored
  std::size_t channels = 0;             ///< values per frame
  std::vector<SceneShape> shapes;       ///< the moving (robot) shapes, pose of the first frame
  std::vector<SceneShape> environment;  ///< the static shapes with their poses
  bool has_ground = true;               ///< the tiled ground plane is drawn
  std::vector<std::string> columns;     ///< the series columns stored, in order
  std::vector<ReplayMatrix> matrices;   ///< the brain's matrices, in order
  /// the matrices were taken every this many frames and held in between
  std::size_t matrix_every = 1;
  double modes_window = 0;         ///< the modes' window, s (0: no modes)
  std::vector<std::string> modes;  ///< the label of each modes window, in time order
  std::vector<float> values;       ///< frames x channels, row-major, dequantised

  /// the pose of moving shape `shape` in frame `frame`
  Pose pose(std::size_t frame, std::size_t shape) const;
  /// the value of series column `column` (an index into columns) in frame `frame`
  double series(std::size_t frame, std::size_t column) const;
  /// the index of column `name` in columns; std::out_of_range when there is none
  std::size_t column(const std::string& name) const;
  /// the entries of matrix `matrix` (an index into matrices) in frame `frame`, row-major
  std::span<const float> matrix(std::size_t frame, std::size_t matrix) const;
};

/// Reads the replay in `folder` (manifest.json and its chunks). Throws InputError naming the
/// file when a file is missing, malformed or of another format version.
Replay read_replay(const std::filesystem::path& folder);

/// The rotation `r` (row-major, body to world) as a unit quaternion (w, x, y, z) with w >= 0.
std::array<double, 4> rotation_quaternion(const Mat3& r);

/// The rotation of the unit quaternion `q` (w, x, y, z), row-major.
Mat3 quaternion_rotation(const std::array<double, 4>& q);

}  // namespace playful::sim
