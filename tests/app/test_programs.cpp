// the bundled programs as library calls: the registry, each setup's parts, the throwing main,
// swapping the controller of a running experiment, and the series row outside the recorder
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "playful/errors.hpp"
#include "playful/robots/programs.hpp"
#include "playful/robots/snake/head_motion.hpp"
#include "playful/sim/app/setup.hpp"
#include "playful/sim/output/recorder.hpp"

using namespace playful;

namespace {

// a program's parameters bound and validated, its parts built for `seed`
struct Built {
  explicit Built(const std::string& name, std::uint64_t seed = 1,
                 const std::vector<std::pair<std::string, std::string>>& sets = {})
      : info(sim::bundled_program(name)),
        program(info.name, info.description, info.default_simtime),
        setup(info.make()) {
    setup->bind(program);
    program.bind_shared();
    for (const auto& [k, v] : sets) program.params().set(k, v);
    program.params().validate();
    parts = setup->build(seed);
  }
  const sim::ProgramInfo& info;
  sim::Program program;
  std::unique_ptr<sim::ProgramSetup> setup;
  sim::Assembly parts;
};

// a Controller that drives every motor to one value and counts its steps
class Fixed : public control::Controller {
 public:
  Fixed(std::size_t n, std::size_t m, double v) : Controller(n, m), v_(v) {}
  void step(std::span<const double>, std::span<double> y) override {
    for (double& e : y) e = v_;
    ++steps;
  }
  void step_no_learning(std::span<const double> x, std::span<double> y) override { step(x, y); }
  int steps = 0;

 private:
  double v_;
};

}  // namespace

TEST(Programs, EveryProgramIsListedOnceAndFound) {
  std::set<std::string> names;
  for (const auto& p : sim::bundled_programs()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_EQ(&sim::bundled_program(p.name), &p);
    EXPECT_FALSE(p.description.empty());
  }
  EXPECT_EQ(names.size(), 10u);
  try {
    sim::bundled_program("nope");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("unknown program 'nope' (one of crawler, dog_barriers, ", 0),
        0u)
        << e.what();
  }
}

TEST(Programs, EachBodysSetUpChoosesItsModeRules) {
  const std::map<std::string, std::string> rules{
      {"crawler", "generic"}, {"dog_barriers", "legged"}, {"hexapod", "legged"},
      {"hippodog", "legged"}, {"long_snake", "snake"},    {"snake", "snake"},
      {"sphere", "sphere"},   {"stamper", "stamper"},     {"wheeled", "wheeled"}};
  for (const auto& [name, kind] : rules) {
    Built b(name);
    EXPECT_EQ(b.program.mode_rules().name(), kind) << name;
  }
  // the rules' own thresholds are bound for their bodies alone
  EXPECT_TRUE(Built("snake").program.params().has("modes.coil_ratio"));
  EXPECT_FALSE(Built("sphere").program.params().has("modes.coil_ratio"));
  EXPECT_TRUE(Built("sphere").program.params().has("modes.purity"));
  EXPECT_TRUE(Built("dog_barriers").program.params().has("modes.legged.jump_speed"));
}

