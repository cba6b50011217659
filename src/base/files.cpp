// files.cpp: the atomic writer on a raw file descriptor, the gzip writer on top of it, and the
// whole-file readers.
#include "playful/base/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace playful::base {

namespace {

std::runtime_error write_error(const std::filesystem::path& path, int e) {
  return std::runtime_error("cannot write " + path.string() + ": " + std::strerror(e));
}

// the most bytes handed to zlib at once (its counts are 32-bit)
constexpr std::size_t kZlibChunk = std::size_t{1} << 30;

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
      failed_errno_(std::exchange(other.failed_errno_, 0)),
      written_(std::exchange(other.written_, 0)),
      reserved_(std::exchange(other.reserved_, false)) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    drop();
    path_ = std::move(other.path_);
    part_ = std::move(other.part_);
    fd_ = std::exchange(other.fd_, -1);
    failed_errno_ = std::exchange(other.failed_errno_, 0);
    written_ = std::exchange(other.written_, 0);
    reserved_ = std::exchange(other.reserved_, false);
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
    written_ += static_cast<std::size_t>(n);
  }
}

bool AtomicFile::reserve(std::size_t bytes) {
  if (fd_ < 0) throw std::logic_error("AtomicFile " + path_.string() + ": already committed");
  if (::posix_fallocate(fd_, static_cast<off_t>(written_), static_cast<off_t>(bytes)) != 0)
    return false;
  reserved_ = true;
  return true;
}

