// test_json_reader.cpp: the checked JSON reader: each getter, and messages that start with the
// caller's prefix and name the member's dotted path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "base/json_reader.hpp"
#include "playful/errors.hpp"

namespace {

using nlohmann::json;
using playful::InputError;
using playful::base::JsonReader;

const std::string kPrefix = "--resume 'f.json': ";

const json kDocument = json::parse(R"({
  "format": "playful.test", "version": 2,
  "name": "crawler", "flag": true, "steps": 42, "time": 1.5,
  "names": ["a", "b"], "values": [1, -2.5, 3e-9], "order": [0, 3, 1],
  "pairs": [["k", "v"], ["x", "y"]], "config": {"b": "2", "a": "1"},
  "C": [[1, 2, 3], [4, 5, 6]],
  "world": {"bodies": [{"position": [1, 2, 3]}, {"position": [4, 5, 6]}]}
})");

// the message of the InputError that `f` throws
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

}  // namespace

TEST(JsonReader, ReadsEachKindOfMember) {
  const JsonReader r(kDocument, kPrefix);
  EXPECT_NO_THROW(r.check_header("playful.test", 2, "test file"));
  EXPECT_EQ(r.text("name"), "crawler");
  EXPECT_TRUE(r.boolean("flag"));
  EXPECT_EQ(r.count("steps"), 42u);
  EXPECT_EQ(r.real("time"), 1.5);
  EXPECT_EQ(r.real("steps"), 42.0);
  EXPECT_EQ(r.texts("names"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(r.reals("values"), (std::vector<double>{1, -2.5, 3e-9}));
  EXPECT_EQ(r.reals("values", 3).size(), 3u);
  EXPECT_EQ(r.counts("order", 3), (std::vector<std::uint64_t>{0, 3, 1}));
  EXPECT_EQ(r.fixed<3>("values")[1], -2.5);
  using Pairs = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(r.text_pairs("pairs"), (Pairs{{"k", "v"}, {"x", "y"}}));
  EXPECT_EQ(r.text_members("config"), (Pairs{{"a", "1"}, {"b", "2"}}));
  EXPECT_EQ(r.matrix("C", 2, 3), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  const auto bodies = r.object("world").objects("bodies");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[1].fixed<3>("position")[2], 6.0);
  EXPECT_EQ(bodies[0].join("position"), "world.bodies[].position");
  EXPECT_EQ(r.array("names").size(), 2u);
  EXPECT_TRUE(r.object("config").value().is_object());
}

TEST(JsonReader, MessagesNameTheSourceAndTheDottedPath) {
  const JsonReader r(kDocument, kPrefix);
  EXPECT_EQ(error_of([&] { r.member("nothing"); }), kPrefix + "'nothing' is missing");
  EXPECT_EQ(error_of([&] { r.object("world").object("gravity"); }),
            kPrefix + "'world.gravity' is missing");
  EXPECT_EQ(error_of([&] { r.text("steps"); }), kPrefix + "'steps' is not a string");
  EXPECT_EQ(error_of([&] { r.boolean("name"); }), kPrefix + "'name' is not true or false");
  EXPECT_EQ(error_of([&] { r.count("time"); }), kPrefix + "'time' is not a non-negative integer");
  EXPECT_EQ(error_of([&] { r.real("name"); }),
            kPrefix + "'name' has an entry that is not a number");
  EXPECT_EQ(error_of([&] { r.reals("name"); }), kPrefix + "'name' is not an array");
  EXPECT_EQ(error_of([&] { r.reals("names"); }),
            kPrefix + "'names' has an entry that is not a number");
  EXPECT_EQ(error_of([&] { r.texts("values"); }),
            kPrefix + "'values' has an entry that is not a string");
  EXPECT_EQ(error_of([&] { r.fixed<4>("values"); }), kPrefix + "'values' does not have 4 numbers");
  EXPECT_EQ(error_of([&] { r.counts("order", 2); }),
            kPrefix + "'order' has an entry that is not an integer from 0 to 2");
  EXPECT_EQ(error_of([&] { r.text_pairs("names"); }),
            kPrefix + "'names' has an entry that is not [name, value]");
  EXPECT_EQ(error_of([&] { r.matrix("C", 3, 2); }), kPrefix + "'C' is not 3 x 2");
  EXPECT_EQ(error_of([&] { r.matrix("C", 2, 2); }), kPrefix + "'C' is not 2 x 2");
  EXPECT_EQ(error_of([&] { r.object("name"); }), kPrefix + "'name' is not an object");
  EXPECT_EQ(error_of([&] { r.fail_plain("bad sizes"); }), kPrefix + "bad sizes");
  EXPECT_EQ(error_of([&] { r.object("world").fail("is odd"); }), kPrefix + "'world' is odd");
  EXPECT_EQ(error_of([&] { r.fail("is odd"); }), kPrefix + "the file is odd");

  // a value that is not finite, deep inside
  json bad = kDocument;
  bad["world"]["bodies"][1]["position"][0] = std::numeric_limits<double>::infinity();
  const JsonReader b(bad, kPrefix);
  EXPECT_EQ(error_of([&] { b.object("world").objects("bodies")[1].fixed<3>("position"); }),
            kPrefix + "'world.bodies[].position' has an entry that is not finite");
  bad["config"]["c"] = 3;
  EXPECT_EQ(error_of([&] { b.text_members("config"); }), kPrefix + "'config.c' is not a string");
  bad["C"][1][2] = "six";
  EXPECT_EQ(error_of([&] { b.matrix("C", 2, 3); }),
            kPrefix + "'C' has an entry that is not a number");
}

TEST(JsonReader, TheHeaderAndTheDocument) {
  const JsonReader r(kDocument, kPrefix);
  EXPECT_EQ(error_of([&] { r.check_header("playful.other", 2, "playful other file"); }),
            kPrefix + "the file is not a playful other file (format)");
  EXPECT_EQ(error_of([&] { r.check_header("playful.test", 1, "test file"); }),
            kPrefix + "the file has an unsupported version 2 (this build reads 1)");
  EXPECT_EQ(error_of([&] { JsonReader(json::parse("{}"), kPrefix).check_header("a", 1, "b"); }),
            kPrefix + "'format' is missing");
  EXPECT_EQ(error_of([&] { JsonReader(json::parse("[1, 2]"), kPrefix); }),
            kPrefix + "the file is not an object");
  const std::string truncated = error_of([] { JsonReader::parse("{\"a\": [1, 2", kPrefix); });
  EXPECT_EQ(truncated.rfind(kPrefix + "not valid JSON, or truncated (", 0), 0u) << truncated;
  EXPECT_FALSE(error_of([] { JsonReader::parse("", kPrefix); }).empty());
  EXPECT_EQ(JsonReader::parse("{\"a\": 1}", kPrefix)["a"], 1);
}
