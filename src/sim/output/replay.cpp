// replay.cpp: the replay format (docs/viewer.md): the writer behind --replay and read_replay.
//
// A chunk holds up to kReplayChunkFrames frames of `channels` values. Before compression it is
//   "PLRC", u32 frames, u32 channels, f32 lo[channels], f32 hi[channels], u16 levels[channels],
//   the low bytes, then the high bytes, of u16 d[channels][frames]
// (little-endian), where channel c's value v in frame f is quantised to
// q = round((v - lo[c]) / (hi[c] - lo[c]) * levels[c]) and d holds q's differences along time
// (d[c][0] = q[c][0]; each difference r as a signed 16-bit number, zigzag-coded as
// (r << 1) ^ (r >> 15) so that small ones of either sign have a zero high byte). The channels of a
// frame: the first robot shape's position, every other's relative to it, each shape's quaternion
// (w, x, y, z), the series columns, the matrices row-major; their levels are the writer's k*Levels.
// The bytes are compressed with zlib and stored base64 in chunks/chunk_NNNNNN.js as
// `playfulReplay.chunk(N, "...");`, which a page opened from the file system can load with a script
// tag.
#include "playful/sim/output/replay.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "playful/base/files.hpp"
#include "playful/errors.hpp"
#include "playful/sim/output/recorder.hpp"
#include "sim/output/replay_writer.hpp"