void AtomicFile::commit() {
  if (fd_ < 0) throw std::logic_error("AtomicFile " + path_.string() + ": already committed");
  if (failed_errno_ != 0) {
    const int e = failed_errno_;
    drop();
    throw write_error(part_, e);
  }
  // the reserved room that was not written goes back
  if (reserved_ && ::ftruncate(fd_, static_cast<off_t>(written_)) != 0) {
    const int t = errno;
    drop();
    throw write_error(part_, t);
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

// the compressor and its output buffer, on the heap: zlib's state points back at the z_stream,
// and the background thread at this object
struct GzipFile::Impl {
  static constexpr std::size_t kBuffer = std::size_t{1} << 16;  // bytes per block, in and out
  static constexpr std::size_t kSlots = 4;                      // input blocks in the hand-off
  std::filesystem::path path, part;
  std::optional<AtomicFile> file;  // reset when a failure drops it
  z_stream z{};
  bool z_open = false;
  std::vector<unsigned char> out;
  std::string failure;  // the first failure, thrown again by every later call

  // the hand-off to the background thread: a ring of input blocks, filled by write() in turn;
  // [head, head + count) are the compressor's (the one it works on included), the one after,
  // `tail`, is write()'s. `tail`, `filling` and the bytes of write()'s block are write()'s alone;
  // the rest is under `m`.
  struct Worker {
    std::array<std::vector<char>, kSlots> block;
    std::array<std::size_t, kSlots> size{};
    std::size_t head = 0, count = 0;
    std::size_t tail = 0, filling = 0;  // write()'s block, and the bytes in it
    bool stop = false;                  // commit(): compress what is handed over, then end
    bool abandon = false;               // the destructor: end now
    std::atomic<bool> failed{false};    // `failure` is set (by the thread, before this)
    std::mutex m;
    std::condition_variable cv;
    std::thread thread;
  };
  std::unique_ptr<Worker> worker;  // null: write() compresses itself

  Impl(const std::filesystem::path& p, const GzipOptions& options)
      : file(std::in_place, p), out(kBuffer) {
    path = file->path();
    part = file->part_path();
    // windowBits 15 + 16: a gzip wrapper; memLevel 8 is zlib's default
    const int strategy = options.strategy == GzipStrategy::runs      ? Z_RLE
                         : options.strategy == GzipStrategy::huffman ? Z_HUFFMAN_ONLY
                                                                     : Z_DEFAULT_STRATEGY;
    if (deflateInit2(&z, options.level, Z_DEFLATED, 15 + 16, 8, strategy) != Z_OK)
      throw std::runtime_error("cannot write " + part.string() +
                               ": zlib: " + (z.msg ? z.msg : "cannot start the compressor"));
    z_open = true;
    z.next_out = out.data();
    z.avail_out = static_cast<uInt>(out.size());
  }
  ~Impl() {
    stop_worker(true);
    if (z_open) deflateEnd(&z);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // starts the background thread, with its blocks
  void start_worker() {
    worker = std::make_unique<Worker>();
    for (auto& b : worker->block) b.resize(kBuffer);
    try {
      worker->thread = std::thread([this] { work(); });
    } catch (const std::system_error& e) {
      throw std::runtime_error("cannot write " + part.string() +
                               ": cannot start the compressing thread: " + e.what());
    }
  }
  // ends the background thread, after the blocks handed over (or at once when `abandon`)
  void stop_worker(bool abandon) {
    if (!worker || !worker->thread.joinable()) return;
    {
      const std::lock_guard lock(worker->m);
      worker->stop = true;
      worker->abandon = abandon;
    }
    worker->cv.notify_all();
    worker->thread.join();
  }
  // true once a write failed (on either thread)
  bool failed() const { return worker ? worker->failed.load() : !failure.empty(); }

  // the background thread: compresses the blocks handed over, in order
  void work() {
    Worker& w = *worker;
    std::unique_lock lock(w.m);
    for (;;) {
      w.cv.wait(lock, [&w] { return w.count > 0 || w.stop; });
      if (w.abandon || w.count == 0) return;
      const std::size_t i = w.head;
      const std::size_t n = w.size[i];
      lock.unlock();
      // after a failure the blocks are passed over, so that write() never waits for nothing
      if (!w.failed.load()) {
        try {
          compress(w.block[i].data(), n);
        } catch (const std::exception&) {
          w.failed.store(true);
        }
      }
      lock.lock();
      w.head = (i + 1) % kSlots;
      --w.count;
      w.cv.notify_all();
    }
  }
  // hands write()'s block over; then, unless `last`, waits for the next block to be free
  void hand_over(bool last) {
    Worker& w = *worker;
    std::unique_lock lock(w.m);
    w.size[w.tail] = w.filling;
    ++w.count;
    w.tail = (w.tail + 1) % kSlots;
    w.filling = 0;
    w.cv.notify_all();
    if (!last) w.cv.wait(lock, [&w] { return w.count < kSlots; });
  }
  // copies `size` bytes into write()'s blocks, handing each over when full
  void queue(const char* data, std::size_t size) {
    Worker& w = *worker;
    while (size > 0) {
      if (w.failed.load()) throw std::runtime_error(failure);
      const std::size_t n = std::min(size, kBuffer - w.filling);
      std::memcpy(w.block[w.tail].data() + w.filling, data, n);
      w.filling += n;
      data += n;
      size -= n;
      if (w.filling == kBuffer) hand_over(false);
    }
  }

  // remembers the failure `what` and throws it
  [[noreturn]] void fail(const std::string& what) {
    failure = what;
    throw std::runtime_error(failure);
  }
  // writes the full part of the output buffer to the file
  void drain() {
    const std::size_t used = out.size() - z.avail_out;
    if (used == 0) return;
    try {
      file->write(reinterpret_cast<const char*>(out.data()), used);
    } catch (const std::runtime_error& e) {
      fail(e.what());
    }
    z.next_out = out.data();
    z.avail_out = static_cast<uInt>(out.size());
  }
  // deflates the pending input (Z_NO_FLUSH) or everything to the stream's end (Z_FINISH)
  void deflate_pending(int flush) {
    for (;;) {
      const int r = deflate(&z, flush);
      if (r == Z_STREAM_ERROR)
        fail("cannot write " + part.string() + ": zlib: " + (z.msg ? z.msg : "stream error"));
      if (z.avail_out == 0) {
        drain();
        continue;
      }
      if (flush == Z_FINISH ? r == Z_STREAM_END : z.avail_in == 0) return;
    }
  }
  // compresses `size` bytes into the output buffer, writing it out whenever it is full
  void compress(const char* data, std::size_t size) {
    while (size > 0) {
      const std::size_t n = std::min(size, kZlibChunk);
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
      z.avail_in = static_cast<uInt>(n);
      deflate_pending(Z_NO_FLUSH);
      data += n;
      size -= n;
    }
  }
};

GzipFile::GzipFile(const std::filesystem::path& path, const GzipOptions& options) {
  if (options.level < 1 || options.level > 9)
    throw std::invalid_argument("GzipFile " + path.string() + ": level " +
                                std::to_string(options.level) + " is not in 1 .. 9");
  impl_ = std::make_unique<Impl>(path, options);
  if (options.background) impl_->start_worker();
}

GzipFile::~GzipFile() = default;
GzipFile::GzipFile(GzipFile&& other) noexcept = default;
GzipFile& GzipFile::operator=(GzipFile&& other) noexcept = default;

bool GzipFile::is_open() const { return impl_ && impl_->file && impl_->file->is_open(); }

const std::filesystem::path& GzipFile::path() const {
  static const std::filesystem::path none;
  return impl_ ? impl_->path : none;
}

const std::filesystem::path& GzipFile::part_path() const {
  static const std::filesystem::path none;
  return impl_ ? impl_->part : none;
}

void GzipFile::write(const char* data, std::size_t size) {
  if (!is_open()) throw std::logic_error("GzipFile " + path().string() + ": already committed");
  Impl& g = *impl_;
  if (g.failed()) throw std::runtime_error(g.failure);
  if (g.worker)
    g.queue(data, size);
  else
    g.compress(data, size);
}

void GzipFile::commit() {
  if (!is_open()) throw std::logic_error("GzipFile " + path().string() + ": already committed");
  Impl& g = *impl_;
  // the background thread compresses what it was handed, then ends; the stream's end is
  // written here. A failure drops the part file before it is reported.
  try {
    if (g.worker) {
      if (g.worker->filling > 0 && !g.failed()) g.hand_over(true);
      g.stop_worker(false);
    }
    if (g.failed()) throw std::runtime_error(g.failure);
    g.z.avail_in = 0;
    g.deflate_pending(Z_FINISH);
    g.drain();
  } catch (...) {
    g.file.reset();
    throw;
  }
  deflateEnd(&g.z);
  g.z_open = false;
  g.file->commit();
}

void write_gzip_file_atomically(const std::filesystem::path& path, std::string_view text,
                                const GzipOptions& options) {
  GzipFile file(path, options);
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

ReadError::ReadError(const std::filesystem::path& path, Reason reason, std::string detail)
    : std::runtime_error("cannot read '" + path.string() + "': " + detail),
      path_(path),
      reason_(reason),
      detail_(std::move(detail)) {}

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

std::string read_text(const std::filesystem::path& path) {
  std::string data = read_file(path);
  const auto byte = [&data](std::size_t i) { return static_cast<unsigned char>(data[i]); };
  if (data.size() < 2 || byte(0) != 0x1f || byte(1) != 0x8b) return data;

  // inflate member after member (windowBits 15 + 16: gzip only) into a growing string
  auto damaged = [&path](const char* why) {
    return ReadError(path, ReadError::Reason::unreadable, std::string("damaged gzip data: ") + why);
  };
  z_stream z{};
  if (inflateInit2(&z, 15 + 16) != Z_OK) throw damaged(z.msg ? z.msg : "cannot start zlib");
  struct End {
    z_stream& z;
    ~End() { inflateEnd(&z); }
  } end{z};
  std::string text(std::max<std::size_t>(4 * data.size(), 1 << 16), '\0');
  std::size_t in = 0, used = 0;
  for (;;) {
    if (used == text.size()) text.resize(2 * text.size());
    const std::size_t in_now = std::min(data.size() - in, kZlibChunk);
    const std::size_t out_now = std::min(text.size() - used, kZlibChunk);
    z.next_in = reinterpret_cast<Bytef*>(data.data() + in);
    z.avail_in = static_cast<uInt>(in_now);
    z.next_out = reinterpret_cast<Bytef*>(text.data() + used);
    z.avail_out = static_cast<uInt>(out_now);
    const int r = inflate(&z, Z_NO_FLUSH);
    in += in_now - z.avail_in;
    used += out_now - z.avail_out;
    if (r == Z_STREAM_END) {
      if (in == data.size()) break;
      inflateReset(&z);  // another member follows
      continue;
    }
    // no progress with all the input given: the file ends inside a member
    if (r == Z_BUF_ERROR && in == data.size()) throw damaged("unexpected end of file");
    if (r == Z_MEM_ERROR) throw damaged("out of memory");
    if (r != Z_OK && r != Z_BUF_ERROR) throw damaged(z.msg ? z.msg : "invalid data");
  }
  text.resize(used);
  return text;
}

// the open file (plain or gzip: zlib's gzread reads both) and the block read ahead
struct LineReader::Impl {
  static constexpr std::size_t kBlock = std::size_t{1} << 20;  // bytes read at once
  std::filesystem::path path;
  gzFile file = nullptr;
  std::vector<char> buffer = std::vector<char>(kBlock);
  std::size_t begin = 0, end = 0;  // the bytes not yet handed out
  bool at_end = false;
  ~Impl() {
    if (file) gzclose(file);
  }
  // reads more after the bytes kept (moved to the front, the buffer grown for a long line)
  void fill() {
    const std::size_t kept = end - begin;
    std::memmove(buffer.data(), buffer.data() + begin, kept);
    begin = 0;
    end = kept;
    if (end == buffer.size()) buffer.resize(2 * buffer.size());
    const std::size_t want = std::min(buffer.size() - end, kZlibChunk);
    const int n = gzread(file, buffer.data() + end, static_cast<unsigned>(want));
    if (n < 0) {
      int code = 0;
      const char* why = gzerror(file, &code);
      if (code == Z_ERRNO) throw ReadError(path, ReadError::Reason::unreadable, errno);
      throw ReadError(path, ReadError::Reason::unreadable,
                      std::string("damaged gzip data: ") + (why ? why : "invalid data"));
    }
    if (n == 0) {
      // the end of the input: zlib says Z_BUF_ERROR when it came inside a gzip member
      int code = 0;
      gzerror(file, &code);
      if (code == Z_BUF_ERROR)
        throw ReadError(path, ReadError::Reason::unreadable,
                        std::string("damaged gzip data: unexpected end of file"));
      at_end = true;
    }
    end += static_cast<std::size_t>(n);
  }
};

LineReader::LineReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  using Reason = ReadError::Reason;
  impl_->path = path;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    throw ReadError(path, e == ENOENT || e == ENOTDIR ? Reason::missing : Reason::unreadable, e);
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw ReadError(path, Reason::unreadable, e);
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw ReadError(path, Reason::not_a_file, 0);
  }
  // the file descriptor is the gzFile's from here on (gzclose closes it)
  impl_->file = gzdopen(fd, "rb");
  if (!impl_->file) {
    ::close(fd);
    throw ReadError(path, Reason::unreadable, std::string("cannot start zlib"));
  }
  gzbuffer(impl_->file, Impl::kBlock);
}

LineReader::~LineReader() = default;
LineReader::LineReader(LineReader&& other) noexcept = default;
LineReader& LineReader::operator=(LineReader&& other) noexcept = default;

bool LineReader::next(std::string_view& line) {
  Impl& r = *impl_;
  std::size_t scanned = r.begin;
  for (;;) {
    // a whole line in the bytes read ahead
    const char* data = r.buffer.data();
    const void* nl = std::memchr(data + scanned, '\n', r.end - scanned);
    if (nl) {
      const std::size_t stop = static_cast<std::size_t>(static_cast<const char*>(nl) - data);
      line = std::string_view(data + r.begin, stop - r.begin);
      r.begin = stop + 1;
      ++line_;
      return true;
    }
    if (r.at_end) {
      if (r.begin == r.end) return false;
      line = std::string_view(data + r.begin, r.end - r.begin);
      r.begin = r.end;
      ++line_;
      return true;
    }
    scanned = r.end - r.begin;
    r.fill();
  }
}

}  // namespace playful::base
