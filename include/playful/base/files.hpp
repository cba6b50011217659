// files.hpp: files written atomically (under "<path>.part", renamed when complete), plain or
// gzip-compressed; whole files read into a string, gzip ones decompressed; and an owned file
// descriptor. Standard library, POSIX and zlib.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace playful::base {

/// An open file descriptor, closed when destroyed or reset. Move-only.
class UniqueFd {
 public:
  /// Owns `fd` (-1: nothing).
  explicit UniqueFd(int fd = -1) noexcept : fd_(fd) {}
  /// Closes the descriptor, if any.
  ~UniqueFd() { reset(); }
  /// Takes over `other`'s descriptor.
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  /// Closes this one's descriptor, then takes over `other`'s.
  UniqueFd& operator=(UniqueFd&& other) noexcept {
    reset(other.release());
    return *this;
  }
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;

  /// The descriptor, or -1.
  int get() const noexcept { return fd_; }
  /// Gives the descriptor up without closing it, leaving -1.
  int release() noexcept {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  /// Closes the descriptor, if any, and owns `fd` instead.
  void reset(int fd = -1) noexcept;

 private:
  int fd_;
};

/// A file written under "<path>.part" and renamed to `path` by commit(), so that `path` never
/// holds a partly written file, whatever happens to the writer. Destroyed uncommitted (an
/// exception, a failed write), it removes the part file. Writes go straight to the file, with
/// no buffer of its own: give it large blocks. Nothing is synced to disk. Move-only.
class AtomicFile {
 public:
  /// Creates (or truncates) "<path>.part". Throws std::runtime_error "cannot write <part>:
  /// <strerror>" when it cannot.
  explicit AtomicFile(const std::filesystem::path& path);
  /// Closes and removes the part file unless committed; never throws.
  ~AtomicFile();
  /// Takes over `other`'s file; `other` is left committed (it removes nothing).
  AtomicFile(AtomicFile&& other) noexcept;
  /// Drops this object's file (as the destructor does), then takes over `other`'s.
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends `size` bytes (retrying short writes and EINTR). Throws std::runtime_error "cannot
  /// write <part>: <strerror>"; after such a failure every write and commit() throws again.
  /// Throws std::logic_error after commit().
  void write(const char* data, std::size_t size);
  /// Appends `text`; as write(data, size).
  void write(std::string_view text) { write(text.data(), text.size()); }
  /// Allocates `bytes` of disk for the part file now (posix_fallocate), so that writing that
  /// much later cannot fail for want of space; commit() gives back what was not written.
  /// Returns false (and reserves nothing) when the file system refuses.
  bool reserve(std::size_t bytes);
  /// Closes the part file and renames it to `path`. Throws std::runtime_error with the path and
  /// strerror when closing or renaming fails (the part file is then removed), or when an earlier
  /// write failed; std::logic_error when already committed.
  void commit();

  /// True until commit() (or a move from this object).
  bool is_open() const { return fd_ >= 0; }
  /// The final name.
  const std::filesystem::path& path() const { return path_; }
  /// The name written until commit(): path() + ".part".
  const std::filesystem::path& part_path() const { return part_; }

 private:
  void drop() noexcept;
  std::filesystem::path path_, part_;
  int fd_ = -1;
  int failed_errno_ = 0;
  std::size_t written_ = 0;
  bool reserved_ = false;
};

/// Writes `text` to `path` atomically: to "<path>.part", then renamed. Throws
/// std::runtime_error with the path and strerror on failure (and leaves no part file).
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

/// What zlib's compressor looks for (its `strategy`); every one writes standard gzip.
enum class GzipStrategy {
  standard,  ///< repeated strings at any distance, then Huffman codes (Z_DEFAULT_STRATEGY)
  runs,      ///< only runs of one byte, then Huffman codes (Z_RLE): fast on text without long
             ///< repeats, such as a series' digits
  huffman,   ///< Huffman codes alone (Z_HUFFMAN_ONLY)
};

/// How a GzipFile compresses.
struct GzipOptions {
  /// zlib's compression level, 1 (fastest) to 9 (smallest); docs/performance.md has the
  /// measurements behind the defaults
  int level = 1;
  /// what the compressor looks for
  GzipStrategy strategy = GzipStrategy::standard;
  /// compress in a thread of the file's own: write() copies into one of four 64 KB blocks
  /// (allocated once) and hands each full one over, waiting only when all four are taken
  bool background = false;
};

/// A gzip file (RFC 1952, one member, no name and no time stamp in its header) written through
/// an AtomicFile: the same part file "<path>.part", renamed by commit(), removed when abandoned
/// or after a failed write. Compresses with zlib as it is written (or, with
/// GzipOptions::background, in a thread of its own), into an output buffer of 64 KB allocated
/// once; the compressor's own state is allocated once too. Give it large blocks. Not for use
/// from two threads at once. Move-only.
class GzipFile {
 public:
  /// Creates (or truncates) "<path>.part". Throws std::runtime_error "cannot write <part>:
  /// <strerror>" when it cannot, std::invalid_argument for a level outside 1 .. 9.
  explicit GzipFile(const std::filesystem::path& path, const GzipOptions& options = {});
  /// Removes the part file unless committed (ending the background thread first); never throws.
  ~GzipFile();
  /// Takes over `other`'s file; `other` is left committed (it removes nothing).
  GzipFile(GzipFile&& other) noexcept;
  /// Drops this object's file (as the destructor does), then takes over `other`'s.
  GzipFile& operator=(GzipFile&& other) noexcept;
  GzipFile(const GzipFile&) = delete;
  GzipFile& operator=(const GzipFile&) = delete;

