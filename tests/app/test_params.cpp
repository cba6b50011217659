// the parameter table and the shared command line's parsers
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "playful/control/homeokinesis.hpp"
#include "playful/params.hpp"
#include "playful/physics/arena.hpp"
#include "playful/sim/app/program.hpp"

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
  t.real("x.r", r, {0, 2}, "m", "a real");
  t.integer("x.i", i, {1, 10}, "-", "an int");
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
  t.real("r", r, {-1, 1}, "-", "");
  const double before = r;
  t.set("r", t.get("r"));
  EXPECT_EQ(r, before);
}

TEST(ParamTable, MessagesNameTheValue) {
  double r = 1;
  ParamTable t;
  t.real("world.timestep", r, {0, 2}, "s", "");
  try {
    t.set("world.timestep", "7");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.timestep"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("7"), std::string::npos);
  }
}

TEST(ParamTable, OpenAndClosedEnds) {
  double closed = 1, open_low = 1, open_both = 0.5, open_high = 0;
  ParamTable t;
  t.real("c", closed, {0, 2}, "-", "");
  t.real("ol", open_low, Range::positive(2), "-", "");
  t.real("o", open_both, Range::open(0, 1), "-", "");
  t.real("oh", open_high, Range::closed_open(0, 1), "-", "");
  // the ends themselves: in for a closed end, out for an open one
  EXPECT_NO_THROW(t.set("c", "0"));
  EXPECT_NO_THROW(t.set("c", "2"));
  EXPECT_THROW(t.set("ol", "0"), InputError);
  EXPECT_NO_THROW(t.set("ol", "2"));
  EXPECT_NO_THROW(t.set("ol", "1e-300"));
  EXPECT_THROW(t.set("o", "0"), InputError);
  EXPECT_THROW(t.set("o", "1"), InputError);
  EXPECT_NO_THROW(t.set("oh", "0"));
  EXPECT_THROW(t.set("oh", "1"), InputError);
  // the listing writes the brackets as declared
  EXPECT_EQ(t.find("ol")->range, "(0, 2]");
  EXPECT_EQ(t.find("o")->range, "(0, 1)");
  EXPECT_EQ(t.find("oh")->range, "[0, 1)");
  EXPECT_EQ(t.find("c")->range, "[0, 2]");
}

TEST(ParamTable, ValidateChecksValuesSetInCode) {
  double r = 1;
  int i = 3;
  ParamTable t;
  t.real("x.r", r, Range::positive(2), "m", "");
  t.integer("x.i", i, {1, 10}, "-", "");
  EXPECT_NO_THROW(t.validate());
  // a value set behind the table's back is caught with its key and value
  r = 0;
  try {
    t.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "x.r: 0 is out of range (0, 2]");
  }
  r = std::nan("");
  EXPECT_THROW(t.validate(), InputError);
  r = 1;
  i = 11;
  EXPECT_THROW(t.validate(), InputError);
}

TEST(ParamTable, ChecksAcrossMembersRunInValidate) {
  double lo = 1, hi = 2;
  ParamTable t;
  t.real("x.lo", lo, {0, 10}, "-", "");
  t.real("x.hi", hi, {0, 10}, "-", "");
  t.check([&] {
    if (!(lo < hi)) throw InputError("x.lo: " + format_real(lo) + " is not below x.hi");
  });
  EXPECT_NO_THROW(t.validate());
  t.set("x.lo", "3");
  EXPECT_THROW(t.validate(), InputError);
}

TEST(ParamTable, RenamedParameterNamesItsNewName) {
  double v = 0.01;
  ParamTable t;
  t.real("world.timestep", v, {1e-4, 0.1}, "s", "");
  t.renamed("world.step", "world.timestep");
  try {
    t.set("world.step", "0.02");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "world.step: renamed to world.timestep");
  }
  EXPECT_THROW(t.set("world.stepp", "0.02"), InputError);
}

TEST(ParamTable, ListsOfReals) {
  std::vector<double> v{1, 2};
  ParamTable t;
  t.reals("x.v", v, Range::positive(10), {1, 3}, "m", "a list");
  EXPECT_EQ(t.get("x.v"), "1,2");
  t.set("x.v", "0.5,4,9");
  EXPECT_EQ(v, (std::vector<double>{0.5, 4, 9}));
  // too many, out of range, malformed: the value stays
  EXPECT_THROW(t.set("x.v", "1,2,3,4"), InputError);
  EXPECT_THROW(t.set("x.v", "1,0"), InputError);
  EXPECT_THROW(t.set("x.v", "1,,2"), InputError);
  EXPECT_THROW(t.set("x.v", "1,"), InputError);
  EXPECT_EQ(v, (std::vector<double>{0.5, 4, 9}));
  v.assign(5, 1.0);
  EXPECT_THROW(t.validate(), InputError);
}

