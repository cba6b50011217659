// test_files.cpp: the atomic writer (part file, rename on commit, removal when abandoned or after
// a failed write), the whole-file reader with its kinds of failure, and the owned descriptor.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include "playful/base/files.hpp"
#include "scratch.hpp"

namespace {

using namespace playful::base;
namespace fs = std::filesystem;

using test_support::error_of;
using test_support::slurp;
using test_support::TempDir;
using test_support::with_file_size_limit;

}  // namespace

TEST(AtomicFile, WritesThePartFileAndRenamesOnCommit) {
  TempDir dir("playful-files-commit");
  const fs::path path = dir.path / "series.csv";
  AtomicFile file(path);
  EXPECT_EQ(file.path(), path);
  EXPECT_EQ(file.part_path(), dir.path / "series.csv.part");
  EXPECT_TRUE(file.is_open());
  file.write("t,x\n");
  const std::string block(70000, 'x');
  file.write(block.data(), block.size());
  EXPECT_TRUE(fs::exists(file.part_path()));
  EXPECT_FALSE(fs::exists(path));
  file.commit();
  EXPECT_FALSE(file.is_open());
  EXPECT_FALSE(fs::exists(file.part_path()));
  EXPECT_EQ(slurp(path), "t,x\n" + block);
  EXPECT_THROW(file.write("more"), std::logic_error);
  EXPECT_THROW(file.commit(), std::logic_error);
}

TEST(AtomicFile, AnAbandonedFileLeavesTheOldOneAlone) {
  TempDir dir("playful-files-abandon");
  const fs::path path = dir.path / "summary.json";
  write_file_atomically(path, "old\n");
  {
    AtomicFile file(path);
    file.write("half of the new");
  }
  EXPECT_FALSE(fs::exists(dir.path / "summary.json.part"));
  EXPECT_EQ(slurp(path), "old\n");
}

TEST(AtomicFile, MovesHandTheFileOver) {
  TempDir dir("playful-files-move");
  AtomicFile a(dir.path / "a.txt");
  a.write("a");
  AtomicFile b(std::move(a));
  EXPECT_FALSE(a.is_open());  // NOLINT(bugprone-use-after-move): the moved-from state is defined
  b.write("b");
  AtomicFile c(dir.path / "c.txt");
  c = std::move(b);
  EXPECT_FALSE(fs::exists(dir.path / "c.txt.part"));
  c.commit();
  EXPECT_EQ(slurp(dir.path / "a.txt"), "ab");
}

TEST(AtomicFile, FailuresNameThePathAndTheReason) {
  TempDir dir("playful-files-fail");
  const fs::path nowhere = dir.path / "missing" / "x.json";
  const std::string open = error_of([&] { AtomicFile file(nowhere); });
  EXPECT_NE(open.find(nowhere.string() + ".part"), std::string::npos) << open;
  EXPECT_NE(open.find("No such file or directory"), std::string::npos) << open;
  const std::string text = error_of([&] { write_file_atomically(nowhere, "x"); });
  EXPECT_NE(text.find("x.json"), std::string::npos) << text;
}

TEST(AtomicFile, AFailedWriteIsNeverCommitted) {
  // a file size limit makes the write fail with EFBIG
  TempDir dir("playful-files-efbig");
  const fs::path path = dir.path / "big.csv";
  std::string first, again, commit;
  with_file_size_limit(100, [&] {
    AtomicFile file(path);
    const std::string block(1000, 'y');
    first = error_of([&] { file.write(block); });
    again = error_of([&] { file.write("z"); });
    commit = error_of([&] { file.commit(); });
  });
  EXPECT_NE(first.find("big.csv.part: File too large"), std::string::npos) << first;
  EXPECT_EQ(again, first);
  EXPECT_EQ(commit, first);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir.path / "big.csv.part"));
}

TEST(ReadFile, ReadsWholeFiles) {
  TempDir dir("playful-files-read");
  std::string bytes = "a\0b\n";
  bytes += std::string(100000, 'q');
  write_file_atomically(dir.path / "f", bytes);
  EXPECT_EQ(read_file(dir.path / "f"), bytes);
  write_file_atomically(dir.path / "empty", "");
  EXPECT_EQ(read_file(dir.path / "empty"), "");
}

TEST(ReadFile, FailuresSayWhy) {
  TempDir dir("playful-files-read-fail");
  auto reason_of = [](const fs::path& p) {
    try {
      read_file(p);
    } catch (const ReadError& e) {
      EXPECT_EQ(e.path(), p);
      EXPECT_EQ(std::string(e.what()), "cannot read '" + p.string() + "': " + e.detail());
      return e.reason();
    }
    ADD_FAILURE() << "no ReadError for " << p;
    return ReadError::Reason::unreadable;
  };
  EXPECT_EQ(reason_of(dir.path / "none.json"), ReadError::Reason::missing);
  EXPECT_EQ(reason_of(dir.path / "none" / "x.json"), ReadError::Reason::missing);
  EXPECT_EQ(reason_of(dir.path), ReadError::Reason::not_a_file);
  EXPECT_EQ(reason_of("/dev/null"), ReadError::Reason::not_a_file);
}

TEST(UniqueFd, ClosesReleasesAndMoves) {
  auto is_open = [](int fd) { return ::fcntl(fd, F_GETFD) != -1; };
  int raw = -1;
  {
    UniqueFd fd(::open("/dev/null", O_RDONLY | O_CLOEXEC));
    raw = fd.get();
    ASSERT_GE(raw, 0);
    UniqueFd moved(std::move(fd));
    EXPECT_EQ(fd.get(), -1);  // NOLINT(bugprone-use-after-move): the moved-from state is defined
    EXPECT_EQ(moved.get(), raw);
    EXPECT_TRUE(is_open(raw));
  }
  EXPECT_FALSE(is_open(raw));
  UniqueFd kept(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  const int released = kept.release();
  EXPECT_EQ(kept.get(), -1);
  EXPECT_TRUE(is_open(released));
  kept.reset(released);
  kept = UniqueFd();
  EXPECT_FALSE(is_open(released));
}

TEST(AtomicFile, AReservationIsGivenBackOnCommit) {
  // the reserved blocks are the part file's while it is written; the committed file holds only
  // what was written
  TempDir dir("playful-files-reserve");
  const fs::path path = dir.path / "summary.json";
  AtomicFile file(path);
  ASSERT_TRUE(file.reserve(1 << 20));
  EXPECT_GE(fs::file_size(file.part_path()), 1u << 20);
  file.write("{}\n");
  file.commit();
  EXPECT_EQ(slurp(path), "{}\n");
  EXPECT_EQ(fs::file_size(path), 3u);
}
