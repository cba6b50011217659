// the replay (--replay, docs/viewer.md): what read_replay gives back is what the run had, to the
// quantisation's bound, over more than one chunk; the program writes the folder; a frame
// allocates nothing; damaged replays are input errors
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "../malloc_counter.hpp"
#include "playful/base/files.hpp"
#include "playful/control/homeokinesis.hpp"
#include "playful/errors.hpp"
#include "playful/robots/programs.hpp"
#include "playful/sim/app/setup.hpp"
#include "playful/sim/output/recorder.hpp"
#include "playful/sim/output/replay.hpp"
#include "sim/output/replay_writer.hpp"

using namespace playful;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(PLAYFUL_BINARY_DIR) / "tests" / "scratch" / ("replay_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// a program's parts built with its defaults
struct Built {
  explicit Built(const std::string& name)
      : info(sim::bundled_program(name)),
        program(info.name, info.description, info.default_simtime),
        setup(info.make()) {
    setup->bind(program);
    program.bind_shared();
    program.params().validate();
    parts = setup->build(1);
  }
  const sim::ProgramInfo& info;
  sim::Program program;
  std::unique_ptr<sim::ProgramSetup> setup;
  sim::Assembly parts;
};

// what the run had at each frame the writer took: the robot shapes' poses, the series row, C, A
struct Truth : sim::StepObserver {
  explicit Truth(const sim::ReplayWriter& w) : writer(w) {}
  void observe(const sim::Experiment& e) override {
    if (writer.frames() == rows.size()) return;
    Scene scene;
    e.world().export_scene(scene);
    std::vector<Pose> p;
    for (const auto& s : scene.shapes)
      if (s.group > 0) p.push_back(s.pose);
    poses.push_back(p);
    std::vector<double> row(sim::series_columns(e).size());
    sim::series_row(e, row);
    rows.push_back(row);
    const auto& h = dynamic_cast<const control::Homeokinesis&>(e.controller());
    C.push_back(h.C());
    A.push_back(h.A());
  }
  const sim::ReplayWriter& writer;
  std::vector<std::vector<Pose>> poses;
  std::vector<std::vector<double>> rows;
  std::vector<Eigen::MatrixXd> C, A;
};

// the quantisation's bound for values spanning [lo, hi] within a chunk in `levels` steps, with
// float rounding
double bound(double lo, double hi, double levels) {
  return (hi - lo) / levels + 1e-6 * (1 + std::fabs(lo) + std::fabs(hi));
}

// the levels of a series column: the time 16 bits, the brain's entries 8, the others 10
double levels(const std::string& column) {
  if (column == "t") return sim::kReplayBaseLevels;
  return column.find('[') != std::string::npos ? sim::kReplayEntryLevels : sim::kReplayColumnLevels;
}

}  // namespace

TEST(Replay, QuaternionsRoundTripRotations) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 1);
  for (int k = 0; k < 200; ++k) {
    std::array<double, 4> q{n(rng), n(rng), n(rng), n(rng)};
    const Mat3 r = sim::quaternion_rotation(q);
    const Mat3 back = sim::quaternion_rotation(sim::rotation_quaternion(r));
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(back[i], r[i], 1e-12) << k;
    EXPECT_GE(sim::rotation_quaternion(r)[0], 0.0);
  }
}