TEST(Programs, EachBodyDeclaresItsOwnBrainDefaults) {
  // DEP's settings chosen for the body on its tuning seeds (scripts/results/tuning/dep_*.toml);
  // a body without such a choice keeps DEP's own
  const std::map<std::string, std::pair<std::string, std::string>> dep{
      {"hexapod", {"1.2", "0.05"}},
      {"dog_barriers", {"1.1", "0.1"}},
      {"snake", {"2", "0.05"}},
      {"crawler", {"5", "0.1"}}};
  for (const auto& [name, kappa_urate] : dep) {
    Built b(name, 1, {{"brain.kind", "dep"}});
    EXPECT_EQ(b.program.params().get("brain.dep.kappa"), kappa_urate.first) << name;
    EXPECT_EQ(b.program.params().get("brain.dep.urate"), kappa_urate.second) << name;
    EXPECT_NE(control::capability<control::Inspectable>(*b.parts.controller), nullptr);
    EXPECT_EQ(control::capability<control::Teachable>(*b.parts.controller), nullptr)
        << "DEP is built, not the homeokinetic brain";
  }
  // the brains' keys before they moved under brain. answer with the new names
  Built b("hexapod");
  for (const auto& [old_key, new_key] : std::vector<std::pair<std::string, std::string>>{
           {"controller.epsC", "brain.homeokinesis.epsC"},
           {"dep.kappa", "brain.dep.kappa"},
           {"sine.period", "brain.sine.period"},
           {"constant.value", "brain.constant.value"}}) {
    try {
      b.program.params().set(old_key, "0.5");
      ADD_FAILURE() << old_key << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), old_key + ": renamed to " + new_key);
    }
  }
  // a key under an old prefix that has no new name is simply unknown
  try {
    b.program.params().set("controller.nosuch", "1");
    ADD_FAILURE() << "controller.nosuch was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown parameter 'controller.nosuch' (see --params)");
  }
}

TEST(Programs, EverySetupWithAWorldBuildsAnExperimentThatSteps) {
  for (const auto& p : sim::bundled_programs()) {
    if (!p.make()->has_world()) continue;
    Built b(p.name);
    ASSERT_TRUE(b.parts.experiment) << p.name;
    for (int i = 0; i < 3; ++i) b.parts.experiment->step();
    EXPECT_EQ(b.parts.experiment->control_steps(), 3u) << p.name;
    EXPECT_EQ(&b.parts.experiment->controller(), b.parts.controller.get());
  }
}

TEST(Programs, TheProgramsMetricsAndDefaults) {
  EXPECT_EQ(Built("dog_barriers").parts.metrics.size(), 2u);  // barriers and falls
  EXPECT_EQ(Built("hexapod").parts.metrics.size(), 1u);       // falls
  EXPECT_TRUE(Built("sphere").parts.metrics.empty());
  // the head's motion, for the hurling snake alone (its golden sums stay apart from the others')
  EXPECT_TRUE(Built("snake").parts.metrics.empty());
  EXPECT_EQ(Built("snake", 1, {{"snake.kind", "hurling"}}).parts.metrics.size(), 1u);
  EXPECT_EQ(Built("hexapod").program.camera().distance, 1.4);
  EXPECT_EQ(Built("stamper").program.params().get("experiment.control_interval"), "2");
  EXPECT_EQ(Built("dog_barriers").program.params().get("world.gravity"), "3");
  EXPECT_THROW(sim::bundled_program("one_dim").make()->build(1), std::logic_error);
}

// a sink that keeps the numbers by name
struct MapSink : sim::MetricsSink {
  std::map<std::string, std::optional<double>> one;
  std::map<std::string, std::vector<std::optional<double>>> many;
  void number(const std::string& name, std::optional<double> value) override { one[name] = value; }
  void numbers(const std::string& name, std::span<const std::optional<double>> values) override {
    many[name].assign(values.begin(), values.end());
  }
};

TEST(Programs, TheHurlingSnakesHeadMotion) {
  // 130 s of the hurling snake: two full minutes, their paths adding up to at most the whole path
  Built b("snake", 1, {{"snake.kind", "hurling"}, {"brain.homeokinesis.factorb", "0"}});
  auto& metric = *b.parts.metrics.at(0);
  auto& e = *b.parts.experiment;
  while (e.time() < 130) {
    e.step();
    metric.observe(e);
  }
  MapSink sink;
  metric.report(sink);
  const auto& paths = sink.many.at("head_window_paths_m");
  ASSERT_EQ(paths.size(), 2u);
  const double total = *sink.one.at("head_path_length_m");
  EXPECT_GT(total, 0);
  EXPECT_LE(*paths[0] + *paths[1], total + 1e-9);
  EXPECT_GT(total, *paths[0] + *paths[1]);  // and the 10 s after them
  EXPECT_NEAR(*sink.one.at("head_window_median_m"), (*paths[0] + *paths[1]) / 2, 1e-9);
  const double ratio = *sink.one.at("head_window_min_ratio");
  EXPECT_GT(ratio, 0);
  EXPECT_LE(ratio, 1.0 + 1e-9);
  EXPECT_TRUE(sink.one.at("head_bursts").has_value());
  EXPECT_LE(*sink.one.at("head_bursts_last"), *sink.one.at("head_bursts"));
  // a bad setting is named
  sim::HeadMotionMetrics::Config bad;
  bad.burst_span = 0;
  try {
    sim::HeadMotionMetrics m(bad);
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("burst_span"), std::string::npos) << err.what();
  }
}

