// bench_render.cpp: milliseconds per rendered frame of a dog-like body in the barrier arena, at
// 640x480 and 1280x720, shadows on and off, multisampling and supersampling on and off. Wall time
// per frame, and the process CPU time per frame (llvmpipe's threads included). The scene is synthetic (sizes
// from the dog and arena figures) so that the benchmark needs only the render layer.
// Set PLAYFUL_BENCH_RENDER_PNG=<file> to also write one frame of it for a look.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "playful/render/render.hpp"

namespace {

using playful::Colour;
using playful::Mat3;
using playful::Scene;
using playful::SceneShape;
using playful::ShapeKind;
using playful::Vec3;

// rotation by angle a (rad) about the world y axis (row-major)
Mat3 about_y(double a) {
  double c = std::cos(a), s = std::sin(a);
  return {c, 0, s, 0, 1, 0, -s, 0, c};
}

void add(Scene& scene, ShapeKind kind, Vec3 size, Vec3 position, Mat3 rotation, Colour colour,
         int group) {
  SceneShape s;
  s.kind = kind;
  s.size = size;
  s.pose.position = position;
  s.pose.rotation = rotation;
  s.colour = colour;
  s.group = group;
  scene.shapes.push_back(s);
}

// a capsule of radius r and straight length len from point a along the direction at angle `tilt`
// from straight down (rad, positive towards +x); returns its lower end
Vec3 limb(Scene& scene, Vec3 top, double r, double len, double tilt, Colour colour) {
  Vec3 dir{std::sin(tilt), 0, -std::cos(tilt)};
  Vec3 centre{top[0] + dir[0] * len / 2, top[1], top[2] + dir[2] * len / 2};
  add(scene, ShapeKind::capsule, {r, len, 0}, centre, about_y(tilt), colour, 1);
  return {top[0] + dir[0] * len, top[1], top[2] + dir[2] * len};
}

// the dog (trunk, neck, head, tail, 4 two-part legs, 2 hind feet, eyes) at (x, y) and the arena
Scene dog_in_arena(double x, double y) {
  Scene scene;
  const Colour body{0.85f, 0.55f, 0.25f, 1};
  const Colour leg{0.55f, 0.35f, 0.20f, 1};
  const Colour dark{0.15f, 0.12f, 0.10f, 1};
  const double z = 0.6;
  add(scene, ShapeKind::box, {1.0, 0.667, 0.25}, {x, y, z}, playful::kIdentity3, body, 1);
  // neck and head tilted forward-up, tail backwards
  const double pi = std::numbers::pi;
  add(scene, ShapeKind::capsule, {0.125, 0.167, 0}, {x + 0.55, y, z + 0.15}, about_y(pi / 4), body, 1);
  add(scene, ShapeKind::capsule, {0.125, 0.25, 0}, {x + 0.75, y, z + 0.32}, about_y(pi / 2), body, 1);
  add(scene, ShapeKind::sphere, {0.035, 0, 0}, {x + 0.92, y + 0.07, z + 0.40}, playful::kIdentity3, dark, 1);
  add(scene, ShapeKind::sphere, {0.035, 0, 0}, {x + 0.92, y - 0.07, z + 0.40}, playful::kIdentity3, dark, 1);
  add(scene, ShapeKind::capsule, {0.033, 0.333, 0}, {x - 0.62, y, z + 0.12}, about_y(-pi / 3), leg, 1);
  // legs: hip, knee, (hind) ankle
  for (int front = 0; front < 2; ++front)
    for (int side = -1; side <= 1; side += 2) {
      Vec3 hip{x + (front ? 0.45 : -0.45), y + side * 0.26, z - 0.05};
      double len = front ? 0.30 : 0.27;
      double hip_angle = front ? pi / 12 : 0;
      double knee = front ? -pi / 5 : pi / 5;
      Vec3 knee_point = limb(scene, hip, 0.06, len, hip_angle, leg);
      Vec3 ankle = limb(scene, knee_point, 0.06, len, hip_angle + knee, leg);
      if (!front) limb(scene, ankle, 0.05, 0.15, hip_angle + knee - pi / 3, dark);
    }
  // arena: 4 square rings of wall boxes (centre line, height), thickness 0.2
  const double rings[4][2] = {{2.1, 0.06}, {4.1, 0.21}, {6.1, 0.36}, {8.1, 0.51}};
  const Colour wall{0.35f, 0.45f, 0.70f, 1};
  for (const auto& ring : rings) {
    double c = ring[0], h = ring[1], t = 0.2;
    add(scene, ShapeKind::box, {2 * c + t, t, h}, {0, c, h / 2}, playful::kIdentity3, wall, 0);
    add(scene, ShapeKind::box, {2 * c + t, t, h}, {0, -c, h / 2}, playful::kIdentity3, wall, 0);
    add(scene, ShapeKind::box, {t, 2 * c - t, h}, {c, 0, h / 2}, playful::kIdentity3, wall, 0);
    add(scene, ShapeKind::box, {t, 2 * c - t, h}, {-c, 0, h / 2}, playful::kIdentity3, wall, 0);
  }
  scene.focus = {x, y, z};
  return scene;
}

// process CPU time (all threads, llvmpipe's included), ms
double process_cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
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
  Scene scene = dog_in_arena(0, 0);
  renderer.render(scene, 0);
  double t = 0;
  double cpu_start = process_cpu_ms();
  for (auto _ : state) {
    // the dog walks a little each frame so the camera and shadows move
    t += 0.04;
    scene = dog_in_arena(0.3 * t, 0.1 * t);
    const auto& image = renderer.render(scene, t);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  double frames = static_cast<double>(state.iterations());
  state.counters["ms_per_frame"] =
      benchmark::Counter(frames * 1e-3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cpu_ms_per_frame"] = (process_cpu_ms() - cpu_start) / frames;
  state.counters["shapes"] = static_cast<double>(scene.shapes.size());
  state.SetLabel(renderer.gl_renderer());
}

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
    playful::render::write_png(png, playful::render::snapshot(dog_in_arena(0, 0)));
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
