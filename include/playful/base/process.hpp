// process.hpp: starts a program with an argument vector (never a shell) through posix_spawnp,
// which searches PATH, and waits for it. Standard library and POSIX only.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace playful::base {

/// Thrown when the program to start does not exist: not in PATH (a bare name), or no such file
/// (a path). what() is "<program>: not found"; program() is the name as given.
class ProgramNotFound : public std::runtime_error {
 public:
  /// The error for `program`, the name or path that was not found.
  explicit ProgramNotFound(const std::string& program);
  /// The name or path that was not found.
  const std::string& program() const { return program_; }

 private:
  std::string program_;
};

/// Where a child's standard input comes from.
enum class Input {
  null,     ///< /dev/null
  pipe,     ///< a pipe whose write end the caller holds (Process::input_fd)
  inherit,  ///< this process' standard input
};

/// Where a child's standard output or error goes: /dev/null, this process' stream, or a file
/// descriptor of the caller's (duplicated into the child; the caller keeps and closes its own).
class Output {
 public:
  /// To /dev/null.
  static Output null() { return Output(kNull); }
  /// To this process' stream of the same number.
  static Output inherit() { return Output(kInherit); }
  /// To the open file descriptor `fd` (>= 0).
  static Output to(int fd);
  /// The file descriptor, or a negative marker for null and inherit.
  int fd() const { return fd_; }
  /// True for /dev/null.
  bool is_null() const { return fd_ == kNull; }
  /// True for this process' stream.
  bool is_inherit() const { return fd_ == kInherit; }

 private:
  static constexpr int kNull = -1;
  static constexpr int kInherit = -2;
  explicit Output(int fd) : fd_(fd) {}
  int fd_;
};

/// How to start a program. By default it runs in this process' working folder with all three
/// standard streams on /dev/null.
struct ProcessOptions {
  /// the working folder of the child; empty: this process' (a relative program path with a '/'
  /// is then taken from this folder, as after chdir)
  std::filesystem::path working_dir;
  Input input = Input::null;       ///< the child's standard input
  Output output = Output::null();  ///< the child's standard output
  Output error = Output::null();   ///< the child's standard error
};

/// How a program ended.
struct ExitStatus {
  int code = -1;           ///< the exit code, or -1 when it was killed by a signal
  int signal = 0;          ///< the signal that killed it, or 0 when it exited
  bool timed_out = false;  ///< killed by Process::wait_for when its time was up
  /// True when it exited with code 0.
  bool ok() const { return signal == 0 && code == 0; }
  /// "exit code N" or "signal N".
  std::string text() const;
};

/// A running program. The child starts with an empty signal mask and SIGPIPE at its default
/// action, whatever this process blocks or ignores; besides its three standard streams it
/// inherits the descriptors of this process that are not close-on-exec (playful opens all of
/// its own close-on-exec). Move-only. A process not waited for is waited for, not killed, by
/// the destructor, after its input pipe is closed: the children run here end by themselves at
/// the end of their input or script, and what they were doing is kept (ffmpeg finishes the
/// video it was sent, where a kill would leave a broken file). The price: a child that never
/// ends blocks the destructor.
class Process {
 public:
  /// Starts args[0] with the arguments `args` (args[0] is also the child's argv[0]): a name
  /// without '/' is searched in PATH, anything else is a path. Throws ProgramNotFound when the
  /// program does not exist, std::invalid_argument for empty `args`, and
  /// std::runtime_error (naming the program and strerror) when the working folder is not a
  /// folder or starting fails otherwise.
  explicit Process(const std::vector<std::string>& args, const ProcessOptions& options = {});
  /// Waits for the child if wait() was not called (see the class comment); never throws.
  ~Process();
  /// Takes over `other`'s child; `other` is left without one.
  Process(Process&& other) noexcept;
  /// Waits for this object's child (as the destructor does), then takes over `other`'s.
  Process& operator=(Process&& other) noexcept;
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  /// The child's process id, or -1 once waited for.
  pid_t pid() const { return pid_; }
  /// The write end of the child's input pipe (Input::pipe), or -1 (no pipe, or closed). Writes
  /// to it raise SIGPIPE when the child has gone: write through write_input() instead.
  int input_fd() const { return input_fd_; }
  /// Writes all of `data` (`size` bytes) to the input pipe, retrying on EINTR, with SIGPIPE
  /// blocked in this thread meanwhile: a child that has gone makes it fail rather than kill
  /// this process. Returns 0, or the errno of the failed write (EPIPE: the child has gone;
  /// EBADF: no input pipe).
  int write_input(const void* data, std::size_t size);
  /// Closes the input pipe, so that the child reads end-of-file. Calling it again does nothing.
  void close_input();
  /// Closes the input pipe, waits for the child (retrying on EINTR) and returns how it ended.
  /// Throws std::logic_error when already waited for, std::runtime_error if waitpid fails.
  ExitStatus wait();
  /// As wait(), but gives the child at most `timeout_s` seconds: one still running then is
  /// killed (SIGKILL), reaped, and reported with ExitStatus::timed_out set.
  ExitStatus wait_for(double timeout_s);

 private:
  void reap() noexcept;
  std::string program_;
  pid_t pid_ = -1;
  int input_fd_ = -1;
};

/// Starts a program, waits for it and returns how it ended; throws as Process does.
ExitStatus run(const std::vector<std::string>& args, const ProcessOptions& options = {});

}  // namespace playful::base