namespace playful::sim {

// the viewer's page and script (replay_web.cpp, generated from web/ at build time)
extern const char* const kReplayIndexHtml;
extern const char* const kReplayViewerJs;
// three.js as the build embedded it (three_js.cpp), or empty
std::string_view embedded_three_js();

namespace {

constexpr std::uint32_t kChunkMagic = 0x43524c50;  // "PLRC", little-endian
constexpr int kPoseValues = 7;                     // position (3) and quaternion (4)
constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

const char* kind_name(ShapeKind k) {
  switch (k) {
    case ShapeKind::box:
      return "box";
    case ShapeKind::sphere:
      return "sphere";
    case ShapeKind::capsule:
      return "capsule";
    case ShapeKind::cylinder:
      return "cylinder";
    case ShapeKind::plane:
      return "plane";
  }
  return "box";
}

ShapeKind kind_of(const std::string& name, const std::string& where) {
  for (auto k : {ShapeKind::box, ShapeKind::sphere, ShapeKind::capsule, ShapeKind::cylinder,
                 ShapeKind::plane})
    if (name == kind_name(k)) return k;
  throw InputError(where + ": unknown shape kind '" + name + "'");
}

// the chunk's file name: chunks/chunk_000012.js
std::filesystem::path chunk_path(const std::filesystem::path& folder, std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "chunk_%06zu.js", index);
  return folder / "chunks" / name;
}

std::size_t raw_size(std::size_t frames, std::size_t channels) {
  return 12 + 10 * channels + 2 * channels * frames;
}

void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint32_t get_u32(const std::uint8_t* p) {
  return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
void put_f32(std::uint8_t* p, float v) {
  std::uint32_t u = 0;
  std::memcpy(&u, &v, 4);
  put_u32(p, u);
}
float get_f32(const std::uint8_t* p) {
  const std::uint32_t u = get_u32(p);
  float v = 0;
  std::memcpy(&v, &u, 4);
  return v;
}

// appends the base64 text of `data` to `out` (no allocation when reserved)
void base64_append(std::string& out, const std::uint8_t* data, std::size_t size) {
  std::size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    const std::uint32_t v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    for (int s : {18, 12, 6, 0}) out.push_back(kBase64[(v >> s) & 63]);
  }
  if (i < size) {
    const std::uint32_t v = (data[i] << 16) | (i + 1 < size ? data[i + 1] << 8 : 0);
    out.push_back(kBase64[(v >> 18) & 63]);
    out.push_back(kBase64[(v >> 12) & 63]);
    out.push_back(i + 1 < size ? kBase64[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
}

// the bytes of base64 `text`; throws std::runtime_error on a character that is not base64
std::vector<std::uint8_t> base64_decode(std::string_view text) {
  int value[256];
  std::fill(std::begin(value), std::end(value), -1);
  for (int i = 0; i < 64; ++i) value[static_cast<unsigned char>(kBase64[i])] = i;
  std::vector<std::uint8_t> out;
  out.reserve(text.size() / 4 * 3);
  std::uint32_t acc = 0;
  int bits = 0;
  for (char ch : text) {
    if (ch == '=') break;
    const int v = value[static_cast<unsigned char>(ch)];
    if (v < 0) throw std::runtime_error("not base64");
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>(acc >> bits));
    }
  }
  return out;
}

nlohmann::json shape_json(const SceneShape& s, bool with_pose) {
  nlohmann::json j{{"kind", kind_name(s.kind)},
                   {"size", {s.size[0], s.size[1], s.size[2]}},
                   {"colour", {s.colour.r, s.colour.g, s.colour.b, s.colour.a}},
                   {"group", s.group}};
  if (with_pose) {
    const auto q = rotation_quaternion(s.pose.rotation);
    j["position"] = {s.pose.position[0], s.pose.position[1], s.pose.position[2]};
    j["quaternion"] = {q[0], q[1], q[2], q[3]};
  }
  return j;
}

// three.js' CommonJS build: the file $PLAYFUL_THREE_JS names, else the one the build embedded;
// empty when neither is there
std::string three_js_source() {
  const char* env = std::getenv("PLAYFUL_THREE_JS");
  if (env && *env) {
    std::error_code ec;
    return std::filesystem::is_regular_file(env, ec) ? base::read_file(env) : std::string();
  }
  return std::string(embedded_three_js());
}

}  // namespace

std::array<double, 4> rotation_quaternion(const Mat3& r) {
  // Shepperd's method: the largest of the four squares first, for accuracy
  const double tr = r[0] + r[4] + r[8];
  std::array<double, 4> q{};
  if (tr > r[0] && tr > r[4] && tr > r[8]) {
    const double s = 2 * std::sqrt(1 + tr);
    q = {s / 4, (r[7] - r[5]) / s, (r[2] - r[6]) / s, (r[3] - r[1]) / s};
  } else if (r[0] >= r[4] && r[0] >= r[8]) {
    const double s = 2 * std::sqrt(1 + r[0] - r[4] - r[8]);
    q = {(r[7] - r[5]) / s, s / 4, (r[1] + r[3]) / s, (r[2] + r[6]) / s};
  } else if (r[4] >= r[8]) {
    const double s = 2 * std::sqrt(1 + r[4] - r[0] - r[8]);
    q = {(r[2] - r[6]) / s, (r[1] + r[3]) / s, s / 4, (r[5] + r[7]) / s};
  } else {
    const double s = 2 * std::sqrt(1 + r[8] - r[0] - r[4]);
    q = {(r[3] - r[1]) / s, (r[2] + r[6]) / s, (r[5] + r[7]) / s, s / 4};
  }
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double sign = q[0] < 0 ? -1.0 : 1.0;
  for (double& v : q) v *= sign / n;
  return q;
}

Mat3 quaternion_rotation(const std::array<double, 4>& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

// ---- the writer

struct ReplayWriter::Deflater {
  z_stream z{};
  Deflater() {
    if (deflateInit(&z, Z_DEFAULT_COMPRESSION) != Z_OK)
      throw std::runtime_error("replay: zlib: cannot start the compressor");
  }
  ~Deflater() { deflateEnd(&z); }
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
};

ReplayWriter::ReplayWriter(const Experiment& e, std::filesystem::path folder, double fps,
                           std::string program)
    : folder_(std::move(folder)),
      program_(std::move(program)),
      fps_(fps),
      period_(1.0 / fps),
      deflater_(std::make_unique<Deflater>()) {
  if (!kReplayFrameRate.contains(fps))
    throw std::invalid_argument("replay: fps " + format_real(fps) + " out of range");
  // the shapes: the robots' move, the environment's are stored once
  e.world().export_scene(scene_);
  has_ground_ = scene_.has_ground;
  first_ = scene_.shapes;
  for (std::size_t i = 0; i < scene_.shapes.size(); ++i)
    if (scene_.shapes[i].group > 0) moving_.push_back(i);
  scene_.shapes.reserve(scene_.shapes.size() + 16);
  // the series row without the entries of the matrices stored whole
  const auto brain = e.brain_matrices();
  for (int k = 0; k < 2 && brain.m[0]; ++k)
    matrices_.push_back({brain.names[k], static_cast<int>(brain.m[k]->rows()),
                         static_cast<int>(brain.m[k]->cols())});
  const auto all = series_columns(e);
  row_.assign(all.size(), 0.0);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const bool entry = std::any_of(matrices_.begin(), matrices_.end(), [&](const ReplayMatrix& m) {
      return all[i].rfind(m.name + "[", 0) == 0;
    });
    if (entry) continue;
    kept_.push_back(i);
    columns_.push_back(all[i]);
  }
  channels_ = kPoseValues * moving_.size() + kept_.size();
  for (const auto& m : matrices_) channels_ += static_cast<std::size_t>(m.rows * m.cols);
  // each channel's quantisation
  levels_.assign(channels_, kReplayMatrixLevels);
  for (std::size_t i = 0; i < kPoseValues * moving_.size(); ++i)
    levels_[i] = i < 3 ? kReplayBaseLevels : kReplayPoseLevels;
  for (std::size_t i = 0; i < kept_.size(); ++i)
    levels_[kPoseValues * moving_.size() + i] = columns_[i] == "t" ? kReplayBaseLevels
                                                : columns_[i].find('[') != std::string::npos
                                                    ? kReplayEntryLevels
                                                    : kReplayColumnLevels;
  matrix_every_ =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(fps / kReplayMatrixRate)));
  // every buffer once
  chunk_.assign(kReplayChunkFrames * channels_, 0.0f);
  held_.assign(channels_ - kPoseValues * moving_.size() - kept_.size(), 0.0f);
  raw_.assign(raw_size(kReplayChunkFrames, channels_), 0);
  packed_.assign(deflateBound(&deflater_->z, static_cast<uLong>(raw_.size())), 0);
  text_.reserve(packed_.size() / 3 * 4 + 64);
  std::filesystem::create_directories(folder_ / "chunks");
  three_ = three_js_source();
  if (three_.empty())
    std::cerr << "warning: --replay: three.js not found (this build has none embedded: "
                 "scripts/install-web.sh installs it before the build, or set PLAYFUL_THREE_JS "
                 "to three's build/three.cjs); the replay is written, but its page draws no 3-D "
                 "scene until that file is copied into replay/ as three.js\n";
  start_time_ = e.time();
  next_ = e.time();
}

