// PNG files read and written with libpng itself, not through GEGL: GEGL's
// png-load and png-save are thin layers over the same library, and a job
// whose files are all PNG, OpenEXR or Radiance then never starts GEGL, whose
// start (it loads every one of its modules) took 0.35 s of a 4 s render.
//
// libpng reports errors by longjmp: the functions that call it (read_header,
// read_rows, write_rows) hold no C++ object that a jump could skip, and their
// callers turn a failure into fur::Error.

#include "png_file.hpp"

#include <png.h>

#include <bit>
#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "file_checks.hpp"

namespace fur::cli::io {
namespace {

namespace fs = std::filesystem;

constexpr bool kLittleEndian = std::endian::native == std::endian::little;

// libpng's first error message, kept for ours.
struct PngErrors {
  char message[200] = "";
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
  if (errors->message[0] == '\0') std::snprintf(errors->message, sizeof errors->message, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // e.g. a bad ancillary chunk: the pixels are whole

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// The image as libpng gives it to us: samples of 8 or 16 bits (palette and
// low bit depths expanded, transparency as alpha, 16-bit in this machine's
// byte order), 1 to 4 channels.
struct PngLayout {
  png_uint_32 width = 0, height = 0;
  int bits = 8, channels = 0;
};

bool read_header(png_structp png, png_infop info, std::FILE* file, PngLayout& layout) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_read_info(png, info);
  png_set_expand(png);  // palette to RGB, grey under 8 bits to 8, tRNS to alpha
  if (png_get_bit_depth(png, info) == 16 && kLittleEndian) png_set_swap(png);  // PNG stores big-endian
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  layout.width = png_get_image_width(png, info);
  layout.height = png_get_image_height(png, info);
  layout.bits = png_get_bit_depth(png, info);
  layout.channels = png_get_channels(png, info);
  return true;
}

bool read_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  return true;
}

template <typename Sample>
void scale_into(const std::vector<unsigned char>& data, const PngLayout& layout, StoredPixels& stored) {
  constexpr double top = std::numeric_limits<Sample>::max();
  std::vector<float> scale(std::size_t(top) + 1);
  for (std::size_t code = 0; code < scale.size(); ++code) scale[code] = static_cast<float>(code / top);
  const auto* samples = reinterpret_cast<const Sample*>(data.data());
  const int in = layout.channels, out = stored.stride();
  const bool alpha = stored.layout.alpha;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, stored.pixel_count()), [&](const auto& pixels) {
    for (std::size_t i = pixels.begin(); i < pixels.end(); ++i) {
      const Sample* from = samples + i * in;
      float* to = &stored.values[i * out];
      for (int c = 0; c < out - 1; ++c) to[c] = scale[from[c]];
      to[out - 1] = alpha ? scale[from[in - 1]] : 1.0f;
    }
  });
}

bool write_rows(png_structp png, png_infop info, std::FILE* file, const PngImage& image, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  const int type = image.channels == 1   ? PNG_COLOR_TYPE_GRAY
                   : image.channels == 2 ? PNG_COLOR_TYPE_GRAY_ALPHA
                   : image.channels == 3 ? PNG_COLOR_TYPE_RGB
                                         : PNG_COLOR_TYPE_RGB_ALPHA;
  png_set_IHDR(png, info, image.width, image.height, image.bits, type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);  // as GEGL's png-save wrote them: quick, a little larger
  png_write_info(png, info);
  if (image.bits == 16 && kLittleEndian) png_set_swap(png);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

StoredPixels read_png(const fs::path& path) {
  const FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) cannot_read(path, std::strerror(errno));
  PngErrors errors;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::bad_alloc();
  }
  PngLayout layout;
  const bool header_read = read_header(png, info, file.get(), layout);
  std::vector<unsigned char> data;
  std::vector<png_bytep> rows;
  bool pixels_read = false;
  if (header_read && layout.width > 0 && layout.height > 0) {
    require_within_limit(layout.width, layout.height, path);
    const std::size_t row_bytes = std::size_t(layout.width) * layout.channels * (layout.bits / 8);
    data.resize(row_bytes * layout.height);
    for (png_uint_32 y = 0; y < layout.height; ++y) rows.push_back(data.data() + y * row_bytes);
    pixels_read = read_rows(png, rows.data());
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!header_read || !pixels_read) cannot_read(path, errors.message[0] ? errors.message : "libpng could not read it");
  if (layout.width == 0 || layout.height == 0) cannot_read(path, "the image has no pixels");

  StoredPixels stored;
  stored.width = static_cast<int>(layout.width), stored.height = static_cast<int>(layout.height);
  stored.format = FileFormat::png;
  stored.layout.grey = layout.channels <= 2;
  stored.layout.alpha = layout.channels == 2 || layout.channels == 4;
  stored.layout.integer = true;
  stored.layout.type = layout.bits == 16 ? "u16" : "u8";
  stored.layout.code_top = layout.bits == 16 ? 65535 : 255;
  stored.values.resize(stored.pixel_count() * stored.stride());
  if (layout.bits == 16) scale_into<std::uint16_t>(data, layout, stored);
  else scale_into<std::uint8_t>(data, layout, stored);
  return stored;
}

void write_png(const fs::path& path, const fs::path& shown_as, const PngImage& image) {
  const FilePtr file(std::fopen(path.c_str(), "wb"));
  if (!file) cannot_write(shown_as, std::strerror(errno));
  PngErrors errors;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::bad_alloc();
  }
  const std::size_t row_bytes = std::size_t(image.width) * image.channels * (image.bits / 8);
  std::vector<png_bytep> rows;
  for (int y = 0; y < image.height; ++y) rows.push_back(const_cast<png_bytep>(image.samples) + y * row_bytes);
  const bool written = write_rows(png, info, file.get(), image, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!written) cannot_write(shown_as, errors.message[0] ? errors.message : "libpng could not write it");
  if (std::fflush(file.get()) != 0 || std::ferror(file.get())) cannot_write(shown_as, std::strerror(errno));
}

}  // namespace fur::cli::io
