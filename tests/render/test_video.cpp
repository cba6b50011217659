// test_video.cpp: numbered PNG frames, and H.264 video through ffmpeg (skipped without ffmpeg):
// ffprobe accepts the file, odd paths work, a missing or dying ffmpeg gives a clear error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <optional>

#include "playful/base/process.hpp"
#include "playful/render/image.hpp"
#include "playful/render/renderer.hpp"
#include "playful/render/video.hpp"

namespace {

using namespace playful;
using namespace playful::render;
namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

// runs a program (argument vector, no shell) and returns its standard output (through a
// temporary file), or nothing if it fails to start or exits with an error
std::optional<std::string> run(const std::vector<std::string>& args) {
  std::FILE* file = std::tmpfile();
  if (!file) return std::nullopt;
  base::ProcessOptions options;
  options.output = base::Output::to(fileno(file));
  bool ok = false;
  try {
    ok = base::run(args, options).ok();
  } catch (const std::runtime_error&) {
  }
  std::string out;
  std::rewind(file);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, file)) > 0) out.append(buf, n);
  std::fclose(file);
  if (!ok) return std::nullopt;
  return out;
}

// true when `program` is in PATH (it starts, whatever it makes of -version)
bool have(const std::string& program) {
  try {
    base::run({program, "-version"});
    return true;
  } catch (const base::ProgramNotFound&) {
    return false;
  }
}

// a frame with a bright square moving with i
Image test_frame(int w, int h, int i) {
  Image image;
  image.resize(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      bool square = x >= 2 * i && x < 2 * i + 16 && y >= 10 && y < 26;
      p[0] = square ? 250 : 20;
      p[1] = static_cast<std::uint8_t>(y * 2);
      p[2] = 90;
    }
  return image;
}

// what ffprobe says of the first video stream: "codec,width,height,frames"
std::string probe(const fs::path& file) {
  auto out = run({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                  "-show_entries", "stream=codec_name,width,height,pix_fmt,nb_read_frames", "-of",
                  "csv=p=0", "file:" + file.string()});
  if (!out) return "ffprobe failed";
  while (!out->empty() && (out->back() == '\n' || out->back() == '\r')) out->pop_back();
  return *out;
}

void make_video(const fs::path& file, int frames) {
  VideoWriter video(file, 96, 64, 25);
  for (int i = 0; i < frames; ++i) video.write(test_frame(96, 64, i));
  EXPECT_EQ(video.frames(), frames);
  video.close();
}

bool have_ffmpeg() { return have("ffmpeg"); }

TEST(Video, FfprobeAcceptsTheFile) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed (not in PATH)";
  if (!have("ffprobe")) GTEST_SKIP() << "ffprobe is not installed (not in PATH)";
  TempDir dir("playful-video");
  fs::path file = dir.path / "video.mp4";
  make_video(file, 12);
  ASSERT_TRUE(fs::exists(file));
  EXPECT_GT(fs::file_size(file), 200u);
  EXPECT_EQ(probe(file), "h264,96,64,yuv420p,12");
}

TEST(Video, PathWithSpacesQuotesDollarAndSemicolon) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed (not in PATH)";
  TempDir dir("playful-video-odd");
  fs::path odd = dir.path / "run 'one' \"two\" $HOME; echo x";
  fs::create_directories(odd);
  fs::path file = odd / "my video; $(rm -rf y) 'q'.mp4";
  make_video(file, 5);
  ASSERT_TRUE(fs::exists(file));
  EXPECT_GT(fs::file_size(file), 100u);
  // nothing was created next to it by a shell
  EXPECT_EQ(std::distance(fs::directory_iterator(odd), fs::directory_iterator()), 1);
  if (have("ffprobe")) {
    EXPECT_EQ(probe(file), "h264,96,64,yuv420p,5");
  }
}

