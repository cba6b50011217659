// test_gzip.cpp: the gzip writer, compressing itself and in the background (read back by
// read_text and by zlib's own gzread; part file, rename on commit, removal when abandoned or
// after a failed write), read_text on plain, gzip, concatenated and damaged files, and
// LineReader on the same, in blocks.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "playful/base/files.hpp"
#include "scratch.hpp"

namespace {

using namespace playful::base;
namespace fs = std::filesystem;

using test_support::error_of;
using test_support::error_or_none;
using test_support::slurp;
using test_support::TempDir;
using test_support::with_file_size_limit;

// rows like a series' (numbers of a simple generator), `n` of them: about 60 bytes a row
std::string csv_rows(int n) {
  std::string text = "t,x_a,y_a,E\n";
  std::uint64_t s = 12345;
  for (int i = 0; i < n; ++i) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    text += std::to_string(i * 0.05) + "," + std::to_string((s >> 11) % 1000003) + ",-0." +
            std::to_string((s >> 29) % 99991) + "," + std::to_string((s >> 43) % 7) + "e-05\n";
  }
  return text;
}

// bytes that do not compress, `n` of them
std::string noise(std::size_t n) {
  std::string bytes(n, '\0');
  std::uint64_t s = 99;
  for (auto& c : bytes) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    c = static_cast<char>(s >> 56);
  }
  return bytes;
}

// the file `path` decompressed by zlib's own gzip reader ("<failed>" when it cannot open it)
std::string gzread_all(const fs::path& path) {
  gzFile in = gzopen(path.c_str(), "rb");
  if (in == nullptr) return "<failed>";
  std::string text;
  char buf[10000];
  int n = 0;
  while ((n = gzread(in, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  gzclose(in);
  return n < 0 ? "<failed>" : text;
}

// the writer's tests run twice: compressing in write() and in the background thread
class GzipFileTest : public ::testing::TestWithParam<bool> {
 protected:
  GzipOptions options(int level = 1) const { return {.level = level, .background = GetParam()}; }
  // a folder named after the test and the mode
  std::string name(const std::string& what) const {
    return "playful-gzip-" + what + (GetParam() ? "-bg" : "-fg");
  }
};

}  // namespace

INSTANTIATE_TEST_SUITE_P(Modes, GzipFileTest, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& p) {
                           return p.param ? "background" : "foreground";
                         });

TEST_P(GzipFileTest, WritesAGzipFileThatZlibAndReadTextReadBack) {
  TempDir dir(name("roundtrip"));
  const fs::path path = dir.path / "series.csv.gz";
  const std::string text = csv_rows(60000);  // 2 MB: many blocks in and out
  ASSERT_GT(text.size(), 1'500'000u);
  GzipFile file(path, options());
  EXPECT_EQ(file.path(), path);
  EXPECT_EQ(file.part_path(), dir.path / "series.csv.gz.part");
  EXPECT_TRUE(file.is_open());
  // in blocks of odd sizes, as a recorder's rows fall
  for (std::size_t at = 0; at < text.size(); at += 65543)
    file.write(text.data() + at, std::min<std::size_t>(65543, text.size() - at));
  EXPECT_TRUE(fs::exists(file.part_path()));
  EXPECT_FALSE(fs::exists(path));
  file.commit();
  EXPECT_FALSE(file.is_open());
  EXPECT_FALSE(fs::exists(file.part_path()));
  const std::string bytes = slurp(path);
  ASSERT_GE(bytes.size(), 18u);
  EXPECT_EQ(bytes.substr(0, 3), "\x1f\x8b\x08");
  EXPECT_LT(bytes.size(), text.size() / 2);
  EXPECT_EQ(gzread_all(path), text);
  EXPECT_EQ(read_text(path), text);
  EXPECT_THROW(file.write("more"), std::logic_error);
  EXPECT_THROW(file.commit(), std::logic_error);
}

TEST_P(GzipFileTest, EveryLevelAndTheEmptyText) {
  TempDir dir(name("levels"));
  const std::string text = csv_rows(2000);
  std::size_t fastest = 0, smallest = 0;
  for (int level : {1, 6, 9}) {
    const fs::path path = dir.path / ("l" + std::to_string(level));
    write_gzip_file_atomically(path, text, options(level));
    EXPECT_EQ(gzread_all(path), text) << level;
    EXPECT_EQ(read_text(path), text) << level;
    (level == 1 ? fastest : smallest) = fs::file_size(path);
  }
  EXPECT_LT(smallest, fastest);
  write_gzip_file_atomically(dir.path / "empty.gz", "", options());
  EXPECT_EQ(gzread_all(dir.path / "empty.gz"), "");
  EXPECT_EQ(read_text(dir.path / "empty.gz"), "");
  for (int level : {0, 10})
    EXPECT_THROW(GzipFile(dir.path / "bad.gz", options(level)), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir.path / "bad.gz.part"));
}