ReplayWriter::~ReplayWriter() = default;

void ReplayWriter::observe(const Experiment& e) {
  if (e.time() + 1e-9 < next_) return;
  record(e);
}

void ReplayWriter::record(const Experiment& e) {
  if (finished_) return;
  if (frames_ == 0) start_time_ = e.time();
  // the next frame is a whole number of periods after the first, so no rounding accumulates
  next_ = start_time_ + static_cast<double>(frames_ + 1) * period_;
  float* v = chunk_.data() + in_chunk_ * channels_;
  // the robot shapes' poses (a shape that went missing keeps its first pose)
  scene_.clear();
  e.world().export_scene(scene_);
  // (every shape after the first relative to the first, whose parts stay near it)
  Vec3 base{0, 0, 0};
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    const std::size_t i = moving_[k];
    const Pose& p = i < scene_.shapes.size() ? scene_.shapes[i].pose : first_[i].pose;
    if (k == 0) base = p.position;
    const auto q = rotation_quaternion(p.rotation);
    for (int j = 0; j < 3; ++j)
      *v++ = static_cast<float>(k == 0 ? p.position[j] : p.position[j] - base[j]);
    for (double x : q) *v++ = static_cast<float>(x);
  }
  // the series row's kept columns, then the matrices
  series_row(e, row_);
  for (std::size_t i : kept_) *v++ = static_cast<float>(row_[i]);
  // the matrices every matrix_every_ frames, held in between (a brain swapped for one without
  // them, by set_controller, gives zeros)
  if (frames_ % matrix_every_ == 0) {
    const auto brain = e.brain_matrices();
    bool same = (brain.m[0] ? 2u : 0u) == matrices_.size();
    for (std::size_t k = 0; same && k < matrices_.size(); ++k)
      same = brain.m[k]->rows() == matrices_[k].rows && brain.m[k]->cols() == matrices_[k].cols;
    float* h = held_.data();
    for (std::size_t k = 0; same && k < matrices_.size(); ++k)
      for (Eigen::Index i = 0; i < brain.m[k]->rows(); ++i)
        for (Eigen::Index j = 0; j < brain.m[k]->cols(); ++j)
          *h++ = static_cast<float>((*brain.m[k])(i, j));
    if (!same) std::fill(held_.begin(), held_.end(), 0.0f);
  }
  std::copy(held_.begin(), held_.end(), v);
  ++in_chunk_;
  ++frames_;
  if (in_chunk_ == kReplayChunkFrames) write_chunk();
}

