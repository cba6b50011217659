// saving and restoring the homeokinetic brain as JSON: parameters (as exact text through the
// ParamTable), learned matrices, history buffers and step count. Doubles are written by
// nlohmann-json in shortest round-trip form, so a restored brain continues bit-identically.
#include <nlohmann/json.hpp>

#include "base/json_reader.hpp"
#include "playful/base/files.hpp"
#include "playful/control/homeokinesis.hpp"
#include "state_json.hpp"

namespace playful::control {

namespace {

using nlohmann::json;
using state::matrix;
using state::to_json_matrix;
using state::to_json_vector;
using state::vector;

constexpr const char* kFormat = "playful.homeokinesis.state";
constexpr int kVersion = 1;

std::string prefix(const std::string& source) { return "homeokinesis state " + source + ": "; }

}  // namespace

std::string Homeokinesis::state_json() const {
  // learned state, history and monitors
  json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["n"] = n_;
  j["m"] = m_;
  j["config"] = state::config_json(cfg_, "controller");
  j["t"] = t_;
  j["C"] = to_json_matrix(C_);
  j["h"] = to_json_vector(h_);
  j["A"] = to_json_matrix(A_);
  j["S"] = to_json_matrix(S_);
  j["b"] = to_json_vector(b_);
  j["A0"] = to_json_matrix(A0_);
  j["S0"] = to_json_matrix(S0_);
  j["b0"] = to_json_vector(b0_);
  j["v_avg"] = to_json_vector(v_avg_);
  j["x_buffer"] = to_json_matrix(x_buf_);
  j["y_buffer"] = to_json_matrix(y_buf_);
  j["E"] = E_;
  j["xi_norm"] = xi_norm_;
  j["feedback"] = feedback();
  j["skipped"] = skipped_;
  return j.dump(1);
}

void Homeokinesis::save_state(const std::filesystem::path& file) const {
  try {
    base::write_file_atomically(file, state_json() + "\n");
  } catch (const std::runtime_error& e) {
    throw InputError(prefix(file.string()) + e.what());
  }
}

Homeokinesis Homeokinesis::from_state_json(const std::string& text, const std::string& source) {
  const json root = base::JsonReader::parse(text, prefix(source));
  const base::JsonReader r(root, prefix(source));

  // header and shape
  r.check_header(kFormat, kVersion, "homeokinesis state");
  const std::uint64_t n = r.count("n");
  const std::uint64_t m = r.count("m");
  if (n == 0 || m == 0 || n > 100000 || m > 100000)
    r.fail_plain("bad sizes n = " + std::to_string(n) + ", m = " + std::to_string(m));

  // parameters, range-checked by the parameter table
  const auto cfg = state::read_config<HomeokinesisConfig>(r, "controller");

  // the matrices sized by n and m are read (their shape checked against the text) before the
  // brain allocates anything for them
  const auto ni = static_cast<Eigen::Index>(n);
  const auto mi = static_cast<Eigen::Index>(m);
  Eigen::MatrixXd C = matrix(r, "C", mi, ni);
  Eigen::MatrixXd S = matrix(r, "S", ni, ni);

  Homeokinesis brain(static_cast<std::size_t>(n), static_cast<std::size_t>(m), cfg);
  const auto slots = static_cast<Eigen::Index>(brain.buffer_size_);

  // learned state, history and monitors
  brain.t_ = r.count("t");
  brain.C_ = std::move(C);
  brain.h_ = vector(r, "h", mi);
  brain.A_ = matrix(r, "A", ni, mi);
  brain.S_ = std::move(S);
  brain.b_ = vector(r, "b", ni);
  brain.A0_ = matrix(r, "A0", ni, mi);
  brain.S0_ = matrix(r, "S0", ni, ni);
  brain.b0_ = vector(r, "b0", ni);
  brain.v_avg_ = vector(r, "v_avg", ni);
  brain.x_buf_ = matrix(r, "x_buffer", ni, slots);
  brain.y_buf_ = matrix(r, "y_buffer", mi, slots);
  brain.E_ = r.real("E");
  brain.xi_norm_ = r.real("xi_norm");
  brain.feedback_ = r.real("feedback");
  brain.feedback_stale_ = false;
  brain.skipped_ = r.count("skipped");
  return brain;
}

void Homeokinesis::restore_state_json(const std::string& text) {
  Homeokinesis brain = from_state_json(text, "checkpoint");
  if (brain.n_ != n_ || brain.m_ != m_)
    throw InputError("homeokinesis state checkpoint: " + std::to_string(brain.n_) +
                     " sensors and " + std::to_string(brain.m_) + " motors, this brain has " +
                     std::to_string(n_) + " and " + std::to_string(m_));
  *this = std::move(brain);
}

Homeokinesis Homeokinesis::load_state(const std::filesystem::path& file) {
  std::string text;
  try {
    text = base::read_file(file);
  } catch (const base::ReadError& e) {
    throw InputError(prefix(file.string()) + "cannot be read (" + e.detail() + ")");
  }
  return from_state_json(text, file.string());
}

}  // namespace playful::control
