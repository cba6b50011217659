// json_reader.hpp (internal): reads a saved JSON document member by member, checking each
// member's type, sign, finiteness and length, with errors that name the source and the member's
// dotted path. The controller's saved state and checkpoint.json are read with it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace playful::base {

/// Reads the members of one JSON object. Every failure throws InputError "<prefix>'<path>'
/// <what>", with the member's dotted path from the document's root ("world.bodies[].position"),
/// or "<prefix>the file <what>" about the document itself. The reader refers to the JSON value
/// it was made from, which must outlive it.
class JsonReader {
 public:
  /// Parses `text`; throws InputError "<prefix>not valid JSON, or truncated (<the parser's
  /// message>)".
  static nlohmann::json parse(const std::string& text, const std::string& prefix);

  /// A reader of `object`, the member at `path` ("" for the document); `prefix` starts every
  /// message (e.g. "--resume 'FILE': "). Throws InputError unless `object` is an object.
  JsonReader(const nlohmann::json& object, std::string prefix, std::string path = "");

  /// Checks the header members: "format" must be `format` and "version" must be `version`,
  /// else "the file is not a <kind> (format)" or "the file has an unsupported version".
  void check_header(const std::string& format, std::uint64_t version,
                    const std::string& kind) const;

  /// Throws "<prefix>'<path>' <what>" about this object (or "the file <what>").
  [[noreturn]] void fail(const std::string& what) const;
  /// Throws "<prefix>'<path>.<key>' <what>" about one member.
  [[noreturn]] void fail_at(const std::string& key, const std::string& what) const;
  /// Throws "<prefix><message>", for errors that are about no single member.
  [[noreturn]] void fail_plain(const std::string& message) const;

  /// The member `key`; throws "is missing".
  const nlohmann::json& member(const std::string& key) const;
  /// A reader of the object `key`.
  JsonReader object(const std::string& key) const;
  /// Readers of each entry of the array `key`, each an object, at path "<key>[]".
  std::vector<JsonReader> objects(const std::string& key) const;
  /// The array `key`, unchecked entries.
  const nlohmann::json& array(const std::string& key) const;

  /// The string `key`.
  std::string text(const std::string& key) const;
  /// The boolean `key`.
  bool boolean(const std::string& key) const;
  /// The non-negative integer `key`.
  std::uint64_t count(const std::string& key) const;
  /// The finite number `key`.
  double real(const std::string& key) const;

  /// The array of strings `key`.
  std::vector<std::string> texts(const std::string& key) const;
  /// The array of finite numbers `key`.
  std::vector<double> reals(const std::string& key) const;
  /// The array of `size` finite numbers `key` ("does not have N numbers").
  std::vector<double> reals(const std::string& key, std::size_t size) const;
  /// The array of integers from 0 to `max` `key`.
  std::vector<std::uint64_t> counts(const std::string& key, std::uint64_t max) const;
  /// The array of N finite numbers `key`.
  template <std::size_t N>
  std::array<double, N> fixed(const std::string& key) const {
    const std::vector<double> v = reals(key, N);
    std::array<double, N> a{};
    for (std::size_t i = 0; i < N; ++i) a[i] = v[i];
    return a;
  }
  /// The array of [name, value] string pairs `key`.
  std::vector<std::pair<std::string, std::string>> text_pairs(const std::string& key) const;
  /// The object `key` whose members are all strings, as (name, value) sorted by name (as
  /// nlohmann-json keeps an object's members).
  std::vector<std::pair<std::string, std::string>> text_members(const std::string& key) const;
  /// The matrix `key` of `rows` x `cols` finite numbers, an array of rows, row after row. The
  /// shape is checked against the text before anything is allocated ("is not R x C").
  std::vector<double> matrix(const std::string& key, std::size_t rows, std::size_t cols) const;

  /// The JSON object read.
  const nlohmann::json& value() const { return j_; }
  /// The dotted path of `key` in this object.
  std::string join(const std::string& key) const;

 private:
  [[noreturn]] void fail_path(const std::string& path, const std::string& what) const;
  double real_of(const nlohmann::json& v, const std::string& path) const;
  const nlohmann::json& j_;
  std::string prefix_, path_;
};

}  // namespace playful::base