void ReplayWriter::write_chunk() {
  if (in_chunk_ == 0) return;
  const std::size_t n = in_chunk_, c = channels_;
  std::uint8_t* p = raw_.data();
  put_u32(p, kChunkMagic);
  put_u32(p + 4, static_cast<std::uint32_t>(n));
  put_u32(p + 8, static_cast<std::uint32_t>(c));
  std::uint8_t* lo_bytes = p + 12;
  std::uint8_t* hi_bytes = lo_bytes + 4 * c;
  std::uint8_t* level_bytes = hi_bytes + 4 * c;
  std::uint8_t* low = level_bytes + 2 * c;
  std::uint8_t* high = low + c * n;
  // each channel's range over the chunk, then its quantised values' differences along time
  for (std::size_t ch = 0; ch < c; ++ch) {
    float lo = 0, hi = 0;
    bool any = false;
    for (std::size_t f = 0; f < n; ++f) {
      const float x = chunk_[f * c + ch];
      if (!std::isfinite(x)) continue;
      lo = any ? std::min(lo, x) : x;
      hi = any ? std::max(hi, x) : x;
      any = true;
    }
    put_f32(lo_bytes + 4 * ch, lo);
    put_f32(hi_bytes + 4 * ch, hi);
    const double levels = levels_[ch];
    level_bytes[2 * ch] = static_cast<std::uint8_t>(levels_[ch] & 0xff);
    level_bytes[2 * ch + 1] = static_cast<std::uint8_t>(levels_[ch] >> 8);
    const double scale = hi > lo ? levels / (static_cast<double>(hi) - lo) : 0.0;
    std::uint16_t last = 0;
    for (std::size_t f = 0; f < n; ++f) {
      const float x = chunk_[f * c + ch];
      const double q = std::isfinite(x) ? std::round((x - static_cast<double>(lo)) * scale) : 0.0;
      const auto qi = static_cast<std::uint16_t>(std::clamp(q, 0.0, levels));
      const auto r = static_cast<std::int16_t>(static_cast<std::uint16_t>(qi - last));
      const auto d = static_cast<std::uint16_t>((r << 1) ^ (r >> 15));
      last = qi;
      low[ch * n + f] = static_cast<std::uint8_t>(d & 0xff);
      high[ch * n + f] = static_cast<std::uint8_t>(d >> 8);
    }
  }
  // compressed, base64 in a script
  z_stream& z = deflater_->z;
  deflateReset(&z);
  z.next_in = raw_.data();
  z.avail_in = static_cast<uInt>(raw_size(n, c));
  z.next_out = packed_.data();
  z.avail_out = static_cast<uInt>(packed_.size());
  if (deflate(&z, Z_FINISH) != Z_STREAM_END)
    throw std::runtime_error("replay: zlib: cannot compress a chunk");
  text_.clear();
  text_ += "playfulReplay.chunk(" + std::to_string(chunks_) + ",\"";
  base64_append(text_, packed_.data(), z.total_out);
  text_ += "\");\n";
  base::write_file_atomically(chunk_path(folder_, chunks_), text_);
  ++chunks_;
  in_chunk_ = 0;
}

