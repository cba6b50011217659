// test_image.cpp: PNG files written are valid: their bytes, libpng's reading, odd paths.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "playful/render/image.hpp"
#include "playful/render/renderer.hpp"

namespace {

using namespace playful::render;
namespace fs = std::filesystem;

// a fresh folder under the system temporary folder, removed at the end of the test
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::uint32_t big_endian(const std::vector<unsigned char>& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
         (std::uint32_t{b[at + 2]} << 8) | b[at + 3];
}

Image gradient(int w, int h) {
  Image image;
  image.resize(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 5);
      p[1] = static_cast<std::uint8_t>(y * 7);
      p[2] = static_cast<std::uint8_t>((x + y) % 256);
    }
  return image;
}

void check_round_trip(const fs::path& file) {
  Image image = gradient(37, 23);
  image.pixel(5, 9)[0] = 201;
  write_png(file, image);
  // the file starts with the PNG signature and an IHDR of the right size, 8-bit RGB
  std::ifstream in(file, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 33u);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature, signature + 8, bytes.begin()));
  EXPECT_EQ(std::string(bytes.begin() + 12, bytes.begin() + 16), "IHDR");
  EXPECT_EQ(big_endian(bytes, 16), 37u);
  EXPECT_EQ(big_endian(bytes, 20), 23u);
  EXPECT_EQ(bytes[24], 8);  // bit depth
  EXPECT_EQ(bytes[25], 2);  // colour type RGB
  // libpng reads back exactly the same pixels
  Image back = read_png(file);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.pixel(5, 9)[0], 201);
  EXPECT_EQ(back.pixel(36, 22)[1], static_cast<std::uint8_t>(22 * 7));
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(Png, RoundTripIsExact) {
  TempDir dir("playful-png");
  check_round_trip(dir.path / "a.png");
}

TEST(Png, PathWithSpacesQuotesDollarAndSemicolon) {
  TempDir dir("playful-png-odd");
  fs::path odd = dir.path / "my frames 'q' \"dq\" $HOME; rm -rf x";
  fs::create_directories(odd);
  check_round_trip(odd / "frame $1; 'x'.png");
}

TEST(Png, RenderedFrameHasTheAskedSize) {
  TempDir dir("playful-png-frame");
  RenderConfig config;
  config.width = 200;
  config.height = 150;
  playful::Scene scene;
  Image image = snapshot(scene, CameraConfig{}, config);
  write_png(dir.path / "f.png", image);
  Image back = read_png(dir.path / "f.png");
  EXPECT_EQ(back.width, 200);
  EXPECT_EQ(back.height, 150);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(Png, ErrorsNameThePath) {
  Image image = gradient(4, 4);
  try {
    write_png("/nonexistent-folder-xyz/a.png", image);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder-xyz/a.png"), std::string::npos);
  }
  EXPECT_THROW(read_png("/nonexistent-folder-xyz/a.png"), std::runtime_error);
  TempDir dir("playful-png-bad");
  std::ofstream(dir.path / "not.png") << "hello";
  EXPECT_THROW(read_png(dir.path / "not.png"), std::runtime_error);
  Image empty;
  EXPECT_THROW(write_png(dir.path / "e.png", empty), std::runtime_error);
}

}  // namespace