namespace {
// a config as a user writes one: members, and bind() as their only declaration
struct Gadget {
  double size = 1;
  int count = 2;
  void bind(ParamTable& t, const std::string& p) {
    t.real(p + ".size", size, Range::positive(5), "m", "size");
    t.integer(p + ".count", count, {1, 4}, "-", "count");
    t.check([this, p] {
      if (count > 2 && size > 1) throw InputError(p + ".count: too many for this size");
    });
  }
};
}  // namespace

TEST(ValidateBound, NamesTheFullKeyUnderAnyPrefix) {
  Gadget g;
  EXPECT_NO_THROW(validate_bound(g, "box"));
  g.size = -1;
  try {
    validate_bound(g, "outer.inner");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "outer.inner.size: -1 is out of range (0, 5]");
  }
  g.size = 2;
  g.count = 3;
  EXPECT_THROW(validate_bound(g, "box"), InputError);
}

TEST(Duration, Units) {
  EXPECT_DOUBLE_EQ(sim::Duration::parse("90s").seconds(0.01), 90);
  EXPECT_DOUBLE_EQ(sim::Duration::parse("90").seconds(0.01), 90);
  EXPECT_DOUBLE_EQ(sim::Duration::parse("10m").seconds(0.01), 600);
  EXPECT_DOUBLE_EQ(sim::Duration::parse("1.5h").seconds(0.01), 5400);
  EXPECT_DOUBLE_EQ(sim::Duration::parse("5000steps").seconds(0.02), 100);
  for (const char* bad : {"", "s", "10x", "-5s", "1e999", "abc", "5 s", "m10", "2e8s"})
    EXPECT_THROW(sim::Duration::parse(bad), InputError) << bad;
}

TEST(Duration, ResolvedAgainstTheControlPeriod) {
  // steps count the program's own period; a time is rounded to whole steps
  const auto steps = sim::Duration::parse("300steps");
  EXPECT_TRUE(steps.in_steps());
  EXPECT_EQ(steps.steps(0.05), 300u);
  EXPECT_DOUBLE_EQ(steps.seconds(0.05), 15);
  const auto time = sim::Duration::parse("2m");
  EXPECT_FALSE(time.in_steps());
  EXPECT_EQ(time.steps(0.01), 12000u);
  EXPECT_EQ(time.steps(0.07), 1714u);
  EXPECT_EQ(time.text(), "2m");
  // a number of steps too long only at this period
  EXPECT_NO_THROW(sim::Duration::parse("1e9steps").seconds(0.01));
  EXPECT_THROW(sim::Duration::parse("1e9steps").seconds(1), InputError);
}

TEST(Size, Parses) {
  EXPECT_EQ(sim::parse_size("640x480"), std::make_pair(640, 480));
  // the syntax only: the ranges are render.width's and render.height's
  EXPECT_EQ(sim::parse_size("10x10"), std::make_pair(10, 10));
  for (const char* bad : {"640", "x480", "640x", "640x480x2", "-640x480", "0x10", "99999999x10"})
    EXPECT_THROW(sim::parse_size(bad), InputError) << bad;
}

// the disagreements that were once written three times are gone: set() and validate() accept
// exactly the same values, and a message names the key as the user types it
TEST(Declarations, SetAndValidateAgreeOnOpenEnds) {
  physics::WorldConfig world;
  control::HomeokinesisConfig brain;
  ParamTable t;
  world.bind(t);
  brain.bind(t);
  // just above zero is in, zero is out, both ways
  t.set("world.max_speed", "1e-6");
  t.set("brain.homeokinesis.cmax", "1e-13");
  EXPECT_NO_THROW(t.validate());
  EXPECT_NO_THROW(world.validate());
  EXPECT_NO_THROW(brain.validate());
  EXPECT_THROW(t.set("world.max_speed", "0"), InputError);
  EXPECT_THROW(t.set("brain.homeokinesis.cmax", "0"), InputError);
  world.max_speed = 0;
  brain.cmax = 0;
  EXPECT_THROW(world.validate(), InputError);
  EXPECT_THROW(brain.validate(), InputError);
}

TEST(Declarations, NestedConfigsNameTheirFullKey) {
  control::OneDimConfig loop;
  loop.noise.tau = 0;
  try {
    loop.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "one_dim.noise.tau: 0 is out of range (0, 1]");
  }
  physics::BarrierArenaConfig arena;
  arena.wall.stiffness = -1;
  try {
    arena.validate("arena");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "arena.wall.stiffness: -1 is out of range (0, 1e+09]");
  }
}