void ReplayWriter::finish(const std::filesystem::path& modes_csv) {
  if (finished_) return;
  finished_ = true;
  write_chunk();
  nlohmann::json m;
  m["format"] = "playful-replay";
  m["version"] = kReplayFormatVersion;
  m["program"] = program_;
  m["fps"] = fps_;
  m["start_time"] = start_time_;
  m["frames"] = frames_;
  m["chunk_frames"] = kReplayChunkFrames;
  m["chunks"] = chunks_;
  m["channels"] = channels_;
  m["ground"] = has_ground_;
  m["shapes"] = nlohmann::json::array();
  for (std::size_t i : moving_) m["shapes"].push_back(shape_json(first_[i], false));
  m["environment"] = nlohmann::json::array();
  for (const auto& s : first_)
    if (s.group <= 0) m["environment"].push_back(shape_json(s, true));
  m["columns"] = columns_;
  m["matrices"] = nlohmann::json::array();
  for (const auto& x : matrices_)
    m["matrices"].push_back({{"name", x.name}, {"rows", x.rows}, {"cols", x.cols}});
  // where each part of a frame starts
  const std::size_t columns_at = kPoseValues * moving_.size();
  std::size_t at = columns_at + kept_.size();
  nlohmann::json matrix_at = nlohmann::json::array();
  for (const auto& x : matrices_) {
    matrix_at.push_back(at);
    at += static_cast<std::size_t>(x.rows * x.cols);
  }
  m["layout"] = {{"poses", 0}, {"columns", columns_at}, {"matrices", matrix_at}};
  m["quantisation"] = {{"base_position", kReplayBaseLevels}, {"poses", kReplayPoseLevels},
                       {"columns", kReplayColumnLevels},     {"entries", kReplayEntryLevels},
                       {"matrices", kReplayMatrixLevels},    {"matrix_every", matrix_every_}};
  // the modes timeline: modes.csv's start_s and label
  nlohmann::json modes = nlohmann::json::array();
  std::error_code ec;
  if (!modes_csv.empty() && std::filesystem::is_regular_file(modes_csv, ec)) {
    std::ifstream in(modes_csv);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const auto comma = line.find(',');
      const auto next = line.find(',', comma + 1);
      if (comma == std::string::npos) continue;
      modes.push_back({{"start", std::stod(line.substr(0, comma))},
                       {"label", line.substr(comma + 1, next - comma - 1)}});
    }
  }
  m["modes"] = modes;
  const std::string json = m.dump(1);
  base::write_file_atomically(folder_ / "manifest.json", json);
  base::write_file_atomically(folder_ / "manifest.js", "playfulReplay.manifest(" + json + ");\n");
  base::write_file_atomically(folder_ / "index.html", kReplayIndexHtml);
  base::write_file_atomically(folder_ / "viewer.js", kReplayViewerJs);
  // three.js' CommonJS build wrapped into a plain script that sets window.THREE
  if (!three_.empty())
    base::write_file_atomically(folder_ / "three.js",
                                "(function (exports) {\n" + three_ + "\n})(window.THREE = {});\n");
}

// ---- the reader

Pose Replay::pose(std::size_t frame, std::size_t shape) const {
  if (frame >= frames || shape >= shapes.size()) throw std::out_of_range("replay: pose");
  const float* v = values.data() + frame * channels + kPoseValues * shape;
  Pose p;
  p.position = {v[0], v[1], v[2]};
  p.rotation = quaternion_rotation({v[3], v[4], v[5], v[6]});
  return p;
}

double Replay::series(std::size_t frame, std::size_t column) const {
  if (frame >= frames || column >= columns.size()) throw std::out_of_range("replay: series");
  return values[frame * channels + kPoseValues * shapes.size() + column];
}

