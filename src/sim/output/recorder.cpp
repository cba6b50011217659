#include "playful/sim/output/recorder.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "playful/base/files.hpp"

namespace playful::sim {

namespace {
constexpr std::size_t kBlock = 1 << 16;  // bytes written to the file at once

// series.csv.gz: zlib's fastest level, compressed in a thread of its own so that the step loop
// only copies its blocks (docs/performance.md, "Series compression", has the measurements)
constexpr base::GzipOptions kSeriesGzip{
    .level = 1, .strategy = base::GzipStrategy::standard, .background = true};

// the powers of ten that are exact doubles, and the digit pairs "00" to "99"
constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                               1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                               1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// a * 10^k with one correctly rounded operation, |k| <= 22
double scaled(double a, int k) { return k >= 0 ? a * kPow10[k] : a / kPow10[-k]; }

char* general9(char* out, double v) {
  return std::to_chars(out, out + 32, v, std::chars_format::general, 9).ptr;
}

// the nine decimal digits of q in [1e8, 1e9)
void nine_digits(char* d, std::uint32_t q) {
  d[0] = static_cast<char>('0' + q / 100000000u);
  const std::uint32_t r = q % 100000000u;
  std::memcpy(d + 1, kPairs + 2 * (r / 1000000u), 2);
  std::memcpy(d + 3, kPairs + 2 * (r / 10000u % 100u), 2);
  std::memcpy(d + 5, kPairs + 2 * (r / 100u % 100u), 2);
  std::memcpy(d + 7, kPairs + 2 * (r % 100u), 2);
}
}  // namespace

char* format_number(char* out, double v) {
  if (v == 0) {
    if (std::signbit(v)) *out++ = '-';
    *out++ = '0';
    return out;
  }
  // the fast path covers 1e-13 <= |v| < 1e30, where the scaling below is one rounding;
  // the rest (and nan, inf) goes to the standard library
  const double a = std::fabs(v);
  if (!(a >= 1e-13 && a < 1e30)) return general9(out, v);

  // the decimal exponent e from the binary one (floor of be log10 2, or one less than the true
  // one), then m = a 10^(8 - e) in [1e8, 1e9), within half an ulp (< 6e-8) of the exact value
  const int be = static_cast<int>((std::bit_cast<std::uint64_t>(a) >> 52) & 0x7ff) - 1023;
  int e = (be * 78913) >> 18;
  double m = scaled(a, 8 - e);
  if (m >= 1e9) {
    ++e;
    m = scaled(a, 8 - e);
  }
  if (!(m >= 99999999.0 && m < 1e9)) return general9(out, v);

  // round to nine digits; a fraction too close to one half to decide goes to the standard library
  auto q = static_cast<std::uint32_t>(m);
  const double frac = m - static_cast<double>(q);
  if (std::fabs(frac - 0.5) < 4e-7) return general9(out, v);
  q += frac > 0.5 ? 1u : 0u;
  if (q >= 1000000000u) {
    q = 100000000u;
    ++e;
  }
  if (q < 100000000u) return general9(out, v);
  char d[17] = {};
  nine_digits(d, q);
  int nd = 9;
  while (d[nd - 1] == '0') --nd;

  // %.9g: fixed for -4 <= e < 9, else d.ddde+XX; no trailing zeros. Copies of fixed length
  // (they may write past the end, within the 32 bytes) compile to a few stores.
  if (v < 0) *out++ = '-';
  if (e >= 0 && e < 9) {
    const int whole = e + 1;
    std::memcpy(out, d, 9);
    if (nd <= whole) return out + whole;
    std::memcpy(out + whole + 1, d + whole, 8);
    out[whole] = '.';
    return out + nd + 1;
  }
  if (e < 0 && e >= -4) {
    std::memcpy(out, "0.000", 5);
    out += 1 - e;
    std::memcpy(out, d, 9);
    return out + nd;
  }
  out[0] = d[0];
  out[1] = '.';
  std::memcpy(out + 2, d + 1, 8);
  out += nd > 1 ? nd + 1 : 1;
  const int x = e < 0 ? -e : e;
  out[0] = 'e';
  out[1] = e < 0 ? '-' : '+';
  std::memcpy(out + 2, kPairs + 2 * x, 2);
  return out + 4;
}

std::string_view series_format_name(SeriesFormat format) {
  return format == SeriesFormat::csv_gz ? "csv.gz" : "csv";
}

std::optional<SeriesFormat> parse_series_format(std::string_view name) {
  for (const auto f : {SeriesFormat::csv, SeriesFormat::csv_gz})
    if (name == series_format_name(f)) return f;
  return std::nullopt;
}

std::filesystem::path series_path(const std::filesystem::path& csv_path, SeriesFormat format) {
  return format == SeriesFormat::csv_gz ? std::filesystem::path(csv_path.string() + ".gz")
                                        : csv_path;
}

void write_series_file(const std::filesystem::path& csv_path, SeriesFormat format,
                       std::string_view csv) {
  if (format == SeriesFormat::csv_gz)
    base::write_gzip_file_atomically(series_path(csv_path, format), csv);
  else
    base::write_file_atomically(csv_path, csv);
}

std::vector<std::string> series_columns(const Experiment& e) {
  // time, sensors, motors, inspectables, reward, memory, body pose, ring
  std::vector<std::string> columns{"t"};
  for (const auto& n : e.robot().sensor_names()) columns.push_back("x_" + n);
  for (const auto& n : e.robot().motor_names()) columns.push_back("y_" + n);
  for (const auto& n : e.inspectable_names()) columns.push_back(n);
  // the hooks' columns: the reward and the learning factor, the memory's replay and gain
  for (const auto& h : e.hooks())
    for (const auto& n : h->series_names()) columns.push_back(n);
  for (const char* n : {"body_x", "body_y", "body_z", "body_up_z", "ring"}) columns.push_back(n);
  return columns;
}

void series_row(const Experiment& e, std::span<double> row) {
  std::size_t size = 1 + e.sensors().size() + e.motors().size() + e.inspectable_names().size() + 5;
  for (const auto& h : e.hooks()) size += h->series_names().size();
  if (row.size() != size)
    throw std::invalid_argument("series_row: " + std::to_string(row.size()) +
                                " entries for a row of " + std::to_string(size));
  double* v = row.data();
  *v++ = e.time();
  for (double x : e.sensors()) *v++ = x;
  for (double y : e.motors()) *v++ = y;
  for (double i : e.inspectables()) *v++ = i;
  for (const auto& h : e.hooks()) {
    const std::size_t k = h->series_names().size();
    h->series_values(std::span<double>(v, k));
    v += k;
  }
  const auto pose = e.robot().main_body().pose();
  *v++ = pose.position[0];
  *v++ = pose.position[1];
  *v++ = pose.position[2];
  *v++ = pose.rotation[8];
  *v++ = e.arena() ? e.arena()->ring(pose.position) : 0;
}

SeriesRecorder::SeriesRecorder(const Experiment& e, const std::filesystem::path& path,
                               double interval, SeriesFormat format)
    : interval_(interval), next_time_(e.time() + interval) {
  if (!(interval >= 0)) throw std::invalid_argument("recorder: negative interval");
  columns_ = series_columns(e);
  for (const auto& c : columns_)
    if (c.find(',') != std::string::npos) throw std::logic_error("column name with a comma: " + c);
  // one row can take up to 32 bytes per column
  buffer_.assign(kBlock + 32 * columns_.size() + 64, '\0');
  row_.assign(columns_.size(), 0.0);

  // the file under its part name until finish()
  if (format == SeriesFormat::csv_gz)
    gzip_ = std::make_unique<base::GzipFile>(series_path(path, format), kSeriesGzip);
  else
    file_ = std::make_unique<base::AtomicFile>(path);
  part_ = gzip_ ? gzip_->part_path() : file_->part_path();
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i];
  header += '\n';
  write_out(header.data(), header.size());
}

