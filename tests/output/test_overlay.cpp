// test_overlay.cpp: --overlay in a real run: the sphere's frames are the view and the brain
// panel side by side, the panel not blank, its heat map red on C's positive diagonal; the panel's
// rings hold the newest sensors; --overlay without frames or video is bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "playful/errors.hpp"
#include "playful/render/image.hpp"
#include "playful/robots/programs.hpp"
#include "playful/sim/app/setup.hpp"
#include "sim/output/brain_panel.hpp"

using namespace playful;

namespace {

// runs the bundled `program` with `words` after its name; returns its exit code
int run(const std::string& program, std::vector<std::string> words) {
  words.insert(words.begin(), program);
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  return sim::bundled_execute(program, static_cast<int>(argv.size()), argv.data());
}

std::filesystem::path scratch(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p;
}

}  // namespace

TEST(Overlay, ASphereRunWritesFramesWithThePanelBesideTheView) {
  const auto out = scratch("playful-overlay");
  ASSERT_EQ(
      run("sphere", {"--simtime", "6s", "--frames", "--overlay", "--fps", "1", "--size", "200x240",
                     "--set", "overlay.width=240", "--quiet", "--no-plots", "--out", out.string()}),
      0);
  const auto frame = render::read_png(out / "frames" / "frame_000006.png");
  EXPECT_EQ(frame.width, 440);
  EXPECT_EQ(frame.height, 240);
  EXPECT_FALSE(std::filesystem::exists(out / "frames" / "frame_000007.png"));
  // the panel holds many colours (text, plots, heat map), not one background
  std::set<int> colours;
  long red = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 200; x < frame.width; ++x) {
      const std::uint8_t* p = frame.pixel(x, y);
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
      red += p[0] > 150 && p[1] < 90 && p[2] < 90;
    }
  EXPECT_GT(colours.size(), 20u);
  // C's diagonal is positive (the brain starts at C = c0 I): red cells
  EXPECT_GT(red, 100);
  std::filesystem::remove_all(out);
}

TEST(Overlay, WithoutFramesOrVideoItIsBadInput) {
  const auto out = scratch("playful-overlay-bad");
  try {
    run("sphere", {"--simtime", "1s", "--overlay", "--quiet", "--out", out.string()});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--overlay: draws into the frames or the video; add --frames or --video");
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Overlay, ThePanelsRingsHoldTheNewestSamples) {
  const auto& info = sim::bundled_program("sphere");
  sim::Program program(info.name, info.description, info.default_simtime);
  auto setup = info.make();
  setup->bind(program);
  program.bind_shared();
  program.params().validate();
  auto parts = setup->build(3);
  sim::Experiment& e = *parts.experiment;
  render::OverlayConfig config;
  config.history_s = 2;
  sim::BrainPanel panel(e, config, nullptr);
  for (int i = 0; i < 400; ++i) {
    e.step();
    panel.sample(e);
  }
  const auto& data = panel.data(e);
  EXPECT_EQ(data.label, "mode: -");
  ASSERT_GE(data.plots.size(), 4u);  // sensors, motors, E, feedback
  const auto& sensors = data.plots[0];
  EXPECT_EQ(sensors.channels, static_cast<int>(e.sensors().size()));
  // 2 s at the control period (2 s / kSamples is shorter): every step a sample, the ring full
  EXPECT_DOUBLE_EQ(panel.interval(), e.control_period());
  EXPECT_EQ(sensors.capacity, static_cast<int>(std::lround(2 / e.control_period())) + 1);
  EXPECT_EQ(sensors.count, sensors.capacity);
  for (std::size_t i = 0; i < e.sensors().size(); ++i)
    EXPECT_EQ(sensors.ring[static_cast<std::size_t>(sensors.newest) * e.sensors().size() + i],
              static_cast<float>(e.sensors()[i]));
  EXPECT_EQ(data.plots[2].name, "E");
  EXPECT_EQ(data.plots[3].name, "feedback strength");
  EXPECT_EQ(data.matrix.rows, static_cast<int>(e.motors().size()));
  EXPECT_EQ(data.matrix.cols, static_cast<int>(e.sensors().size()));
}
