#include "playful/sim/recorder.hpp"

#include <charconv>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace playful::sim {

namespace {
constexpr std::size_t kBlock = 1 << 16;  // bytes written to the file at once
}

SeriesRecorder::SeriesRecorder(const Experiment& e, const std::filesystem::path& path, double interval)
    : path_(path), part_(path.string() + ".part"), interval_(interval), next_time_(e.time() + interval) {
  if (!(interval >= 0)) throw std::invalid_argument("recorder: negative interval");
  // the columns: time, sensors, motors, inspectables, body pose, ring
  columns_.push_back("t");
  for (const auto& n : e.robot().sensor_names()) columns_.push_back("x_" + n);
  for (const auto& n : e.robot().motor_names()) columns_.push_back("y_" + n);
  for (const auto& n : e.controller().inspectable_names()) columns_.push_back(n);
  for (const char* n : {"body_x", "body_y", "body_z", "body_up_z", "ring"}) columns_.push_back(n);
  for (const auto& c : columns_)
    if (c.find(',') != std::string::npos) throw std::logic_error("column name with a comma: " + c);
  // one row can take up to 32 bytes per column
  buffer_.assign(kBlock + 32 * columns_.size() + 64, '\0');

  file_ = std::fopen(part_.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot write " + part_.string() + ": " + std::strerror(errno));
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i];
  header += '\n';
  std::fwrite(header.data(), 1, header.size(), file_);
}

SeriesRecorder::~SeriesRecorder() {
  try {
    finish();
  } catch (...) {
    // a destructor must not throw; finish() was the place to report it
  }
}

void SeriesRecorder::observe(const Experiment& e) {
  // one row per interval of simulated time
  if (e.time() + 1e-9 < next_time_) return;
  record(e);
  next_time_ += interval_;
  if (next_time_ < e.time()) next_time_ = e.time() + interval_;
}

void SeriesRecorder::append(double v) {
  char* b = buffer_.data() + used_;
  auto [p, ec] = std::to_chars(b, b + 30, v, std::chars_format::general, 9);
  if (ec != std::errc()) p = b;
  *p++ = ',';
  used_ = static_cast<std::size_t>(p - buffer_.data());
}

void SeriesRecorder::record(const Experiment& e) {
  if (!file_) return;
  // format the row into the buffer
  append(e.time());
  for (double v : e.sensors()) append(v);
  for (double v : e.motors()) append(v);
  for (double v : e.inspectables()) append(v);
  const auto pose = e.robot().main_body().pose();
  append(pose.position[0]);
  append(pose.position[1]);
  append(pose.position[2]);
  append(pose.rotation[8]);
  append(e.arena() ? e.arena()->ring(pose.position) : 0);
  buffer_[used_ - 1] = '\n';
  ++rows_;
  last_row_time_ = e.time();
  if (used_ >= kBlock) flush_buffer();
}

void SeriesRecorder::flush_buffer() {
  if (used_ && std::fwrite(buffer_.data(), 1, used_, file_) != used_)
    throw std::runtime_error("cannot write " + part_.string() + ": " + std::strerror(errno));
  used_ = 0;
}

void SeriesRecorder::finish() {
  if (!file_) return;
  flush_buffer();
  const bool ok = std::fflush(file_) == 0;
  std::fclose(file_);
  file_ = nullptr;
  if (!ok) throw std::runtime_error("cannot write " + part_.string());
  std::filesystem::rename(part_, path_);
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const auto tmp = std::filesystem::path(path.string() + ".part");
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw std::runtime_error("cannot write " + tmp.string());
    os << text;
    os.flush();
    if (!os) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace playful::sim
