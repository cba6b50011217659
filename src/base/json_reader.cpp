// json_reader.cpp: the checked getters of JsonReader.
#include "base/json_reader.hpp"

#include <cmath>

#include "playful/errors.hpp"

namespace playful::base {

using nlohmann::json;

json JsonReader::parse(const std::string& text, const std::string& prefix) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(prefix + "not valid JSON, or truncated (" + e.what() + ")");
  }
}

JsonReader::JsonReader(const json& object, std::string prefix, std::string path)
    : j_(object), prefix_(std::move(prefix)), path_(std::move(path)) {
  if (!j_.is_object()) fail("is not an object");
}

void JsonReader::check_header(const std::string& format, std::uint64_t version,
                              const std::string& kind) const {
  if (text("format") != format) fail("is not a " + kind + " (format)");
  const std::uint64_t v = count("version");
  if (v != version)
    fail("has an unsupported version " + std::to_string(v) + " (this build reads " +
         std::to_string(version) + ")");
}

void JsonReader::fail_path(const std::string& path, const std::string& what) const {
  throw InputError(prefix_ + (path.empty() ? "the file" : "'" + path + "'") + " " + what);
}

void JsonReader::fail(const std::string& what) const { fail_path(path_, what); }

void JsonReader::fail_at(const std::string& key, const std::string& what) const {
  fail_path(join(key), what);
}

void JsonReader::fail_plain(const std::string& message) const {
  throw InputError(prefix_ + message);
}

std::string JsonReader::join(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

const json& JsonReader::member(const std::string& key) const {
  auto it = j_.find(key);
  if (it == j_.end()) fail_at(key, "is missing");
  return *it;
}

JsonReader JsonReader::object(const std::string& key) const {
  return JsonReader(member(key), prefix_, join(key));
}

std::vector<JsonReader> JsonReader::objects(const std::string& key) const {
  std::vector<JsonReader> out;
  for (const auto& e : array(key)) out.emplace_back(e, prefix_, join(key + "[]"));
  return out;
}

const json& JsonReader::array(const std::string& key) const {
  const json& v = member(key);
  if (!v.is_array()) fail_at(key, "is not an array");
  return v;
}

std::string JsonReader::text(const std::string& key) const {
  const json& v = member(key);
  if (!v.is_string()) fail_at(key, "is not a string");
  return v.get<std::string>();
}

bool JsonReader::boolean(const std::string& key) const {
  const json& v = member(key);
  if (!v.is_boolean()) fail_at(key, "is not true or false");
  return v.get<bool>();
}

std::uint64_t JsonReader::count(const std::string& key) const {
  const json& v = member(key);
  if (!v.is_number_unsigned()) fail_at(key, "is not a non-negative integer");
  return v.get<std::uint64_t>();
}

double JsonReader::real_of(const json& v, const std::string& path) const {
  if (!v.is_number()) fail_path(path, "has an entry that is not a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail_path(path, "has an entry that is not finite");
  return d;
}

double JsonReader::real(const std::string& key) const { return real_of(member(key), join(key)); }

std::vector<std::string> JsonReader::texts(const std::string& key) const {
  std::vector<std::string> out;
  for (const auto& e : array(key)) {
    if (!e.is_string()) fail_at(key, "has an entry that is not a string");
    out.push_back(e.get<std::string>());
  }
  return out;
}

std::vector<double> JsonReader::reals(const std::string& key) const {
  const json& v = array(key);
  std::vector<double> out;
  out.reserve(v.size());
  for (const auto& e : v) out.push_back(real_of(e, join(key)));
  return out;
}

std::vector<double> JsonReader::reals(const std::string& key, std::size_t size) const {
  if (array(key).size() != size) fail_at(key, "does not have " + std::to_string(size) + " numbers");
  return reals(key);
}

std::vector<std::uint64_t> JsonReader::counts(const std::string& key, std::uint64_t max) const {
  std::vector<std::uint64_t> out;
  for (const auto& e : array(key)) {
    if (!e.is_number_unsigned() || e.get<std::uint64_t>() > max)
      fail_at(key, "has an entry that is not an integer from 0 to " + std::to_string(max));
    out.push_back(e.get<std::uint64_t>());
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> JsonReader::text_pairs(
    const std::string& key) const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& p : array(key)) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
      fail_at(key, "has an entry that is not [name, value]");
    out.emplace_back(p[0].get<std::string>(), p[1].get<std::string>());
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> JsonReader::text_members(
    const std::string& key) const {
  const JsonReader o = object(key);
  std::vector<std::pair<std::string, std::string>> out;
  for (auto it = o.j_.begin(); it != o.j_.end(); ++it) {
    if (!it.value().is_string()) o.fail_at(it.key(), "is not a string");
    out.emplace_back(it.key(), it.value().get<std::string>());
  }
  return out;
}

std::vector<double> JsonReader::matrix(const std::string& key, std::size_t rows,
                                       std::size_t cols) const {
  const json& v = member(key);
  // the shape first, so that nothing is allocated for sizes the text does not hold
  auto wrong_shape = [&] {
    fail_at(key, "is not " + std::to_string(rows) + " x " + std::to_string(cols));
  };
  if (!v.is_array() || v.size() != rows) wrong_shape();
  for (const auto& row : v)
    if (!row.is_array() || row.size() != cols) wrong_shape();
  std::vector<double> out;
  out.reserve(rows * cols);
  for (const auto& row : v)
    for (const auto& e : row) out.push_back(real_of(e, join(key)));
  return out;
}

}  // namespace playful::base
