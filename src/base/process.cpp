// process.cpp: posix_spawnp with file actions for the working folder and the standard streams,
// and waitpid retried on EINTR.
#include "playful/base/process.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <system_error>
#include <thread>
#include <utility>

#include "playful/base/files.hpp"

extern char** environ;

namespace playful::base {

namespace {

// how a child ended, from waitpid's status
ExitStatus exit_status(int status) {
  ExitStatus s;
  if (WIFEXITED(status)) s.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) s.signal = WTERMSIG(status);
  return s;
}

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

[[noreturn]] void fail_errno(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

// the file action that gives the child's stream `target` its output. A caller's descriptor 0-2
// could be replaced by the action for another stream before it is duplicated, so the child
// duplicates a copy above 2 (kept open in `copy` until the spawn) instead.
void redirect(posix_spawn_file_actions_t& actions, const Output& output, int target,
              UniqueFd& copy) {
  if (output.is_inherit()) return;
  if (output.is_null()) {
    posix_spawn_file_actions_addopen(&actions, target, "/dev/null", O_WRONLY, 0);
    return;
  }
  int source = output.fd();
  if (source <= STDERR_FILENO) {
    copy.reset(::fcntl(source, F_DUPFD_CLOEXEC, STDERR_FILENO + 1));
    if (copy.get() < 0) fail_errno("cannot duplicate file descriptor " + std::to_string(source));
    source = copy.get();
  }
  posix_spawn_file_actions_adddup2(&actions, source, target);
}

}  // namespace

ProgramNotFound::ProgramNotFound(const std::string& program)
    : std::runtime_error(program + ": not found"), program_(program) {}

Output Output::to(int fd) {
  if (fd < 0)
    throw std::invalid_argument("Output::to: no file descriptor (" + std::to_string(fd) + ")");
  return Output(fd);
}

std::string ExitStatus::text() const {
  if (timed_out) return "killed when its time was up";
  return signal != 0 ? "signal " + std::to_string(signal) : "exit code " + std::to_string(code);
}

Process::Process(const std::vector<std::string>& args, const ProcessOptions& options) {
  if (args.empty() || args[0].empty()) throw std::invalid_argument("Process: no program to start");
  program_ = args[0];
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);

  // the standard streams, then the working folder (the program is looked up after the chdir)
  SpawnSetup setup;
  UniqueFd read_end, write_end;
  if (options.input == Input::pipe) {
    int ends[2];
    if (::pipe2(ends, O_CLOEXEC) != 0) fail_errno("cannot make a pipe");
    read_end.reset(ends[0]);
    write_end.reset(ends[1]);
    posix_spawn_file_actions_adddup2(&setup.actions, read_end.get(), STDIN_FILENO);
  } else if (options.input == Input::null) {
    posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  UniqueFd output_copy, error_copy;
  redirect(setup.actions, options.output, STDOUT_FILENO, output_copy);
  redirect(setup.actions, options.error, STDERR_FILENO, error_copy);
  const std::string dir = options.working_dir.string();
  if (!dir.empty()) posix_spawn_file_actions_addchdir_np(&setup.actions, dir.c_str());

  // an empty signal mask and the default action for SIGPIPE in the child
  sigset_t none;
  sigemptyset(&none);
  sigset_t pipe_default;
  sigemptyset(&pipe_default);
  sigaddset(&pipe_default, SIGPIPE);
  posix_spawnattr_setsigmask(&setup.attributes, &none);
  posix_spawnattr_setsigdefault(&setup.attributes, &pipe_default);
  posix_spawnattr_setflags(&setup.attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  pid_t pid = -1;
  const int rc =
      ::posix_spawnp(&pid, argv[0], &setup.actions, &setup.attributes, argv.data(), environ);
  if (rc != 0) {
    // glibc reports a failed file action with its errno too: a missing folder is not a missing
    // program
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(options.working_dir, ec))
      throw std::runtime_error("cannot start '" + program_ + "' in '" + dir +
                               "': " + (ec ? ec.message() : std::strerror(ENOTDIR)));
    if (rc == ENOENT) throw ProgramNotFound(program_);
    throw std::runtime_error("cannot start '" + program_ + "': " + std::strerror(rc));
  }
  pid_ = pid;
  input_fd_ = write_end.release();
}

Process::~Process() { reap(); }

Process::Process(Process&& other) noexcept
    : program_(std::move(other.program_)),
      pid_(std::exchange(other.pid_, -1)),
      input_fd_(std::exchange(other.input_fd_, -1)) {}

Process& Process::operator=(Process&& other) noexcept {
  if (this != &other) {
    reap();
    program_ = std::move(other.program_);
    pid_ = std::exchange(other.pid_, -1);
    input_fd_ = std::exchange(other.input_fd_, -1);
  }
  return *this;
}

namespace {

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

}  // namespace

int Process::write_input(const void* data, std::size_t size) {
  if (input_fd_ < 0) return EBADF;
  // a child that has gone makes the write fail with EPIPE instead of killing this process
  SigpipeBlock no_sigpipe;
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(input_fd_, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

void Process::close_input() {
  if (input_fd_ >= 0) ::close(input_fd_);
  input_fd_ = -1;
}

ExitStatus Process::wait() {
  if (pid_ < 0) throw std::logic_error("Process '" + program_ + "': already waited for");
  close_input();
  int status = 0;
  pid_t r;
  do {
    r = ::waitpid(pid_, &status, 0);
  } while (r < 0 && errno == EINTR);
  const int e = errno;
  pid_ = -1;
  if (r < 0) throw std::runtime_error("waiting for '" + program_ + "' failed: " + std::strerror(e));
  return exit_status(status);
}

ExitStatus Process::wait_for(double timeout_s) {
  if (pid_ < 0) throw std::logic_error("Process '" + program_ + "': already waited for");
  close_input();
  // poll, a millisecond at first and at most 50 ms apart, until it ends or the time is up
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  auto pause = std::chrono::milliseconds(1);
  int status = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) break;
    if (r < 0 && errno != EINTR) {
      const int e = errno;
      pid_ = -1;
      throw std::runtime_error("waiting for '" + program_ + "' failed: " + std::strerror(e));
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      ::kill(pid_, SIGKILL);
      reap();
      ExitStatus s;
      s.signal = SIGKILL;
      s.timed_out = true;
      return s;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::milliseconds(50));
  }
  pid_ = -1;
  return exit_status(status);
}

void Process::reap() noexcept {
  close_input();
  if (pid_ < 0) return;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
}

ExitStatus run(const std::vector<std::string>& args, const ProcessOptions& options) {
  return Process(args, options).wait();
}

}  // namespace playful::base