TEST_P(GzipFileTest, AnAbandonedFileLeavesTheOldOneAlone) {
  TempDir dir(name("abandon"));
  const fs::path path = dir.path / "series.csv.gz";
  write_gzip_file_atomically(path, "old\n");
  {
    GzipFile file(path, options());
    file.write(csv_rows(5000));
    EXPECT_TRUE(fs::exists(dir.path / "series.csv.gz.part"));
  }
  EXPECT_FALSE(fs::exists(dir.path / "series.csv.gz.part"));
  EXPECT_EQ(read_text(path), "old\n");
}

TEST_P(GzipFileTest, MovesHandTheFileOver) {
  TempDir dir(name("move"));
  GzipFile a(dir.path / "a.gz", options());
  a.write("a");
  GzipFile b(std::move(a));
  EXPECT_FALSE(a.is_open());  // NOLINT(bugprone-use-after-move): the moved-from state is defined
  EXPECT_THROW(a.write("x"), std::logic_error);  // NOLINT(bugprone-use-after-move)
  b.write("b");
  GzipFile c(dir.path / "c.gz", options());
  c.write(csv_rows(5000));
  c = std::move(b);
  EXPECT_FALSE(fs::exists(dir.path / "c.gz.part"));
  c.commit();
  EXPECT_EQ(read_text(dir.path / "a.gz"), "ab");
}

TEST_P(GzipFileTest, FailuresNameThePathAndTheReason) {
  TempDir dir(name("fail"));
  const fs::path nowhere = dir.path / "missing" / "x.csv.gz";
  const std::string open = error_of([&] { GzipFile file(nowhere, options()); });
  EXPECT_NE(open.find(nowhere.string() + ".part"), std::string::npos) << open;
  EXPECT_NE(open.find("No such file or directory"), std::string::npos) << open;
}

TEST_P(GzipFileTest, AFailedWriteIsNeverCommitted) {
  // output buffers of incompressible bytes: the file is written, and fails, before commit; in
  // the background a later write() or commit() reports it, and each call after that again
  TempDir dir(name("efbig"));
  const fs::path path = dir.path / "big.csv.gz";
  std::vector<std::string> errors;
  with_file_size_limit(100, [&] {
    GzipFile file(path, options());
    const std::string block = noise(200000);
    for (int i = 0; i < 3; ++i) errors.push_back(error_or_none([&] { file.write(block); }));
    errors.push_back(error_or_none([&] { file.commit(); }));
    EXPECT_FALSE(file.is_open());
  });
  if (!GetParam()) {
    EXPECT_NE(errors.front(), "");
  }
  const std::string& last = errors.back();
  EXPECT_NE(last.find("big.csv.gz.part: File too large"), std::string::npos) << last;
  const auto first = std::find_if(errors.begin(), errors.end(), [](auto& e) { return !e.empty(); });
  for (auto e = first; e != errors.end(); ++e) EXPECT_EQ(*e, last);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir.path / "big.csv.gz.part"));
}