std::size_t Replay::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range("replay: no column '" + name + "'");
  return static_cast<std::size_t>(it - columns.begin());
}

std::span<const float> Replay::matrix(std::size_t frame, std::size_t k) const {
  if (frame >= frames || k >= matrices.size()) throw std::out_of_range("replay: matrix");
  std::size_t at = kPoseValues * shapes.size() + columns.size();
  for (std::size_t i = 0; i < k; ++i)
    at += static_cast<std::size_t>(matrices[i].rows * matrices[i].cols);
  return {values.data() + frame * channels + at,
          static_cast<std::size_t>(matrices[k].rows * matrices[k].cols)};
}

namespace {

SceneShape shape_from(const nlohmann::json& j, const std::string& where) {
  SceneShape s;
  s.kind = kind_of(j.at("kind").get<std::string>(), where);
  const auto size = j.at("size").get<std::vector<double>>();
  const auto colour = j.at("colour").get<std::vector<float>>();
  if (size.size() != 3 || colour.size() != 4)
    throw InputError(where + ": a shape's size or colour has the wrong length");
  s.size = {size[0], size[1], size[2]};
  s.colour = {colour[0], colour[1], colour[2], colour[3]};
  s.group = j.at("group").get<int>();
  if (j.contains("position")) {
    const auto p = j.at("position").get<std::vector<double>>();
    const auto q = j.at("quaternion").get<std::vector<double>>();
    if (p.size() != 3 || q.size() != 4)
      throw InputError(where + ": a shape's position or quaternion has the wrong length");
    s.pose.position = {p[0], p[1], p[2]};
    s.pose.rotation = quaternion_rotation({q[0], q[1], q[2], q[3]});
  }
  return s;
}

// decodes chunk `index` of `frames` frames into `out` (frames x channels)
void read_chunk(const std::filesystem::path& path, std::size_t index, std::size_t frames,
                std::size_t channels, std::size_t shapes, float* out) {
  const std::string where = "replay chunk '" + path.string() + "'";
  std::string text;
  try {
    text = base::read_file(path);
  } catch (const std::exception& e) {
    throw InputError(where + ": " + e.what());
  }
  const std::string head = "playfulReplay.chunk(" + std::to_string(index) + ",\"";
  const auto end = text.rfind('"');
  if (text.rfind(head, 0) != 0 || end == std::string::npos || end < head.size())
    throw InputError(where + ": not chunk " + std::to_string(index) + " of a replay");
  std::vector<std::uint8_t> packed;
  try {
    packed = base64_decode(std::string_view(text).substr(head.size(), end - head.size()));
  } catch (const std::exception&) {
    throw InputError(where + ": the data are not base64");
  }
  std::vector<std::uint8_t> raw(raw_size(frames, channels));
  uLongf size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &size, packed.data(), static_cast<uLong>(packed.size())) != Z_OK ||
      size != raw.size())
    throw InputError(where + ": damaged data (zlib), or not " + std::to_string(frames) +
                     " frames of " + std::to_string(channels) + " values");
  if (get_u32(raw.data()) != kChunkMagic || get_u32(raw.data() + 4) != frames ||
      get_u32(raw.data() + 8) != channels)
    throw InputError(where + ": its header does not match the manifest");
  const std::uint8_t* lo_bytes = raw.data() + 12;
  const std::uint8_t* hi_bytes = lo_bytes + 4 * channels;
  const std::uint8_t* level_bytes = hi_bytes + 4 * channels;
  const std::uint8_t* low = level_bytes + 2 * channels;
  const std::uint8_t* high = low + channels * frames;
  // the differences summed back, then scaled into the channel's range
  for (std::size_t c = 0; c < channels; ++c) {
    const double lo = get_f32(lo_bytes + 4 * c), hi = get_f32(hi_bytes + 4 * c);
    const double levels = level_bytes[2 * c] | (level_bytes[2 * c + 1] << 8);
    if (levels < 1) throw InputError(where + ": a channel without levels");
    std::uint16_t q = 0;
    for (std::size_t f = 0; f < frames; ++f) {
      const unsigned d = low[c * frames + f] | (high[c * frames + f] << 8);
      q = static_cast<std::uint16_t>(q + ((d >> 1) ^ (0u - (d & 1))));
      out[f * channels + c] = static_cast<float>(lo + (hi - lo) * q / levels);
    }
  }
  // the robot shapes after the first were stored relative to it
  for (std::size_t f = 0; f < frames && shapes > 0; ++f) {
    float* v = out + f * channels;
    for (std::size_t s = 1; s < shapes; ++s)
      for (int j = 0; j < 3; ++j) v[kPoseValues * s + j] += v[j];
  }
}

}  // namespace