SeriesRecorder::~SeriesRecorder() { abandon(); }

void SeriesRecorder::abandon() {
  // the files' own destructors remove their part files
  file_.reset();
  gzip_.reset();
}

void SeriesRecorder::observe(const Experiment& e) {
  // one row per interval of simulated time
  if (e.time() + 1e-9 < next_time_) return;
  record(e);
  next_time_ += interval_;
  if (next_time_ < e.time()) next_time_ = e.time() + interval_;
}

void SeriesRecorder::append(double v) {
  char* p = format_number(buffer_.data() + used_, v);
  *p++ = ',';
  used_ = static_cast<std::size_t>(p - buffer_.data());
}

void SeriesRecorder::record(const Experiment& e) {
  if (!file_ && !gzip_) return;
  // the row's values, then formatted into the buffer
  series_row(e, row_);
  for (double x : row_) append(x);
  buffer_[used_ - 1] = '\n';
  if (listener_) listener_(row_);
  ++rows_;
  last_row_time_ = e.time();
  if (used_ >= kBlock) flush_buffer();
}

void SeriesRecorder::write_out(const char* data, std::size_t size) {
  if (gzip_)
    gzip_->write(data, size);
  else
    file_->write(data, size);
}

void SeriesRecorder::flush_buffer() {
  if (used_) write_out(buffer_.data(), used_);
  used_ = 0;
}

void SeriesRecorder::finish() {
  if (!file_ && !gzip_) return;
  // a failed write is reported again here; the part file goes with the recorder
  flush_buffer();
  const std::unique_ptr<base::AtomicFile> file = std::move(file_);
  const std::unique_ptr<base::GzipFile> gzip = std::move(gzip_);
  if (gzip)
    gzip->commit();
  else
    file->commit();
}

}  // namespace playful::sim