TEST(Programs, TheSameSeedAndSettingsGiveTheSameRun) {
  Built a("sphere", 5, {{"world.gravity", "9.81"}});
  Built b("sphere", 5, {{"world.gravity", "9.81"}});
  Built c("sphere", 6, {{"world.gravity", "9.81"}});
  for (int i = 0; i < 100; ++i) {
    a.parts.experiment->step();
    b.parts.experiment->step();
    c.parts.experiment->step();
  }
  EXPECT_EQ(a.parts.world->state_hash(), b.parts.world->state_hash());
  EXPECT_NE(a.parts.world->state_hash(), c.parts.world->state_hash());
}

TEST(Programs, ExecuteThrowsTheLineThatMainPrints) {
  std::vector<std::string> words{"sphere", "--set", "world.gravity=-1", "--quiet"};
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  try {
    sim::bundled_execute("sphere", static_cast<int>(argv.size()), argv.data());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "world.gravity: -1 is out of range [0, 100]");
  }
  EXPECT_EQ(sim::bundled_main("sphere", static_cast<int>(argv.size()), argv.data()),
            sim::exit_code::bad_input);
  // a flag CLI11 does not know is bad input too
  std::vector<std::string> unknown{"sphere", "--frobnicate"};
  std::vector<char*> argv2;
  for (auto& w : unknown) argv2.push_back(w.data());
  EXPECT_THROW(sim::bundled_execute("sphere", 2, argv2.data()), InputError);
}

TEST(Programs, SetControllerSwapsTheBrainOfARunningExperiment) {
  Built b("crawler");
  auto& e = *b.parts.experiment;
  e.step();
  Fixed fixed(e.robot().sensor_count(), e.robot().motor_count(), 0.25);
  e.set_controller(fixed);
  EXPECT_TRUE(e.inspectables().empty());
  e.step();
  e.step();
  EXPECT_EQ(fixed.steps, 2);
  for (double y : e.motors()) EXPECT_EQ(y, 0.25);
  EXPECT_EQ(e.control_steps(), 3u);
  e.set_controller(*b.parts.controller);
  EXPECT_EQ(
      e.inspectables().size(),
      control::capability<control::Inspectable>(*b.parts.controller)->inspectable_names().size());
  Fixed wrong(e.robot().sensor_count() + 1, e.robot().motor_count(), 0);
  EXPECT_THROW(e.set_controller(wrong), std::invalid_argument);
}

TEST(Programs, SeriesRowIsTheRecordersRow) {
  Built b("sphere");
  auto& e = *b.parts.experiment;
  for (int i = 0; i < 10; ++i) e.step();
  const auto columns = sim::series_columns(e);
  std::vector<double> row(columns.size());
  sim::series_row(e, row);
  EXPECT_EQ(columns.front(), "t");
  EXPECT_EQ(columns.back(), "ring");
  EXPECT_EQ(row.front(), e.time());
  EXPECT_EQ(row[1], e.sensors()[0]);
  EXPECT_EQ(row[columns.size() - 3], e.robot().main_body().position()[2]);  // body_z
  std::vector<double> short_row(columns.size() - 1);
  EXPECT_THROW(sim::series_row(e, short_row), std::invalid_argument);
}
