// saving and restoring the homeokinetic brain as JSON: parameters (as exact text through the
// ParamTable), learned matrices, history buffers and step count. Doubles are written by
// nlohmann-json in shortest round-trip form, so a restored brain continues bit-identically.
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "playful/control/homeokinesis.hpp"

namespace playful::control {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "playful.homeokinesis.state";
constexpr int kVersion = 1;

json to_json_matrix(const Eigen::MatrixXd& a) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < a.cols(); ++j) row.push_back(a(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

json to_json_vector(const Eigen::VectorXd& a) {
  json out = json::array();
  for (Eigen::Index i = 0; i < a.size(); ++i) out.push_back(a(i));
  return out;
}

// reads one member of the state, with errors that name the file and the member
class Reader {
 public:
  Reader(const json& root, std::string source) : root_(root), source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("homeokinesis state " + source_ + ": " + what);
  }

  const json& member(const std::string& key) const {
    if (!root_.is_object()) fail("not a JSON object");
    auto it = root_.find(key);
    if (it == root_.end()) fail("missing '" + key + "'");
    return *it;
  }

  double real(const json& j, const std::string& key) const {
    if (!j.is_number()) fail("'" + key + "' is not a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail("'" + key + "' is not finite");
    return v;
  }

  double real(const std::string& key) const { return real(member(key), key); }

  std::uint64_t count(const std::string& key) const {
    const json& j = member(key);
    if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<long long>() >= 0))
      fail("'" + key + "' is not a non-negative integer");
    return j.get<std::uint64_t>();
  }

  Eigen::MatrixXd matrix(const std::string& key, Eigen::Index rows, Eigen::Index cols) const {
    const json& j = member(key);
    const std::string shape = std::to_string(rows) + " x " + std::to_string(cols);
    if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != rows)
      fail("'" + key + "' is not " + shape);
    Eigen::MatrixXd a(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i) {
      const json& row = j[static_cast<std::size_t>(i)];
      if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols)
        fail("'" + key + "' is not " + shape);
      for (Eigen::Index c = 0; c < cols; ++c) a(i, c) = real(row[static_cast<std::size_t>(c)], key);
    }
    return a;
  }

  Eigen::VectorXd vector(const std::string& key, Eigen::Index size) const {
    const json& j = member(key);
    if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != size)
      fail("'" + key + "' does not have " + std::to_string(size) + " entries");
    Eigen::VectorXd a(size);
    for (Eigen::Index i = 0; i < size; ++i) a(i) = real(j[static_cast<std::size_t>(i)], key);
    return a;
  }

 private:
  const json& root_;
  std::string source_;
};

}  // namespace

std::string Homeokinesis::state_json() const {
  // parameters as the exact text of the parameter table
  HomeokinesisConfig cfg = cfg_;
  ParamTable table;
  cfg.bind(table);
  json params = json::object();
  for (const auto& p : table.params()) params[p.name] = p.get();

  // learned state, history and monitors
  json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["n"] = n_;
  j["m"] = m_;
  j["config"] = params;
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
  const std::string text = state_json();
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError("homeokinesis state " + file.string() + ": cannot be opened for writing");
  out << text << '\n';
  out.close();
  if (!out) throw InputError("homeokinesis state " + file.string() + ": write failed");
}

Homeokinesis Homeokinesis::from_state_json(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError("homeokinesis state " + source + ": not valid JSON (" + e.what() + ")");
  }
  Reader r(root, source);

  // header and shape
  const json& format = r.member("format");
  if (!format.is_string() || format.get<std::string>() != kFormat)
    r.fail("not a homeokinesis state (format)");
  const json& version = r.member("version");
  if (!version.is_number_integer() || version.get<int>() != kVersion) r.fail("unsupported version");
  const std::uint64_t n = r.count("n");
  const std::uint64_t m = r.count("m");
  if (n == 0 || m == 0 || n > 100000 || m > 100000)
    r.fail("bad sizes n = " + std::to_string(n) + ", m = " + std::to_string(m));

  // parameters, range-checked by the parameter table
  HomeokinesisConfig cfg;
  {
    ParamTable table;
    cfg.bind(table);
    const json& params = r.member("config");
    if (!params.is_object()) r.fail("'config' is not an object");
    for (const auto& p : table.params())
      if (!params.contains(p.name)) r.fail("config misses '" + p.name + "'");
    for (auto it = params.begin(); it != params.end(); ++it) {
      if (!it.value().is_string()) r.fail("config '" + it.key() + "' is not a string");
      try {
        table.set(it.key(), it.value().get<std::string>());
      } catch (const InputError& e) {
        r.fail(std::string("config: ") + e.what());
      }
    }
  }

  // the matrices sized by n and m must be in the text before anything is allocated for them
  auto check_shape = [&](const std::string& key, std::uint64_t rows, std::uint64_t cols) {
    const json& j = r.member(key);
    const std::string shape = std::to_string(rows) + " x " + std::to_string(cols);
    if (!j.is_array() || j.size() != rows) r.fail("'" + key + "' is not " + shape);
    for (const auto& row : j)
      if (!row.is_array() || row.size() != cols) r.fail("'" + key + "' is not " + shape);
  };
  check_shape("C", m, n);
  check_shape("S", n, n);

  Homeokinesis brain(static_cast<std::size_t>(n), static_cast<std::size_t>(m), cfg);
  const Eigen::Index ni = brain.n_;
  const Eigen::Index mi = brain.m_;
  const auto slots = static_cast<Eigen::Index>(brain.buffer_size_);

  // learned state, history and monitors
  brain.t_ = r.count("t");
  brain.C_ = r.matrix("C", mi, ni);
  brain.h_ = r.vector("h", mi);
  brain.A_ = r.matrix("A", ni, mi);
  brain.S_ = r.matrix("S", ni, ni);
  brain.b_ = r.vector("b", ni);
  brain.A0_ = r.matrix("A0", ni, mi);
  brain.S0_ = r.matrix("S0", ni, ni);
  brain.b0_ = r.vector("b0", ni);
  brain.v_avg_ = r.vector("v_avg", ni);
  brain.x_buf_ = r.matrix("x_buffer", ni, slots);
  brain.y_buf_ = r.matrix("y_buffer", mi, slots);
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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("homeokinesis state " + file.string() + ": cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  return from_state_json(text.str(), file.string());
}

}  // namespace playful::control
