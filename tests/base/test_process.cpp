// test_process.cpp: starting programs through posix_spawnp: PATH search and a distinct error for
// a missing program, the working folder, the standard streams, the child's signals, waiting
// (through EINTR, and in the destructor) and moves.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "playful/base/process.hpp"
#include "scratch.hpp"

namespace {

using namespace playful::base;
namespace fs = std::filesystem;

using test_support::slurp;
using test_support::TempDir;

// an anonymous temporary file and what was written to it
struct TempFile {
  std::FILE* file = std::tmpfile();
  ~TempFile() { std::fclose(file); }
  int fd() const { return fileno(file); }
  std::string text() const {
    std::string out;
    char buf[256];
    ssize_t n;
    off_t at = 0;
    while ((n = ::pread(fd(), buf, sizeof buf, at)) > 0) {
      out.append(buf, static_cast<std::size_t>(n));
      at += n;
    }
    return out;
  }
};

// sets PATH for the length of a scope
struct PathGuard {
  std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
  explicit PathGuard(const std::string& path) { ::setenv("PATH", path.c_str(), 1); }
  ~PathGuard() { ::setenv("PATH", old.c_str(), 1); }
};

}  // namespace

TEST(Process, RunsAProgramFromPath) {
  EXPECT_TRUE(run({"true"}).ok());
  const ExitStatus s = run({"false"});
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code, 1);
  EXPECT_EQ(s.signal, 0);
  EXPECT_EQ(s.text(), "exit code 1");
  EXPECT_EQ(run({"sh", "-c", "exit 7"}).code, 7);
}

TEST(Process, AMissingProgramIsProgramNotFound) {
  try {
    run({"definitely-not-a-program-xyz", "--help"});
    FAIL() << "no exception";
  } catch (const ProgramNotFound& e) {
    EXPECT_EQ(e.program(), "definitely-not-a-program-xyz");
    EXPECT_STREQ(e.what(), "definitely-not-a-program-xyz: not found");
  }
  EXPECT_THROW(run({"/no/such/folder/program"}), ProgramNotFound);
  // a PATH without the program
  TempDir dir("playful-process-path");
  PathGuard path(dir.path.string());
  EXPECT_THROW(run({"true"}), ProgramNotFound);
}

TEST(Process, BadArgumentsAreProgrammerErrors) {
  EXPECT_THROW(run({}), std::invalid_argument);
  EXPECT_THROW(run({""}), std::invalid_argument);
  EXPECT_THROW(Output::to(-1), std::invalid_argument);
}

TEST(Process, RunsInTheWorkingFolder) {
  TempDir dir("playful-process-cwd");
  ProcessOptions o;
  o.working_dir = dir.path;
  ASSERT_TRUE(run({"sh", "-c", "pwd > here.txt"}, o).ok());
  EXPECT_EQ(fs::path(slurp(dir.path / "here.txt").substr(0, dir.path.string().size())), dir.path);
  // a missing folder is not a missing program
  o.working_dir = dir.path / "missing";
  try {
    run({"true"}, o);
    FAIL() << "no exception";
  } catch (const ProgramNotFound&) {
    FAIL() << "a missing folder was reported as a missing program";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir.path / "missing").string()), std::string::npos)
        << e.what();
  }
}

TEST(Process, InputFromAPipeOutputsToDescriptors) {
  TempFile out, err;
  ProcessOptions o;
  o.input = Input::pipe;
  o.output = Output::to(out.fd());
  o.error = Output::to(err.fd());
  Process p({"sh", "-c", "cat; echo oops >&2"}, o);
  ASSERT_GE(p.input_fd(), 0);
  const std::string text = "frame data\n";
  ASSERT_EQ(::write(p.input_fd(), text.data(), text.size()), static_cast<ssize_t>(text.size()));
  EXPECT_TRUE(p.wait().ok());
  EXPECT_EQ(p.input_fd(), -1);
  EXPECT_EQ(out.text(), text);
  EXPECT_EQ(err.text(), "oops\n");
}

TEST(Process, ADescriptorBelowThreeIsNotLostToAnotherStream) {
  // the child's stderr to our stdout (here a file) while its stdout goes to /dev/null: the
  // action for stdout must not replace what stderr is to get
  TempFile file;
  std::fflush(stdout);
  const int saved = ::dup(STDOUT_FILENO);
  ::dup2(file.fd(), STDOUT_FILENO);
  ProcessOptions o;
  o.error = Output::to(STDOUT_FILENO);
  const ExitStatus s = run({"sh", "-c", "echo out; echo err >&2"}, o);
  ::dup2(saved, STDOUT_FILENO);
  ::close(saved);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(file.text(), "err\n");
}

