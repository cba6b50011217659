// run_folder.hpp (internal): a run owns its output folder. One program at a time writes into a
// folder (the lock, .playful.lock); a new run clears what an earlier run wrote there once every
// start-up check has passed, so that the folder never mixes two runs (docs/reliability.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace playful::sim {

/// The name of the lock file in a run's folder.
inline constexpr const char* kRunLockName = ".playful.lock";

/// An exclusive flock on `<folder>/.playful.lock`, held until destroyed (or the process ends).
/// The file holds the holder's process id, for the message of the run refused.
class RunLock {
 public:
  /// Takes the lock; throws InputError "--out '<folder>': another run (pid N) is writing into
  /// this folder" when a live process holds it, std::runtime_error when the file cannot be made.
  explicit RunLock(const std::filesystem::path& folder);
  /// Releases the lock (the file stays: removing it would race with a run taking it).
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  /// Releases the lock and removes its file: for a folder this run made and takes back.
  void remove();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

/// Removes what an earlier run wrote into `folder`: its files (series, summary, modes, the hooks'
/// files, checkpoint, video, plots and plot.gp) and their part files, the frames
/// (frames/frame_*.png) and the replay (replay/); the folders frames/ and replay/ themselves when
/// left empty and not in `keep`. Files of anyone else (the user's, a
/// sweep's) stay, and so do the paths in `keep` (the checkpoint being resumed, the part files and
/// folders this run has opened). Throws std::runtime_error naming the file that could not be
/// removed.
void clear_run_outputs(const std::filesystem::path& folder,
                       const std::vector<std::filesystem::path>& keep);

}  // namespace playful::sim