TEST(Replay, ReadsBackWhatTheRunHadOverSeveralChunks) {
  Built b("sphere");
  auto& e = *b.parts.experiment;
  const auto dir = scratch("chunks");
  // 100 frames per simulated second for 12.5 s: 1251 frames, two chunks
  const double fps = 100, seconds = 12.5;
  sim::ReplayWriter writer(e, dir, fps, "sphere");
  Truth truth(writer);
  writer.record(e);
  truth.observe(e);
  e.add_observer(writer);
  e.add_observer(truth);
  while (e.time() < seconds - 1e-9) e.step();
  writer.finish();
  ASSERT_EQ(writer.frames(), truth.rows.size());

  const auto r = sim::read_replay(dir);
  EXPECT_EQ(r.version, sim::kReplayFormatVersion);
  EXPECT_EQ(r.program, "sphere");
  EXPECT_EQ(r.fps, fps);
  EXPECT_EQ(r.frames, static_cast<std::size_t>(std::lround(seconds * fps)) + 1);
  EXPECT_EQ(r.frames, truth.rows.size());
  EXPECT_GT(r.frames, sim::kReplayChunkFrames);
  EXPECT_TRUE(fs::exists(dir / "chunks" / "chunk_000001.js"));
  EXPECT_FALSE(fs::exists(dir / "chunks" / "chunk_000002.js"));
  for (const char* f : {"manifest.js", "index.html", "viewer.js"}) EXPECT_TRUE(fs::exists(dir / f));

  // the series columns without the matrices' entries, which come whole
  std::vector<std::string> expected;
  for (const auto& c : sim::series_columns(e))
    if (c.rfind("C[", 0) != 0 && c.rfind("A[", 0) != 0) expected.push_back(c);
  EXPECT_EQ(r.columns, expected);
  ASSERT_EQ(r.matrices.size(), 2u);
  EXPECT_EQ(r.matrices[0].name, "C");
  EXPECT_EQ(r.matrices[1].name, "A");
  EXPECT_EQ(r.matrices[0].rows, static_cast<int>(e.robot().motor_names().size()));
  EXPECT_EQ(r.matrices[0].cols, static_cast<int>(e.robot().sensor_names().size()));

  // the shapes: the robot's move, the environment's (if any) are static
  Scene scene;
  e.world().export_scene(scene);
  const auto robot = std::count_if(scene.shapes.begin(), scene.shapes.end(),
                                   [](const SceneShape& s) { return s.group > 0; });
  ASSERT_EQ(r.shapes.size(), static_cast<std::size_t>(robot));
  EXPECT_EQ(r.shapes.size() + r.environment.size(), scene.shapes.size());

  // every value within its chunk's quantisation bound: the bound of the whole run's range per
  // channel is at least as wide
  const auto all_columns = sim::series_columns(e);
  for (std::size_t chunk = 0; chunk * sim::kReplayChunkFrames < r.frames; ++chunk) {
    const std::size_t f0 = chunk * sim::kReplayChunkFrames;
    const std::size_t f1 = std::min(r.frames, f0 + sim::kReplayChunkFrames);
    // positions: the first shape's, the others' relative to it
    std::array<double, 3> base_bound{};
    for (std::size_t s = 0; s < r.shapes.size(); ++s)
      for (int k = 0; k < 3; ++k) {
        auto stored = [&](std::size_t f) {
          return truth.poses[f][s].position[k] - (s ? truth.poses[f][0].position[k] : 0.0);
        };
        double lo = 1e300, hi = -1e300;
        for (std::size_t f = f0; f < f1; ++f) {
          lo = std::min(lo, stored(f));
          hi = std::max(hi, stored(f));
        }
        const double tol = s == 0 ? bound(lo, hi, sim::kReplayBaseLevels)
                                  : base_bound[k] + bound(lo, hi, sim::kReplayPoseLevels);
        if (s == 0) base_bound[k] = tol;
        for (std::size_t f = f0; f < f1; ++f)
          ASSERT_NEAR(r.pose(f, s).position[k], truth.poses[f][s].position[k], tol)
              << "frame " << f << " shape " << s;
      }
    // rotations, whose quaternion entries lie in [-1, 1]
    for (std::size_t f = f0; f < f1; ++f)
      for (std::size_t s = 0; s < r.shapes.size(); ++s)
        for (int i = 0; i < 9; ++i)
          ASSERT_NEAR(r.pose(f, s).rotation[i], truth.poses[f][s].rotation[i],
                      16.0 / sim::kReplayPoseLevels)
              << "frame " << f << " shape " << s;
    // the series columns
    for (std::size_t c = 0; c < r.columns.size(); ++c) {
      const auto k = static_cast<std::size_t>(
          std::find(all_columns.begin(), all_columns.end(), r.columns[c]) - all_columns.begin());
      double lo = 1e300, hi = -1e300;
      for (std::size_t f = f0; f < f1; ++f) {
        lo = std::min(lo, truth.rows[f][k]);
        hi = std::max(hi, truth.rows[f][k]);
      }
      for (std::size_t f = f0; f < f1; ++f)
        ASSERT_NEAR(r.series(f, c), truth.rows[f][k], bound(lo, hi, levels(r.columns[c])))
            << r.columns[c] << " in frame " << f;
    }
    // the matrices, taken every matrix_every frames and held in between
    for (std::size_t m = 0; m < 2; ++m) {
      const auto& M = m == 0 ? truth.C : truth.A;
      auto taken = [&](std::size_t f) { return f / r.matrix_every * r.matrix_every; };
      for (Eigen::Index i = 0; i < M[0].rows(); ++i)
        for (Eigen::Index j = 0; j < M[0].cols(); ++j) {
          double lo = 1e300, hi = -1e300;
          for (std::size_t f = f0; f < f1; ++f) {
            lo = std::min(lo, M[taken(f)](i, j));
            hi = std::max(hi, M[taken(f)](i, j));
          }
          for (std::size_t f = f0; f < f1; ++f)
            ASSERT_NEAR(r.matrix(f, m)[static_cast<std::size_t>(i * M[0].cols() + j)],
                        M[taken(f)](i, j), bound(lo, hi, sim::kReplayMatrixLevels))
                << r.matrices[m].name << "[" << i << "][" << j << "] in frame " << f;
        }
    }
  }
  EXPECT_EQ(r.matrix_every, 40u);  // 2.5 per simulated second at 100 fps
  // the frames are 1/fps apart in simulated time
  const auto t = r.column("t");
  for (std::size_t f = 0; f < r.frames; f += 97)
    EXPECT_NEAR(r.series(f, t), r.start_time + static_cast<double>(f) / fps, 1e-3) << f;
  // the learning changed C: the heat maps have something to show
  EXPECT_GT((truth.C.back() - truth.C.front()).norm(), 1e-3);
}

