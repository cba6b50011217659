// image.cpp: PNG files through libpng. libpng reports errors by longjmp, so every call into it sits
// in a small function whose locals are all trivially destructible and which returns false on error.
#include "playful/render/image.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace playful::render {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// the error message buffer libpng's handler fills before it jumps
struct PngError {
  char text[256] = "unknown libpng error";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* e = static_cast<PngError*>(png_get_error_ptr(png));
  if (e) std::snprintf(e->text, sizeof e->text, "%s", message);
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

// write the header and all rows; false on a libpng error
bool encode(png_structp png, png_infop info, std::FILE* file, const Image& image) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  // fast zlib level: frames are written often during runs
  png_set_compression_level(png, 3);
  png_set_filter(png, 0, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, image.pixel(0, y));
  png_write_end(png, nullptr);
  return true;
}

// read the header and set the transforms to 8-bit RGB; false on a libpng error
bool decode_header(png_structp png, png_infop info, std::FILE* file, png_uint_32* w, png_uint_32* h,
                   std::size_t* row_bytes) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  *w = png_get_image_width(png, info);
  *h = png_get_image_height(png, info);
  *row_bytes = png_get_rowbytes(png, info);
  return true;
}

// read all rows into the given row pointers; false on a libpng error
bool decode_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

void write_png(const std::filesystem::path& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::runtime_error("write_png '" + path.string() + "': malformed image " +
                             std::to_string(image.width) + "x" + std::to_string(image.height));
  // written under "<path>.part", renamed when complete: no truncated file under the final name
  const std::filesystem::path part = path.string() + ".part";
  auto fail = [&](const std::string& why) {
    std::error_code ec;
    std::filesystem::remove(part, ec);
    throw std::runtime_error("write_png '" + path.string() + "': " + why);
  };
  File file(std::fopen(part.c_str(), "wb"));
  if (!file) fail(std::string("cannot open for writing: ") + std::strerror(errno));
  PngError error;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  if (!png) fail("out of memory");
  png_infop info = png_create_info_struct(png);
  errno = 0;
  bool ok = info && encode(png, info, file.get(), image);
  png_destroy_write_struct(&png, info ? &info : nullptr);
  // a failed write says why (a full disk, a file size limit)
  const int written_errno = errno;
  if (!ok)
    fail(error.text +
         (written_errno ? std::string(" (") + std::strerror(written_errno) + ")" : ""));
  if (std::fflush(file.get()) != 0 || std::ferror(file.get()))
    fail(std::string("write error: ") + std::strerror(errno));
  if (std::fclose(file.release()) != 0)
    fail(std::string("write error on close: ") + std::strerror(errno));
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) fail("cannot rename the part file: " + ec.message());
}

Image read_png(const std::filesystem::path& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error("read_png: cannot open '" + path.string() + "'");
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw std::runtime_error("read_png '" + path.string() + "': not a PNG file");
  PngError error;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  if (!png) throw std::runtime_error("read_png: out of memory");
  // the libpng handles are released on every path out of here
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp* p;
    png_infop* i;
    ~Guard() { png_destroy_read_struct(p, *i ? i : nullptr, nullptr); }
  } guard{&png, &info};
  if (!info) throw std::runtime_error("read_png: out of memory");
  png_uint_32 w = 0;
  png_uint_32 h = 0;
  std::size_t row_bytes = 0;
  if (!decode_header(png, info, file.get(), &w, &h, &row_bytes))
    throw std::runtime_error("read_png '" + path.string() + "': " + error.text);
  if (row_bytes != static_cast<std::size_t>(w) * 3)
    throw std::runtime_error("read_png '" + path.string() + "': unexpected row layout");
  Image image;
  image.resize(static_cast<int>(w), static_cast<int>(h));
  std::vector<png_bytep> rows(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = image.pixel(0, static_cast<int>(y));
  if (!decode_rows(png, rows.data()))
    throw std::runtime_error("read_png '" + path.string() + "': " + error.text);
  return image;
}

}  // namespace playful::render
