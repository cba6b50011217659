// the parameter table and the shared command line's parsers
#include <gtest/gtest.h>

#include "playful/params.hpp"
#include "playful/sim/program.hpp"

using namespace playful;

namespace {
enum class Mode { a, b };
}

TEST(ParamTable, SetsAndChecksRanges) {
  double r = 1.5;
  int i = 3;
  bool f = false;
  Mode m = Mode::a;
  ParamTable t;
  t.real("x.r", r, 0, 2, "m", "a real");
  t.integer("x.i", i, 1, 10, "-", "an int");
  t.flag("x.f", f, "a flag");
  t.choice("x.m", m, {{"a", Mode::a}, {"b", Mode::b}}, "a choice");
  t.set("x.r", "0.25");
  t.set("x.i", "7");
  t.set_assignment("x.f=true");
  t.set("x.m", "b");
  EXPECT_EQ(r, 0.25);
  EXPECT_EQ(i, 7);
  EXPECT_TRUE(f);
  EXPECT_EQ(m, Mode::b);
  EXPECT_EQ(t.params()[0].default_value, "1.5");
  EXPECT_EQ(t.get("x.m"), "b");
  EXPECT_THROW(t.set("x.r", "3"), InputError);
  EXPECT_THROW(t.set("x.r", "nan"), InputError);
  EXPECT_THROW(t.set("x.r", "1e999"), InputError);
  EXPECT_THROW(t.set("x.r", "1.0m"), InputError);
  EXPECT_THROW(t.set("x.i", "2.5"), InputError);
  EXPECT_THROW(t.set("x.i", "11"), InputError);
  EXPECT_THROW(t.set("x.f", "perhaps"), InputError);
  EXPECT_THROW(t.set("x.m", "c"), InputError);
  EXPECT_THROW(t.set("x.nothing", "1"), InputError);
  EXPECT_THROW(t.set("x.r", ""), InputError);
  EXPECT_THROW(t.set_assignment("=1"), InputError);
  EXPECT_THROW(t.set_assignment("x.r"), InputError);
  // a failed set leaves the value alone
  EXPECT_EQ(r, 0.25);
  EXPECT_EQ(i, 7);
}

TEST(ParamTable, RealsRoundTripExactly) {
  double r = 0.1 + 0.2;
  ParamTable t;
  t.real("r", r, -1, 1, "-", "");
  const double before = r;
  t.set("r", t.get("r"));
  EXPECT_EQ(r, before);
}

TEST(ParamTable, MessagesNameTheValue) {
  double r = 1;
  ParamTable t;
  t.real("world.step", r, 0, 2, "s", "");
  try {
    t.set("world.step", "7");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.step"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("7"), std::string::npos);
  }
}

TEST(Duration, Units) {
  EXPECT_DOUBLE_EQ(sim::parse_duration("90s", 0.01), 90);
  EXPECT_DOUBLE_EQ(sim::parse_duration("90", 0.01), 90);
  EXPECT_DOUBLE_EQ(sim::parse_duration("10m", 0.01), 600);
  EXPECT_DOUBLE_EQ(sim::parse_duration("1.5h", 0.01), 5400);
  EXPECT_DOUBLE_EQ(sim::parse_duration("5000steps", 0.02), 100);
  for (const char* bad : {"", "s", "10x", "-5s", "1e999", "abc", "5 s", "m10"})
    EXPECT_THROW(sim::parse_duration(bad, 0.01), InputError) << bad;
}

TEST(Size, Parses) {
  EXPECT_EQ(sim::parse_size("640x480"), std::make_pair(640, 480));
  for (const char* bad : {"640", "x480", "640x", "10x10", "640x480x2", "-640x480", "99999x10"})
    EXPECT_THROW(sim::parse_size(bad), InputError) << bad;
}
