// test_guide_wave.cpp: the planar snake program under the opposite shift coupling
// (guide.sign=-1) waves, with the joints' phase lag of the sign the shift asks for; the plain
// coupling of the same strength and delay does not.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "playful/robots/programs.hpp"
#include "playful/sim/analysis/modes.hpp"
#include "playful/sim/app/setup.hpp"

using namespace playful;

namespace {

// a window of modes.csv: its label and its lag (rad; has_lag false when undefined)
struct Window {
  std::string label;
  bool has_lag = false;
  double lag = 0;
};

// the planar snake program for `seed`, coupled by the shift `shift` of sign `sign` (delay 3,
// gain 0.25, threshold 0.1: docs/guided.md), run for `seconds`: its modes windows
std::vector<Window> coupled_snake(std::uint64_t seed, int shift, int sign, double seconds) {
  const auto& info = sim::bundled_program("snake");
  sim::Program program(info.name, info.description, info.default_simtime);
  auto setup = info.make();
  setup->bind(program);
  program.bind_shared();
  const std::vector<std::pair<std::string, std::string>> sets = {
      {"snake.kind", "planar"},
      {"guide.coupling", "shift"},
      {"guide.shift", std::to_string(shift)},
      {"guide.sign", std::to_string(sign)},
      {"guide.delay", "3"},
      {"guide.gain", "0.25"},
      {"guide.threshold", "0.1"}};
  for (const auto& [k, v] : sets) program.params().set(k, v);
  program.params().validate();
  sim::Assembly parts = setup->build(seed);
  sim::ModesObserver modes(*parts.experiment, program.modes(), seconds, program.mode_rules());
  parts.experiment->add_observer(modes);
  while (parts.experiment->time() < seconds) parts.experiment->step();
  // the windows as modes.csv has them
  const auto dir = std::filesystem::temp_directory_path() /
                   ("playful-wave-" + std::to_string(::getpid()) + "-" + std::to_string(seed));
  std::filesystem::create_directories(dir);
  modes.write_csv(dir);
  std::ifstream in(dir / "modes.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream h(line);
    for (std::string f; std::getline(h, f, ',');) header.push_back(f);
  }
  std::vector<Window> out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    Window w;
    std::size_t i = 0;
    for (std::string f; std::getline(row, f, ','); ++i) {
      if (header[i] == "label") w.label = f;
      if (header[i] == "lag_rad" && !f.empty() && f != "nan") {
        w.has_lag = true;
        w.lag = std::stod(f);
      }
    }
    out.push_back(w);
  }
  std::filesystem::remove_all(dir);
  return out;
}

// the share of the windows from `first` on that are `wave` with a lag of the sign `sign`
double asked_waves(const std::vector<Window>& windows, std::size_t first, int sign) {
  int n = 0, asked = 0;
  for (std::size_t i = first; i < windows.size(); ++i, ++n)
    asked += windows[i].label == "wave" && windows[i].has_lag && windows[i].lag * sign > 0;
  return n > 0 ? static_cast<double>(asked) / n : 0.0;
}

}  // namespace

// measured (seeds 1-2, the last 90 s of 240): 1.0 under either shift; the plain coupling 0.0
TEST(GuideWave, TheOppositeCouplingWavesInTheDirectionOfItsShift) {
  constexpr double kSeconds = 240;
  constexpr std::size_t kFirst = 30;  // windows of 5 s: the last 90 s
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    // shift +1 asks for lag < 0 (each joint ahead of its tail-side neighbour), shift -1 for > 0
    const auto up = coupled_snake(seed, 1, -1, kSeconds);
    const auto down = coupled_snake(seed, -1, -1, kSeconds);
    ASSERT_EQ(up.size(), 48u);
    const double a = asked_waves(up, kFirst, -1), b = asked_waves(down, kFirst, 1);
    EXPECT_GE(a, 0.7) << "seed " << seed << ", shift +1";
    EXPECT_GE(b, 0.7) << "seed " << seed << ", shift -1";
    RecordProperty("up" + std::to_string(seed), std::to_string(a));
    RecordProperty("down" + std::to_string(seed), std::to_string(b));
    // the plain coupling, of the same shift, delay and gain, asks for what a coil gives
    const auto plain = coupled_snake(seed, 1, 1, kSeconds);
    const double c = asked_waves(plain, kFirst, -1) + asked_waves(plain, kFirst, 1);
    EXPECT_LT(c, 0.5) << "seed " << seed << ", plain coupling";
    RecordProperty("plain" + std::to_string(seed), std::to_string(c));
  }
}