TEST_P(GzipFileTest, AFailureInCommitLeavesNoFile) {
  // a short text stays in the buffers until commit, which then fails
  TempDir dir(name("efbig-commit"));
  const fs::path path = dir.path / "small.csv.gz";
  std::string commit;
  with_file_size_limit(10, [&] {
    GzipFile file(path, options());
    file.write(csv_rows(100));
    commit = error_of([&] { file.commit(); });
    EXPECT_THROW(file.commit(), std::logic_error);
  });
  EXPECT_NE(commit.find("small.csv.gz.part: File too large"), std::string::npos) << commit;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir.path / "small.csv.gz.part"));
}

TEST(ReadText, PlainFilesAsTheyAre) {
  TempDir dir("playful-gzip-plain");
  std::string bytes = "a\0b\n";
  bytes += std::string(100000, 'q');
  write_file_atomically(dir.path / "f.csv", bytes);
  EXPECT_EQ(read_text(dir.path / "f.csv"), bytes);
  write_file_atomically(dir.path / "one", "\x1f");
  EXPECT_EQ(read_text(dir.path / "one"), "\x1f");
  write_file_atomically(dir.path / "empty", "");
  EXPECT_EQ(read_text(dir.path / "empty"), "");
}

TEST(ReadText, GzipByTheMagicBytesWhateverTheName) {
  TempDir dir("playful-gzip-magic");
  const std::string text = csv_rows(3000);
  write_gzip_file_atomically(dir.path / "series.csv", text);
  EXPECT_EQ(read_text(dir.path / "series.csv"), text);
  // two members one after the other read as one text, as zcat reads them
  const std::string a = slurp(dir.path / "series.csv");
  write_gzip_file_atomically(dir.path / "tail.gz", "more\n");
  write_file_atomically(dir.path / "two.gz", a + slurp(dir.path / "tail.gz"));
  EXPECT_EQ(read_text(dir.path / "two.gz"), text + "more\n");
  EXPECT_EQ(gzread_all(dir.path / "two.gz"), text + "more\n");
}

TEST(ReadText, FailuresSayWhy) {
  TempDir dir("playful-gzip-read-fail");
  auto failure_of = [](const fs::path& p) {
    try {
      read_text(p);
    } catch (const ReadError& e) {
      EXPECT_EQ(e.path(), p);
      EXPECT_EQ(std::string(e.what()), "cannot read '" + p.string() + "': " + e.detail());
      return std::make_pair(e.reason(), e.detail());
    }
    ADD_FAILURE() << "no ReadError for " << p;
    return std::make_pair(ReadError::Reason::unreadable, std::string());
  };
  using Reason = ReadError::Reason;
  EXPECT_EQ(failure_of(dir.path / "none.gz").first, Reason::missing);
  EXPECT_EQ(failure_of(dir.path / "none" / "x.gz").first, Reason::missing);
  EXPECT_EQ(failure_of(dir.path).first, Reason::not_a_file);
  EXPECT_EQ(failure_of("/dev/null").first, Reason::not_a_file);

  // a truncated file, flipped bytes, and garbage after a member
  const std::string text = csv_rows(3000);
  write_gzip_file_atomically(dir.path / "whole.gz", text);
  const std::string bytes = slurp(dir.path / "whole.gz");
  write_file_atomically(dir.path / "cut.gz", bytes.substr(0, bytes.size() / 2));
  write_file_atomically(dir.path / "magic.gz", bytes.substr(0, 2));
  std::string flipped = bytes;
  for (std::size_t i = 20; i < 60; ++i) flipped[i] = static_cast<char>(~flipped[i]);
  write_file_atomically(dir.path / "flipped.gz", flipped);
  write_file_atomically(dir.path / "trailing.gz", bytes + "garbage");
  for (const char* name : {"cut.gz", "magic.gz", "flipped.gz", "trailing.gz"}) {
    const auto [reason, detail] = failure_of(dir.path / name);
    EXPECT_EQ(reason, Reason::unreadable) << name;
    EXPECT_EQ(detail.rfind("damaged gzip data: ", 0), 0u) << name << ": " << detail;
  }
  EXPECT_EQ(failure_of(dir.path / "cut.gz").second, "damaged gzip data: unexpected end of file");
}

