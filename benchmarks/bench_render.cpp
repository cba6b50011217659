// bench_render.cpp: milliseconds per rendered frame of the dog in the barrier arena, at 640x480
// and 1280x720, shadows on and off, multisampling and supersampling on and off. The scene is the
// real one (World::export_scene of a Dog in a BarrierArena), the dog moving between frames (not
// timed). Wall time per frame, and the process CPU time per frame (llvmpipe's threads included).
// BM_RenderDogArenaOverlay draws the same frames with the brain panel of --overlay beside them
// (320 pixels: a 12 x 12 heat map, 12 sensors and 12 motors over 251 samples, E and feedback).
// Set PLAYFUL_BENCH_RENDER_PNG=<file> to also write one frame of it for a look.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "playful/physics/arena.hpp"
#include "playful/render/render.hpp"
#include "playful/robots/dog/dog.hpp"

namespace {

namespace ph = playful::physics;
using playful::Scene;

// the real scene: the dog in the barrier arena (published gravity), moved by sine motor targets
// between frames so that the camera and the shadows follow a moving body
class DogArena {
 public:
  DogArena()
      : world_(world_config(), 1),
        arena_(world_),
        dog_(world_, ph::DogConfig{}),
        y_(dog_.motor_count()) {}
  // advances 1/25 s of simulated time
  void advance() {
    for (std::size_t i = 0; i < y_.size(); ++i)
      y_[i] = 0.6 * std::sin(2 * std::numbers::pi * 0.5 * world_.time() + static_cast<double>(i));
    dog_.act(y_);
    for (int k = 0; k < 4; ++k) world_.step();
  }
  // the scene as the experiment programs export it
  const Scene& scene() {
    scene_.clear();
    world_.export_scene(scene_);
    scene_.focus = dog_.trunk().position();
    return scene_;
  }
  double time() const { return world_.time(); }