TEST(Replay, TheProgramWritesItWithModes) {
  const auto dir = scratch("program");
  const std::string out = (dir / "run").string();
  std::vector<std::string> args{"dog_barriers", "--quiet",      "--simtime", "11s",   "--no-plots",
                                "--replay",     "--replay-fps", "10",        "--out", out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  ASSERT_EQ(sim::bundled_execute("dog_barriers", static_cast<int>(argv.size()), argv.data()), 0);
  const auto r = sim::read_replay(fs::path(out) / "replay");
  EXPECT_EQ(r.frames, 111u);
  EXPECT_EQ(r.fps, 10);
  EXPECT_EQ(r.modes.size(), 2u);  // two whole 5 s windows
  EXPECT_GT(r.environment.size(), 0u);
  // the last frame is the series' last row (both at t = 11 s)
  const auto series = base::read_text(fs::path(out) / "series.csv");
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::size_t at = 0;
    for (auto comma = line.find(','); comma != std::string::npos; comma = line.find(',', at)) {
      cells.push_back(line.substr(at, comma - at));
      at = comma + 1;
    }
    cells.push_back(line.substr(at));
    return cells;
  };
  const auto header = split(series.substr(0, series.find('\n')));
  const auto body = series.substr(0, series.size() - 1);
  const auto last = split(body.substr(body.rfind('\n') + 1));
  ASSERT_EQ(header.size(), last.size());
  for (const char* name : {"t", "body_x", "body_y", "E"}) {
    const auto k =
        static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    ASSERT_LT(k, header.size()) << name;
    // one chunk: its range is the replay's own
    double lo = 1e300, hi = -1e300;
    for (std::size_t f = 0; f < r.frames; ++f) {
      lo = std::min(lo, r.series(f, r.column(name)));
      hi = std::max(hi, r.series(f, r.column(name)));
    }
    EXPECT_NEAR(r.series(r.frames - 1, r.column(name)), std::stod(last[k]),
                1.01 * bound(lo, hi, levels(name)))
        << name;
  }
}

TEST(Replay, AFrameAllocatesNothingBetweenChunks) {
  Built b("dog_barriers");
  auto& e = *b.parts.experiment;
  sim::ReplayWriter writer(e, scratch("alloc"), 100, "dog_barriers");
  writer.record(e);
  // a frame every control step (0.01 s), up to just before the first chunk is written
  long during = 0;
  while (writer.frames() < sim::kReplayChunkFrames - 1) {
    e.step();
#ifdef PLAYFUL_COUNT_MALLOC
    g_allocations = 0;
    g_counting = true;
    writer.observe(e);
    g_counting = false;
    during += g_allocations.load();
#else
    writer.observe(e);
#endif
  }
  EXPECT_EQ(during, 0);
#ifdef PLAYFUL_COUNT_MALLOC
  // the counter counts
  EXPECT_GT(malloc_counter_probe(), 0);
#endif
  EXPECT_EQ(writer.frames(), sim::kReplayChunkFrames - 1);
}

TEST(Replay, BadReplaysAreInputErrors) {
  const auto dir = scratch("bad");
  EXPECT_THROW(sim::read_replay(dir / "none"), InputError);
  Built b("sphere");
  auto& e = *b.parts.experiment;
  {
    sim::ReplayWriter writer(e, dir, 25, "sphere");
    writer.record(e);
    e.add_observer(writer);
    for (int i = 0; i < 50; ++i) e.step();
    writer.finish();
    e.clear_observers();
  }
  ASSERT_NO_THROW(sim::read_replay(dir));
  // a damaged chunk
  const auto chunk = dir / "chunks" / "chunk_000000.js";
  const auto good = base::read_file(chunk);
  auto bad = good;
  bad[40] = bad[40] == 'A' ? 'B' : 'A';
  base::write_file_atomically(chunk, bad);
  EXPECT_THROW(sim::read_replay(dir), InputError);
  base::write_file_atomically(chunk, "playfulReplay.chunk(0,\"!!!\");\n");
  EXPECT_THROW(sim::read_replay(dir), InputError);
  base::write_file_atomically(chunk, good);
  // another format version
  const auto manifest = base::read_file(dir / "manifest.json");
  auto other = manifest;
  other.replace(other.find("\"version\": 1"), 12, "\"version\": 9");
  base::write_file_atomically(dir / "manifest.json", other);
  try {
    sim::read_replay(dir);
    ADD_FAILURE() << "version 9 was read";
  } catch (const InputError& x) {
    EXPECT_NE(std::string(x.what()).find("format version 9"), std::string::npos) << x.what();
  }
}