namespace {

// every line LineReader gives for `path`, each followed by '\n'
std::string lines_of(const fs::path& path, std::size_t* count = nullptr) {
  LineReader reader(path);
  std::string text;
  std::string_view line;
  while (reader.next(line)) {
    text += line;
    text += '\n';
  }
  if (count) *count = reader.line_number();
  return text;
}

}  // namespace

TEST(LineReader, PlainAndGzipFilesGiveTheSameLines) {
  TempDir dir("playful-line-reader");
  // rows enough for several blocks of 1 MB, and a last line without its newline
  const std::string text = csv_rows(120000) + "last";
  write_file_atomically(dir.path / "plain.csv", text);
  write_gzip_file_atomically(dir.path / "packed.csv.gz", text);
  ASSERT_GT(text.size(), std::size_t{3} << 20);
  std::size_t plain = 0, packed = 0;
  EXPECT_EQ(lines_of(dir.path / "plain.csv", &plain), text + "\n");
  EXPECT_EQ(lines_of(dir.path / "packed.csv.gz", &packed), text + "\n");
  EXPECT_EQ(plain, 120002u);
  EXPECT_EQ(packed, plain);
  // empty lines are lines; an empty file has none
  write_file_atomically(dir.path / "blank", "\n\nx\n");
  std::size_t blank = 0;
  EXPECT_EQ(lines_of(dir.path / "blank", &blank), "\n\nx\n");
  EXPECT_EQ(blank, 3u);
  write_file_atomically(dir.path / "empty", "");
  EXPECT_EQ(lines_of(dir.path / "empty"), "");
}

TEST(LineReader, ALineLongerThanItsBlock) {
  TempDir dir("playful-line-reader-long");
  const std::string longest(std::size_t{5} << 20, 'w');
  const std::string text = "a\n" + longest + "\nb\n";
  write_gzip_file_atomically(dir.path / "long.gz", text);
  LineReader reader(dir.path / "long.gz");
  std::string_view line;
  ASSERT_TRUE(reader.next(line));
  EXPECT_EQ(line, "a");
  ASSERT_TRUE(reader.next(line));
  EXPECT_EQ(line.size(), longest.size());
  EXPECT_EQ(line, longest);
  ASSERT_TRUE(reader.next(line));
  EXPECT_EQ(line, "b");
  EXPECT_FALSE(reader.next(line));
  EXPECT_EQ(reader.line_number(), 3u);
}

TEST(LineReader, FailuresSayWhy) {
  TempDir dir("playful-line-reader-fail");
  auto failure_of = [](const fs::path& p) {
    try {
      lines_of(p);
    } catch (const ReadError& e) {
      EXPECT_EQ(e.path(), p);
      return std::make_pair(e.reason(), e.detail());
    }
    ADD_FAILURE() << "no ReadError for " << p;
    return std::make_pair(ReadError::Reason::unreadable, std::string());
  };
  using Reason = ReadError::Reason;
  EXPECT_EQ(failure_of(dir.path / "none.gz").first, Reason::missing);
  EXPECT_EQ(failure_of(dir.path).first, Reason::not_a_file);
  EXPECT_EQ(failure_of("/dev/null").first, Reason::not_a_file);
  // a truncated file and flipped bytes are damaged data
  write_gzip_file_atomically(dir.path / "whole.gz", csv_rows(30000));
  const std::string bytes = slurp(dir.path / "whole.gz");
  write_file_atomically(dir.path / "cut.gz", bytes.substr(0, bytes.size() / 2));
  std::string flipped = bytes;
  for (std::size_t i = 20; i < 60; ++i) flipped[i] = static_cast<char>(~flipped[i]);
  write_file_atomically(dir.path / "flipped.gz", flipped);
  for (const char* name : {"cut.gz", "flipped.gz"}) {
    const auto [reason, detail] = failure_of(dir.path / name);
    EXPECT_EQ(reason, Reason::unreadable) << name;
    EXPECT_EQ(detail.rfind("damaged gzip data: ", 0), 0u) << name << ": " << detail;
  }
  EXPECT_EQ(failure_of(dir.path / "cut.gz").second, "damaged gzip data: unexpected end of file");
}