TEST(Video, RenderedFramesMakeAVideo) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed (not in PATH)";
  TempDir dir("playful-video-render");
  RenderConfig config;
  config.width = 160;
  config.height = 120;
  Renderer renderer(config);
  Scene scene;
  SceneShape s;
  s.kind = ShapeKind::sphere;
  s.size = {0.3, 0, 0};
  scene.shapes.push_back(s);
  VideoWriter video(dir.path / "video.mp4", 160, 120, 25);
  for (int i = 0; i < 10; ++i) {
    scene.shapes[0].pose.position = {0.1 * i, 0, 0.3};
    scene.focus = scene.shapes[0].pose.position;
    video.write(renderer.render(scene, i / 25.0));
  }
  EXPECT_NO_THROW(video.close());
  EXPECT_GT(fs::file_size(dir.path / "video.mp4"), 200u);
}

TEST(Video, MissingFfmpegIsAClearError) {
  TempDir dir("playful-video-nopath");
  std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", dir.path.c_str(), 1);
  try {
    VideoWriter video(dir.path / "v.mp4", 64, 48, 25);
    ::setenv("PATH", old.c_str(), 1);
    FAIL() << "no exception without ffmpeg in PATH";
  } catch (const std::runtime_error& e) {
    ::setenv("PATH", old.c_str(), 1);
    EXPECT_STREQ(e.what(), "ffmpeg not found: install ffmpeg or run without --video");
  }
  // another encoder, by name or by path
  VideoConfig config;
  for (const std::string program : {"definitely-not-a-program-xyz", "/no/such/encoder"}) {
    config.program = program;
    try {
      VideoWriter video(dir.path / "v.mp4", 64, 48, 25, config);
      FAIL() << "no exception for " << program;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()),
                "video encoder '" + program + "' not found: install ffmpeg or run without --video");
    }
  }
}

TEST(Video, DyingEncoderIsAnErrorNotACrash) {
  // "false" exits at once without reading: writes hit a closed pipe (SIGPIPE must not kill us)
  if (!have("false")) GTEST_SKIP() << "no 'false' program in PATH";
  TempDir dir("playful-video-dies");
  VideoConfig config;
  config.program = "false";
  VideoWriter video(dir.path / "v.mp4", 640, 480, 25, config);
  Image frame = test_frame(640, 480, 0);
  bool threw = false;
  try {
    for (int i = 0; i < 50; ++i) video.write(frame);
  } catch (const std::runtime_error& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("stopped accepting frames"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(threw);
  try {
    video.close();
    FAIL() << "close did not report the failure";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("exit code 1"), std::string::npos) << e.what();
  }
}

TEST(Video, FfmpegFailureIsReportedOnClose) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed (not in PATH)";
  // a folder that does not exist: ffmpeg cannot open its output and says so
  TempDir dir("playful-video-fail");
  VideoWriter video(dir.path / "missing" / "v.mp4", 64, 48, 25);
  bool failed = false;
  try {
    for (int i = 0; i < 3; ++i) video.write(test_frame(64, 48, i));
    video.close();
  } catch (const std::runtime_error& e) {
    failed = true;
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(failed);
}

TEST(Video, BadSizesAreInputErrors) {
  EXPECT_THROW(VideoWriter("x.mp4", 65, 48, 25), InputError);
  EXPECT_THROW(VideoWriter("x.mp4", 64, 48, 0), InputError);
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed (not in PATH)";
  TempDir dir("playful-video-size");
  VideoWriter video(dir.path / "v.mp4", 64, 48, 25);
  EXPECT_THROW(video.write(test_frame(32, 48, 0)), std::runtime_error);
}

TEST(FrameWriter, WritesNumberedPngs) {
  TempDir dir("playful-frames");
  fs::path odd = dir.path / "out 'a' $b; c";
  FrameWriter frames(odd);
  EXPECT_EQ(frames.frames_dir(), odd / "frames");
  auto first = frames.write(test_frame(40, 30, 0));
  auto second = frames.write(test_frame(40, 30, 1));
  EXPECT_EQ(first, odd / "frames" / "frame_000000.png");
  EXPECT_EQ(second, odd / "frames" / "frame_000001.png");
  EXPECT_EQ(frames.count(), 2);
  Image back = read_png(second);
  EXPECT_EQ(back.width, 40);
  EXPECT_EQ(back.height, 30);
  EXPECT_EQ(back.pixel(2, 10)[0], 250);
}

}  // namespace
