// state_json.hpp: Eigen matrices and vectors to and from the JSON of a brain's saved state
// (row-major arrays of numbers; nlohmann-json writes doubles in shortest round-trip form).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/json_reader.hpp"
#include "playful/params.hpp"

namespace playful::control::state {

/// a matrix as an array of rows
inline nlohmann::json to_json_matrix(const Eigen::MatrixXd& a) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < a.cols(); ++j) row.push_back(a(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

/// a vector as an array
inline nlohmann::json to_json_vector(const Eigen::VectorXd& a) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < a.size(); ++i) out.push_back(a(i));
  return out;
}

/// the matrix `key` of the reader's object, checked to be rows x cols
inline Eigen::MatrixXd matrix(const base::JsonReader& r, const std::string& key, Eigen::Index rows,
                              Eigen::Index cols) {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const std::vector<double> v =
      r.matrix(key, static_cast<std::size_t>(rows), static_cast<std::size_t>(cols));
  return Eigen::Map<const RowMajor>(v.data(), rows, cols);
}

/// the vector `key` of the reader's object, checked to have `size` entries
inline Eigen::VectorXd vector(const base::JsonReader& r, const std::string& key,
                              Eigen::Index size) {
  const std::vector<double> v = r.reals(key, static_cast<std::size_t>(size));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), size);
}

/// a brain's parameters as the exact text of its parameter table, under the state format's own
/// `prefix` ("controller" for homeokinesis, "dep" for DEP: the names the saved files have had
/// since the first, whatever the command line calls them)
template <class Config>
nlohmann::json config_json(Config config, const std::string& prefix) {
  ParamTable table;
  config.bind(table, prefix);
  nlohmann::json params = nlohmann::json::object();
  for (const auto& p : table.params()) params[p.name] = p.get();
  return params;
}

/// the parameters under "config" of the reader's object, every one present and range-checked by
/// the parameter table (a failure names the state's source)
template <class Config>
Config read_config(const base::JsonReader& r, const std::string& prefix) {
  Config cfg;
  ParamTable table;
  cfg.bind(table, prefix);
  const auto params = r.text_members("config");
  const base::JsonReader config = r.object("config");
  for (const auto& p : table.params())
    if (!config.value().contains(p.name)) config.fail_at(p.name, "is missing");
  for (const auto& [name, value] : params) {
    try {
      table.set(name, value);
    } catch (const InputError& e) {
      r.fail_plain(std::string("config: ") + e.what());
    }
  }
  return cfg;
}

}  // namespace playful::control::state
