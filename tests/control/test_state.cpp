// saved state: exact round trip, bit-identical continuation, clear errors on bad files.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include "playful/control/homeokinesis.hpp"

namespace pc = playful::control;

namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::path(PLAYFUL_BINARY_DIR) / "tests" / ("state_" + name + ".json");
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// a busy configuration: delay, averaging, creativity, harmony and root normalisation all in play
pc::HomeokinesisConfig busy() {
  pc::HomeokinesisConfig c;
  c.steps4Delay = 2;
  c.steps4Averaging = 3;
  c.creativity = 0.3;
  c.harmony = 0.2;
  c.ctrl_norm = pc::ErrorNorm::root;
  c.feedback_every = 7;
  c.epsC = 0.123456789;
  return c;
}

// a body x_{t+1} = P y_t + 0.3 x_t + noise, driven by a seeded generator
struct Body {
  explicit Body(std::uint64_t seed) : rng(seed), x(4) { x.setZero(); }
  std::mt19937_64 rng;
  Eigen::VectorXd x;
  void advance(const std::vector<double>& y) {
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    Eigen::VectorXd next = 0.3 * x;
    for (Eigen::Index i = 0; i < 4; ++i) next(i) += y[static_cast<std::size_t>(i % 3)] + u(rng);
    x = next;
  }
};

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::trunc);
  out << text;
}

std::string expect_input_error(const std::string& text) {
  try {
    pc::Homeokinesis::from_state_json(text, "test");
  } catch (const playful::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

}  // namespace

TEST(State, RestoredBrainContinuesBitIdentically) {
  const int total = 3000, cut = 1234;
  pc::Homeokinesis straight(4, 3, busy());
  pc::Homeokinesis first(4, 3, busy());
  Body body_a(17), body_b(17);
  std::vector<double> ya(3, 0.0), yb(3, 0.0);
  for (int t = 0; t < cut; ++t) {
    straight.step({body_a.x.data(), 4}, ya);
    body_a.advance(ya);
    first.step({body_b.x.data(), 4}, yb);
    body_b.advance(yb);
  }
  const auto file = temp_file("continue");
  first.save_state(file);
  pc::Homeokinesis restored = pc::Homeokinesis::load_state(file);
  EXPECT_EQ(restored.steps(), static_cast<std::uint64_t>(cut));
  EXPECT_EQ(restored.config().epsC, 0.123456789);
  EXPECT_EQ(restored.config().ctrl_norm, pc::ErrorNorm::root);
  EXPECT_EQ(restored.inspectable_names(), first.inspectable_names());
  std::vector<double> va(first.inspectable_names().size()), vb(va.size());
  first.inspectables(va);
  restored.inspectables(vb);
  EXPECT_EQ(std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)), 0);
  for (int t = cut; t < total; ++t) {
    straight.step({body_a.x.data(), 4}, ya);
    body_a.advance(ya);
    restored.step({body_b.x.data(), 4}, yb);
    body_b.advance(yb);
    ASSERT_EQ(std::memcmp(ya.data(), yb.data(), 3 * sizeof(double)), 0) << "step " << t;
  }
  EXPECT_TRUE(same_bits(straight.C(), restored.C()));
  EXPECT_TRUE(same_bits(straight.h(), restored.h()));
  EXPECT_TRUE(same_bits(straight.A(), restored.A()));
  EXPECT_TRUE(same_bits(straight.S(), restored.S()));
  EXPECT_TRUE(same_bits(straight.b(), restored.b()));
  EXPECT_EQ(straight.feedback(), restored.feedback());
  std::filesystem::remove(file);
}

TEST(State, DoublesRoundTripExactly) {
  pc::Homeokinesis brain(3, 3);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd C(3, 3);
  Eigen::VectorXd h(3);
  for (Eigen::Index i = 0; i < 9; ++i) C(i) = u(rng) * std::pow(10.0, static_cast<double>(i) - 4);
  for (Eigen::Index i = 0; i < 3; ++i) h(i) = u(rng) / 3;
  C(0, 0) = 5e-324;
  C(1, 1) = 1.7976931348623157e308;
  brain.set_controller(C, h);
  pc::Homeokinesis back = pc::Homeokinesis::from_state_json(brain.state_json());
  EXPECT_TRUE(same_bits(back.C(), C));
  EXPECT_TRUE(same_bits(back.h(), h));
  EXPECT_EQ(back.state_json(), brain.state_json());
}

TEST(State, BadFilesThrowInputError) {
  pc::Homeokinesis brain(2, 2);
  const std::string good = brain.state_json();

  // truncated, garbage, empty
  EXPECT_NE(expect_input_error(good.substr(0, good.size() / 2)).find("not valid JSON"),
            std::string::npos);
  EXPECT_NE(expect_input_error("hello world").find("not valid JSON"), std::string::npos);
  EXPECT_FALSE(expect_input_error("").empty());
  EXPECT_NE(expect_input_error("[1, 2, 3]").find("the file is not an object"), std::string::npos);
  EXPECT_NE(expect_input_error("{\"format\": \"something else\"}").find("format"),
            std::string::npos);

  // wrong shapes and values, by editing the text
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  };
  EXPECT_NE(expect_input_error(replaced("\"n\": 2", "\"n\": 3")).find("'C' is not 2 x 3"),
            std::string::npos);
  EXPECT_NE(expect_input_error(replaced("\"m\": 2", "\"m\": -2")).find("'m'"), std::string::npos);
  EXPECT_NE(expect_input_error(replaced("\"h\": [", "\"h\": [7,")).find("'h'"), std::string::npos);
  EXPECT_NE(expect_input_error(replaced("\"t\": 0", "\"t\": \"zero\"")).find("'t'"),
            std::string::npos);
  EXPECT_NE(
      expect_input_error(replaced("\"controller.epsC\": \"0.1\"", "\"controller.epsC\": \"-1\""))
          .find("controller.epsC"),
      std::string::npos);
  EXPECT_NE(expect_input_error(replaced("\"controller.epsC\"", "\"controller.epsX\"")).find("epsC"),
            std::string::npos);
  EXPECT_NE(expect_input_error(replaced("\"b\":", "\"bb\":")).find("'b' is missing"),
            std::string::npos);

  // files: missing, and a truncated one on disk
  const auto missing = temp_file("does_not_exist");
  std::filesystem::remove(missing);
  EXPECT_THROW(pc::Homeokinesis::load_state(missing), playful::InputError);
  const auto truncated = temp_file("truncated");
  write(truncated, good.substr(0, good.size() - 20));
  try {
    pc::Homeokinesis::load_state(truncated);
    ADD_FAILURE() << "no throw";
  } catch (const playful::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(truncated.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(truncated);
  EXPECT_THROW(
      brain.save_state(std::filesystem::path(PLAYFUL_BINARY_DIR) / "no_such_dir" / "x.json"),
      playful::InputError);
}

TEST(State, SavedFileIsReadableText) {
  pc::Homeokinesis brain(2, 3);
  const auto file = temp_file("text");
  brain.save_state(file);
  const std::string text = read(file);
  EXPECT_NE(text.find("\"format\": \"playful.homeokinesis.state\""), std::string::npos);
  EXPECT_NE(text.find("\"controller.lambda\""), std::string::npos);
  std::filesystem::remove(file);
}