Replay read_replay(const std::filesystem::path& folder) {
  const auto manifest_path = folder / "manifest.json";
  const std::string where = "replay manifest '" + manifest_path.string() + "'";
  std::string text;
  try {
    text = base::read_file(manifest_path);
  } catch (const std::exception& e) {
    throw InputError(where + ": " + e.what());
  }
  Replay r;
  std::size_t chunk_frames = 0, chunks = 0;
  try {
    const auto m = nlohmann::json::parse(text);
    if (m.at("format").get<std::string>() != "playful-replay")
      throw InputError(where + ": not a playful replay");
    r.version = m.at("version").get<int>();
    if (r.version != kReplayFormatVersion)
      throw InputError(where + ": format version " + std::to_string(r.version) + ", this is " +
                       std::to_string(kReplayFormatVersion));
    r.program = m.at("program").get<std::string>();
    r.fps = m.at("fps").get<double>();
    r.start_time = m.at("start_time").get<double>();
    r.frames = m.at("frames").get<std::size_t>();
    r.channels = m.at("channels").get<std::size_t>();
    r.has_ground = m.at("ground").get<bool>();
    chunk_frames = m.at("chunk_frames").get<std::size_t>();
    r.matrix_every = m.at("quantisation").at("matrix_every").get<std::size_t>();
    chunks = m.at("chunks").get<std::size_t>();
    for (const auto& s : m.at("shapes")) r.shapes.push_back(shape_from(s, where));
    for (const auto& s : m.at("environment")) r.environment.push_back(shape_from(s, where));
    r.columns = m.at("columns").get<std::vector<std::string>>();
    std::size_t expected = kPoseValues * r.shapes.size() + r.columns.size();
    for (const auto& x : m.at("matrices")) {
      r.matrices.push_back(
          {x.at("name").get<std::string>(), x.at("rows").get<int>(), x.at("cols").get<int>()});
      expected += static_cast<std::size_t>(r.matrices.back().rows * r.matrices.back().cols);
    }
    for (const auto& x : m.at("modes")) r.modes.push_back(x.at("label").get<std::string>());
    if (m.at("modes").size() > 1)
      r.modes_window =
          m["modes"][1].at("start").get<double>() - m["modes"][0]["start"].get<double>();
    if (expected != r.channels)
      throw InputError(where + ": " + std::to_string(r.channels) + " channels, the shapes, " +
                       "columns and matrices make " + std::to_string(expected));
    if (chunk_frames == 0 || chunks != (r.frames + chunk_frames - 1) / chunk_frames)
      throw InputError(where + ": " + std::to_string(chunks) + " chunks do not hold " +
                       std::to_string(r.frames) + " frames");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": " + e.what());
  }
  // the frames, chunk by chunk
  r.values.assign(r.frames * r.channels, 0.0f);
  for (std::size_t k = 0; k < chunks; ++k) {
    const std::size_t first = k * chunk_frames;
    const std::size_t n = std::min(chunk_frames, r.frames - first);
    read_chunk(chunk_path(folder, k), k, n, r.channels, r.shapes.size(),
               r.values.data() + first * r.channels);
  }
  // the shapes' poses are the first frame's
  for (std::size_t s = 0; s < r.shapes.size() && r.frames > 0; ++s) r.shapes[s].pose = r.pose(0, s);
  return r;
}

}  // namespace playful::sim
