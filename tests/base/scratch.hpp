// scratch.hpp: what the base layer's tests share: a scratch folder, reading a file back, the
// message of what a call throws, and a file size limit.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace playful::base::test_support {

/// A fresh folder under the system's temporary folder, removed with everything in it at the end.
struct TempDir {
  std::filesystem::path path;  ///< the folder
  /// Creates "<tmp>/<name>-<pid>", empty.
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

/// The content of the file `p` ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The message of the std::runtime_error `f` throws, "" when it throws none.
inline std::string error_or_none(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

/// The message of the std::runtime_error `f` throws; a test failure when it throws none.
inline std::string error_of(const std::function<void()>& f) {
  std::string e = error_or_none(f);
  if (e.empty()) ADD_FAILURE() << "no std::runtime_error";
  return e;
}

/// Runs `f` under a file size limit of `bytes` (SIGXFSZ ignored meanwhile: writes fail with
/// EFBIG).
inline void with_file_size_limit(rlim_t bytes, const std::function<void()>& f) {
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  struct sigaction ignore {
  }, old_xfsz{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, &old_xfsz);
  rlimit small = old;
  small.rlim_cur = bytes;
  setrlimit(RLIMIT_FSIZE, &small);
  f();
  setrlimit(RLIMIT_FSIZE, &old);
  sigaction(SIGXFSZ, &old_xfsz, nullptr);
}

}  // namespace playful::base::test_support
