#include "sim/app/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "playful/errors.hpp"

namespace playful::sim {

namespace fs = std::filesystem;

namespace {

// the files a run writes in its folder: the series, summary, modes, hooks' files, checkpoint,
// video, plots and their script (one_dim's plot included). tests/e2e/faults.sh runs every
// output, then a re-run, and fails on anything left
const std::vector<std::string> kFiles = {
    "summary.json",    "series.csv", "series.csv.gz", "modes.csv",   "memory.csv",
    "checkpoint.json", "video.mp4",  "plot.gp",       "sensors.png", "motors.png",
    "learning.png",    "track.png",  "one_dim.png"};
// the replay's files, beside its chunks/
const std::vector<std::string> kReplayFiles = {"manifest.json", "manifest.js", "index.html",
                                               "viewer.js", "three.js"};

// true when `p` is one of `keep` (compared as absolute, normal paths)
bool kept(const fs::path& p, const std::vector<fs::path>& keep) {
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec).lexically_normal();
  return std::any_of(keep.begin(), keep.end(), [&](const fs::path& k) {
    std::error_code e2;
    return fs::absolute(k, e2).lexically_normal() == a;
  });
}

// removes the file `p` unless kept or missing; a folder in its place is left alone
void remove_file(const fs::path& p, const std::vector<fs::path>& keep) {
  std::error_code ec;
  const auto st = fs::symlink_status(p, ec);
  if (ec || !fs::exists(st) || fs::is_directory(st) || kept(p, keep)) return;
  if (!fs::remove(p, ec) && ec)
    throw std::runtime_error("cannot remove the earlier run's '" + p.string() +
                             "': " + ec.message());
}

// removes the files in `dir` whose names start with `prefix` and end with `suffix` (or that
// + ".part"), then `dir` itself when empty
void remove_matching(const fs::path& dir, const std::string& prefix, const std::string& suffix,
                     const std::vector<fs::path>& keep) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return;
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::string name = entry.path().filename().string();
    if (name.ends_with(".part")) name.resize(name.size() - 5);
    if (name.starts_with(prefix) && name.ends_with(suffix)) doomed.push_back(entry.path());
  }
  for (const auto& p : doomed) remove_file(p, keep);
}

// removes `dir` when it is an empty folder and not kept (this run's frames/ or replay/)
void remove_if_empty(const fs::path& dir, const std::vector<fs::path>& keep) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(dir, ec)) && fs::is_empty(dir, ec) && !kept(dir, keep))
    fs::remove(dir, ec);
}

}  // namespace

RunLock::RunLock(const fs::path& folder) : path_(folder / kRunLockName) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error("cannot make the lock '" + path_.string() +
                             "': " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    // the holder's process id, as it wrote it
    char buf[32] = {};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError("--out '" + folder.string() + "': another run" +
                       (pid.empty() ? "" : " (pid " + pid + ")") +
                       " is writing into this folder; wait for it or choose another --out");
    throw std::runtime_error("cannot lock '" + path_.string() + "': " + std::strerror(err));
  }
  // the holder, for the message of a run refused
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
    // the pid is a courtesy: the lock holds without it
  }
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);
}

void RunLock::remove() {
  std::error_code ec;
  fs::remove(path_, ec);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void clear_run_outputs(const fs::path& folder, const std::vector<fs::path>& keep) {
  // the files, and the part files a killed run left
  for (const auto& name : kFiles) {
    remove_file(folder / name, keep);
    remove_file(folder / (name + ".part"), keep);
  }
  remove_file(folder / "video.part.mp4", keep);
  // the frames, then the replay's files and chunks
  remove_matching(folder / "frames", "frame_", ".png", keep);
  remove_if_empty(folder / "frames", keep);
  for (const auto& name : kReplayFiles) {
    remove_file(folder / "replay" / name, keep);
    remove_file(folder / "replay" / (name + ".part"), keep);
  }
  remove_matching(folder / "replay" / "chunks", "chunk_", ".js", keep);
  remove_if_empty(folder / "replay" / "chunks", keep);
  remove_if_empty(folder / "replay", keep);
}

}  // namespace playful::sim
