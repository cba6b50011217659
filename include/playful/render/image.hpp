// image.hpp: an RGB image (top row first) and PNG files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace playful::render {

/// An 8-bit RGB image, rows top first, 3 bytes per pixel, no padding.
struct Image {
  int width = 0;                  ///< pixels
  int height = 0;                 ///< pixels
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes

  /// Resizes to width x height (contents unspecified); no allocation if the size is unchanged.
  void resize(int w, int h) {
    width = w;
    height = h;
    rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  }
  /// The 3 bytes of pixel (x, y), y counted from the top.
  std::uint8_t* pixel(int x, int y) {
    return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * 3;
  }
  /// The 3 bytes of pixel (x, y), y counted from the top.
  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * 3;
  }
};

/// Writes `image` as an 8-bit RGB PNG file; throws std::runtime_error naming the path on failure.
void write_png(const std::filesystem::path& path, const Image& image);

/// Reads an 8-bit or 16-bit PNG file (grey, RGB, with or without alpha, palette) as RGB; throws
/// std::runtime_error naming the path on failure.
Image read_png(const std::filesystem::path& path);

}  // namespace playful::render