TEST(Process, InputAndOutputsDefaultToDevNull) {
  TempFile out;
  ProcessOptions o;
  o.output = Output::to(out.fd());
  // cat reads /dev/null: end of input at once
  EXPECT_TRUE(run({"cat"}, o).ok());
  EXPECT_EQ(out.text(), "");
  // without an output given, nothing reaches ours (and it does not fail)
  EXPECT_TRUE(run({"sh", "-c", "echo hidden; echo hidden >&2"}).ok());
  Process none({"true"});
  EXPECT_EQ(none.input_fd(), -1);
  none.wait();
}

TEST(Process, ChildHasDefaultSigpipeAndAnEmptyMask) {
  // this process ignores SIGPIPE and blocks SIGUSR1; the child must do neither
  struct sigaction ignore {
  }, old_pipe{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &old_pipe);
  sigset_t usr1, old_mask;
  sigemptyset(&usr1);
  sigaddset(&usr1, SIGUSR1);
  pthread_sigmask(SIG_BLOCK, &usr1, &old_mask);
  const ExitStatus pipe = run({"sh", "-c", "kill -PIPE $$; exit 0"});
  const ExitStatus user = run({"sh", "-c", "kill -USR1 $$; exit 0"});
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  sigaction(SIGPIPE, &old_pipe, nullptr);
  EXPECT_EQ(pipe.signal, SIGPIPE);
  EXPECT_EQ(pipe.code, -1);
  EXPECT_EQ(pipe.text(), "signal " + std::to_string(SIGPIPE));
  EXPECT_EQ(user.signal, SIGUSR1);
}

namespace {
extern "C" void on_alarm(int) {}
}  // namespace

TEST(Process, WaitRetriesOnEintr) {
  // a timer whose handler interrupts waitpid (no SA_RESTART) while the child sleeps
  struct sigaction sa {
  }, old{};
  sa.sa_handler = on_alarm;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGALRM, &sa, &old);
  itimerval every{{0, 20000}, {0, 20000}}, off{};
  setitimer(ITIMER_REAL, &every, nullptr);
  const ExitStatus s = run({"sh", "-c", "sleep 0.2; exit 3"});
  setitimer(ITIMER_REAL, &off, nullptr);
  sigaction(SIGALRM, &old, nullptr);
  EXPECT_EQ(s.code, 3);
}

TEST(Process, WaitForKillsAChildPastItsTime) {
  // a child that ends in time is reported as wait() reports it; one that does not is killed
  Process quick({"sh", "-c", "exit 3"});
  const ExitStatus q = quick.wait_for(30);
  EXPECT_EQ(q.code, 3);
  EXPECT_FALSE(q.timed_out);
  Process slow({"sleep", "30"});
  const pid_t pid = slow.pid();
  const auto start = std::chrono::steady_clock::now();
  const ExitStatus s = slow.wait_for(0.2);
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(s.timed_out);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.text(), "killed when its time was up");
  EXPECT_GE(waited, 0.2);
  EXPECT_LT(waited, 10.0);
  EXPECT_EQ(slow.pid(), -1);
  EXPECT_NE(::kill(pid, 0), 0);  // reaped: no such process
  EXPECT_THROW(slow.wait_for(1), std::logic_error);
}

TEST(Process, TheDestructorWaitsAfterClosingTheInput) {
  TempDir dir("playful-process-dtor");
  pid_t pid = -1;
  {
    ProcessOptions o;
    o.working_dir = dir.path;
    o.input = Input::pipe;
    // reads to the end of its input, then writes a file: only after the pipe was closed
    Process p({"sh", "-c", "cat > /dev/null; sleep 0.1; echo done > done.txt"}, o);
    pid = p.pid();
    ASSERT_GT(pid, 0);
  }
  EXPECT_EQ(slurp(dir.path / "done.txt"), "done\n");
  // reaped: no zombie is left
  errno = 0;
  EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

TEST(Process, MovesHandTheChildOver) {
  Process a({"sh", "-c", "exit 4"});
  const pid_t pid = a.pid();
  Process b(std::move(a));
  EXPECT_EQ(a.pid(), -1);  // NOLINT(bugprone-use-after-move): the moved-from state is defined
  EXPECT_EQ(b.pid(), pid);
  Process c({"true"});
  c = std::move(b);
  EXPECT_EQ(c.pid(), pid);
  EXPECT_EQ(c.wait().code, 4);
  EXPECT_EQ(c.pid(), -1);
  EXPECT_THROW(c.wait(), std::logic_error);
}
