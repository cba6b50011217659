// files.hpp: files written atomically (under "<path>.part", renamed when complete), whole files
// read into a string, and an owned file descriptor. Standard library and POSIX only.
#pragma once

#include <cstddef>
#include <filesystem>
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
};

/// Writes `text` to `path` atomically: to "<path>.part", then renamed. Throws
/// std::runtime_error with the path and strerror on failure (and leaves no part file).
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

/// Why read_file failed. what() is "cannot read '<path>': <detail()>".
class ReadError : public std::runtime_error {
 public:
  /// The kinds of failure.
  enum class Reason {
    missing,     ///< no such file (or a folder on the way is missing)
    not_a_file,  ///< a folder, a device, a FIFO: anything but a regular file
    unreadable,  ///< opening or reading failed otherwise (permissions, I/O)
  };
  /// The failure to read `path`, with strerror(`errno_value`) as the detail (but for
  /// not_a_file).
  ReadError(const std::filesystem::path& path, Reason reason, int errno_value);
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

}  // namespace playful::base