  /// Compresses and appends `size` bytes. Throws std::runtime_error "cannot write <part>: <why>";
  /// after such a failure every write and commit() throws it again (in the background, a
  /// failed write is reported by a later write() or by commit()). Throws std::logic_error after
  /// commit().
  void write(const char* data, std::size_t size);
  /// Appends `text`; as write(data, size).
  void write(std::string_view text) { write(text.data(), text.size()); }
  /// Compresses what is left (waiting for the background thread), ends the stream, closes the
  /// part file and renames it to `path`, as AtomicFile::commit() does (and throws as it does).
  void commit();

  /// True until commit() (or a move from this object).
  bool is_open() const;
  /// The final name.
  const std::filesystem::path& path() const;
  /// The name written until commit(): path() + ".part".
  const std::filesystem::path& part_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes `text` to `path` gzip-compressed and atomically, as GzipFile does. Throws
/// std::runtime_error with the path and the reason on failure (and leaves no part file).
void write_gzip_file_atomically(const std::filesystem::path& path, std::string_view text,
                                const GzipOptions& options = {});

/// Why read_file failed. what() is "cannot read '<path>': <detail()>".
class ReadError : public std::runtime_error {
 public:
  /// The kinds of failure.
  enum class Reason {
    missing,     ///< no such file (or a folder on the way is missing)
    not_a_file,  ///< a folder, a device, a FIFO: anything but a regular file
    unreadable,  ///< opening or reading failed otherwise (permissions, I/O, damaged gzip data)
  };
  /// The failure to read `path`, with strerror(`errno_value`) as the detail (but for
  /// not_a_file).
  ReadError(const std::filesystem::path& path, Reason reason, int errno_value);
  /// The failure to read `path`, with `detail` saying what went wrong.
  ReadError(const std::filesystem::path& path, Reason reason, std::string detail);
  /// The kind of failure.
  Reason reason() const { return reason_; }
  /// The file that could not be read.
  const std::filesystem::path& path() const { return path_; }
  /// What went wrong, without the path: strerror, or "not a regular file".
  const std::string& detail() const { return detail_; }

 private:
  std::filesystem::path path_;
  Reason reason_;
  std::string detail_;
};

/// The whole content of the regular file `path`. Throws ReadError when it is missing, is not a
/// regular file or cannot be read.
std::string read_file(const std::filesystem::path& path);

/// The whole text of the regular file `path`: decompressed when the file is gzip (it starts
/// with gzip's magic bytes 1f 8b, whatever its name; concatenated members are read as one, as
/// zcat does), else as read_file returns it. Throws ReadError as read_file does, with the reason
/// unreadable and a detail "damaged gzip data: <zlib's message>" when the data do not decompress
/// (a truncated file included).
std::string read_text(const std::filesystem::path& path);

/// Reads the regular file `path` line by line, in blocks, without holding the whole file:
/// decompressed when it is gzip (by its magic bytes, as read_text; zlib's gzread, which passes
/// over bytes after the last member that are not gzip), else as it is. For series of hundreds of
/// megabytes. Move-only.
class LineReader {
 public:
  /// Opens `path`. Throws ReadError as read_file does (missing, not a regular file, unreadable).
  explicit LineReader(const std::filesystem::path& path);
  /// Closes the file.
  ~LineReader();
  /// Takes over `other`'s file.
  LineReader(LineReader&& other) noexcept;
  /// Closes this file, then takes over `other`'s.
  LineReader& operator=(LineReader&& other) noexcept;
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// Sets `line` to the next line, without its '\n' (a view valid until the next call); false
  /// at the end of the file. A last line without '\n' is a line. Throws ReadError (unreadable,
  /// "damaged gzip data: ..." for gzip data that do not decompress, a truncated file included).
  bool next(std::string_view& line);
  /// The number of the line `next` gave last, from 1.
  std::size_t line_number() const { return line_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t line_ = 0;
};

}  // namespace playful::base
