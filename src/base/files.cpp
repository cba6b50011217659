// files.cpp: the atomic writer on a raw file descriptor, and the whole-file reader.
#include "playful/base/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

namespace playful::base {

namespace {

std::runtime_error write_error(const std::filesystem::path& path, int e) {
  return std::runtime_error("cannot write " + path.string() + ": " + std::strerror(e));
}

// closes `fd`, retrying nothing (a close interrupted on Linux has still closed); 0 or errno
int close_fd(int fd) { return ::close(fd) == 0 || errno == EINTR ? 0 : errno; }

}  // namespace

void UniqueFd::reset(int fd) noexcept {
  if (fd_ >= 0 && fd_ != fd) ::close(fd_);
  fd_ = fd;
}

AtomicFile::AtomicFile(const std::filesystem::path& path)
    : path_(path), part_(path.string() + ".part") {
  fd_ = ::open(part_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw write_error(part_, errno);
}

AtomicFile::~AtomicFile() { drop(); }

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : path_(std::move(other.path_)),
      part_(std::move(other.part_)),
      fd_(std::exchange(other.fd_, -1)),
      failed_errno_(std::exchange(other.failed_errno_, 0)) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    drop();
    path_ = std::move(other.path_);
    part_ = std::move(other.part_);
    fd_ = std::exchange(other.fd_, -1);
    failed_errno_ = std::exchange(other.failed_errno_, 0);
  }
  return *this;
}

void AtomicFile::drop() noexcept {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
  ::unlink(part_.c_str());
}

void AtomicFile::write(const char* data, std::size_t size) {
  if (fd_ < 0) throw std::logic_error("AtomicFile " + path_.string() + ": already committed");
  if (failed_errno_ != 0) throw write_error(part_, failed_errno_);
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      failed_errno_ = errno;
      throw write_error(part_, failed_errno_);
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

void AtomicFile::commit() {
  if (fd_ < 0) throw std::logic_error("AtomicFile " + path_.string() + ": already committed");
  if (failed_errno_ != 0) {
    const int e = failed_errno_;
    drop();
    throw write_error(part_, e);
  }
  // a failing close may be the first report of a failed write (NFS, a full disk)
  const int e = close_fd(std::exchange(fd_, -1));
  if (e != 0) {
    ::unlink(part_.c_str());
    throw write_error(part_, e);
  }
  if (std::rename(part_.c_str(), path_.c_str()) != 0) {
    const int r = errno;
    ::unlink(part_.c_str());
    throw write_error(path_, r);
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

ReadError::ReadError(const std::filesystem::path& path, Reason reason, int errno_value)
    : std::runtime_error("cannot read '" + path.string() + "': " +
                         (reason == Reason::not_a_file ? std::string("not a regular file")
                                                       : std::string(std::strerror(errno_value)))),
      path_(path),
      reason_(reason),
      detail_(reason == Reason::not_a_file ? "not a regular file" : std::strerror(errno_value)) {}

std::string read_file(const std::filesystem::path& path) {
  using Reason = ReadError::Reason;
  const UniqueFd file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  const int fd = file.get();
  if (fd < 0) {
    const int e = errno;
    throw ReadError(path, e == ENOENT || e == ENOTDIR ? Reason::missing : Reason::unreadable, e);
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw ReadError(path, Reason::unreadable, errno);
  if (!S_ISREG(st.st_mode)) throw ReadError(path, Reason::not_a_file, 0);
  // read to the end, whatever the size said (the file may grow meanwhile)
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t used = 0;
  for (;;) {
    if (used == text.size()) text.resize(text.size() + 4096);
    const ssize_t n = ::read(fd, text.data() + used, text.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw ReadError(path, Reason::unreadable, errno);
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  text.resize(used);
  return text;
}

}  // namespace playful::base