 private:
  static ph::WorldConfig world_config() {
    ph::WorldConfig w;
    w.gravity = 3;
    return w;
  }
  ph::World world_;
  ph::BarrierArena arena_;
  ph::Dog dog_;
  std::vector<double> y_;
  Scene scene_;
};

// process CPU time (all threads, llvmpipe's included), ms
double process_cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
         (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

// args: width, height, shadows (0/1), GL multisamples (0 = off), supersampling factor
void BM_RenderDogArena(benchmark::State& state) {
  playful::render::RenderConfig config;
  config.width = static_cast<int>(state.range(0));
  config.height = static_cast<int>(state.range(1));
  config.shadows = state.range(2) != 0;
  config.msaa_samples = static_cast<int>(state.range(3));
  config.antialias = static_cast<int>(state.range(4));
  playful::render::Renderer renderer(config);
  DogArena dog;
  renderer.render(dog.scene(), 0);
  double cpu_start = process_cpu_ms();
  for (auto _ : state) {
    // the physics between frames is not timed
    state.PauseTiming();
    dog.advance();
    state.ResumeTiming();
    const auto& image = renderer.render(dog.scene(), dog.time());
    benchmark::DoNotOptimize(image.rgb.data());
  }
  double frames = static_cast<double>(state.iterations());
  state.counters["ms_per_frame"] =
      benchmark::Counter(frames * 1e-3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cpu_ms_per_frame"] = (process_cpu_ms() - cpu_start) / frames;
  state.counters["shapes"] = static_cast<double>(dog.scene().shapes.size());
  state.SetLabel(renderer.gl_renderer());
}

// the panel's data as a dog run fills it: C, two rings of 12 channels and two of one
struct DogPanel {
  static constexpr int kCapacity = 251;
  std::vector<double> c = std::vector<double>(144);
  std::vector<float> sensors = std::vector<float>(kCapacity * 12);
  std::vector<float> motors = std::vector<float>(kCapacity * 12);
  std::vector<float> e = std::vector<float>(kCapacity);
  std::vector<float> feedback = std::vector<float>(kCapacity);
  std::array<playful::render::OverlayPlot, 4> plots;
  playful::render::OverlayData data;
  DogPanel() {
    for (int i = 0; i < 144; ++i) c[i] = (i % 13 == 0 ? 1.2 : 0.3 * std::sin(i));
    for (int t = 0; t < kCapacity; ++t) {
      for (int k = 0; k < 12; ++k) {
        sensors[t * 12 + k] = static_cast<float>(0.8 * std::sin(0.1 * t + k));
        motors[t * 12 + k] = static_cast<float>(0.9 * std::cos(0.13 * t + k));
      }
      e[t] = static_cast<float>(0.01 + 0.005 * std::sin(0.05 * t));
      feedback[t] = static_cast<float>(1.1 + 0.1 * std::cos(0.07 * t));
    }
    const std::array<std::pair<const char*, std::span<const float>>, 4> rings = {
        {{"sensors x", sensors}, {"motors y", motors}, {"E", e}, {"feedback strength", feedback}}};
    for (std::size_t i = 0; i < plots.size(); ++i) {
      plots[i].name = rings[i].first;
      plots[i].ring = rings[i].second;
      plots[i].channels = i < 2 ? 12 : 1;
      plots[i].capacity = plots[i].count = kCapacity;
      plots[i].newest = static_cast<int>(i) * 17;
      plots[i].autoscale = i >= 2;
      plots[i].weight = i < 2 ? 2.0f : 1.0f;
    }
    data.label = "mode: trot";
    data.matrix = {"C", c, 12, 12, 0};
    data.plots = plots;
  }
};

// args: width, height, shadows (0/1), panel width: the frame with the brain panel beside it
void BM_RenderDogArenaOverlay(benchmark::State& state) {
  playful::render::RenderConfig config;
  config.width = static_cast<int>(state.range(0));
  config.height = static_cast<int>(state.range(1));
  config.shadows = state.range(2) != 0;
  playful::render::Renderer renderer(config, {}, static_cast<int>(state.range(3)));
  DogArena dog;
  DogPanel panel;
  renderer.render(dog.scene(), 0, panel.data);
  double cpu_start = process_cpu_ms();
  for (auto _ : state) {
    state.PauseTiming();
    dog.advance();
    state.ResumeTiming();
    const auto& image = renderer.render(dog.scene(), dog.time(), panel.data);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  double frames = static_cast<double>(state.iterations());
  state.counters["ms_per_frame"] =
      benchmark::Counter(frames * 1e-3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cpu_ms_per_frame"] = (process_cpu_ms() - cpu_start) / frames;
  state.SetLabel(renderer.gl_renderer());
  // an optional look at one frame with the panel
  if (const char* png = std::getenv("PLAYFUL_BENCH_OVERLAY_PNG"))
    playful::render::write_png(png, renderer.render(dog.scene(), dog.time(), panel.data));
}

BENCHMARK(BM_RenderDogArenaOverlay)
    ->ArgNames({"w", "h", "shadows", "panel"})
    ->Args({640, 480, 1, 320})
    ->Args({640, 480, 0, 320})
    ->Args({1280, 720, 1, 480})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_RenderDogArena)
    ->ArgNames({"w", "h", "shadows", "msaa", "ss"})
    ->Args({640, 480, 1, 0, 1})
    ->Args({640, 480, 0, 0, 1})
    ->Args({640, 480, 1, 4, 1})
    ->Args({640, 480, 0, 4, 1})
    ->Args({640, 480, 1, 0, 2})
    ->Args({1280, 720, 1, 0, 1})
    ->Args({1280, 720, 0, 0, 1})
    ->Args({1280, 720, 1, 4, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // an optional look at one frame
  if (const char* png = std::getenv("PLAYFUL_BENCH_RENDER_PNG")) {
    DogArena dog;
    playful::render::write_png(png, playful::render::snapshot(dog.scene()));
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
