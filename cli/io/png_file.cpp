// PNG files read and written with libpng itself, not through GEGL: GEGL's
// png-load and png-save are thin layers over the same library, and a job
// whose files are all PNG, OpenEXR or Radiance then never starts GEGL, whose
// start (it loads every one of its modules) took 0.35 s of a 4 s render.
//
// libpng reports errors by longjmp: the functions that call it (read_header,
// read_rows, write_rows) hold no C++ object that a jump could skip, and their
// callers turn a failure into fur::Error. A PngHandle releases libpng's state
// however they end.

#include "png_file.hpp"

#include <png.h>

#include <bit>
#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <memory>
#include <new>
#include <vector>

#include "file_checks.hpp"
#include "structure_check.hpp"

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

// libpng's state for reading or writing one file, with its error message.
class PngHandle {
 public:
  enum class Mode { read, write };
  explicit PngHandle(Mode mode) : mode_(mode) {
    png_ = mode == Mode::read ? png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors_, on_error, on_warning)
                              : png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors_, on_error, on_warning);
    info_ = png_ ? png_create_info_struct(png_) : nullptr;
    if (!info_) {
      release();
      throw std::bad_alloc();
    }
  }
  ~PngHandle() { release(); }
  PngHandle(const PngHandle&) = delete;
  PngHandle& operator=(const PngHandle&) = delete;

  png_structp png() const { return png_; }
  png_infop info() const { return info_; }
  std::string message(const char* otherwise) const { return errors_.message[0] ? errors_.message : otherwise; }

 private:
  void release() {
    if (mode_ == Mode::read) png_destroy_read_struct(&png_, &info_, nullptr);
    else png_destroy_write_struct(&png_, &info_);
  }
  Mode mode_;
  PngErrors errors_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

// The file's bytes, as libpng asks for them.
struct ByteReader {
  const Bytes& bytes;
  std::size_t at = 0;
};

void read_bytes_for_png(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<ByteReader*>(png_get_io_ptr(png));
  if (length > reader->bytes.size() - reader->at) png_error(png, truncated);
  std::memcpy(out, reader->bytes.data() + reader->at, length);
  reader->at += length;
}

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

bool read_header(png_structp png, png_infop info, ByteReader& reader, PngLayout& layout) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, &reader, read_bytes_for_png);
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

StoredPixels read_png(const fs::path& path, const Bytes& bytes) {
  const PngHandle handle(PngHandle::Mode::read);
  ByteReader reader{bytes};
  PngLayout layout;
  if (!read_header(handle.png(), handle.info(), reader, layout))
    cannot_read(path, handle.message("libpng could not read its header"));
  if (layout.width == 0 || layout.height == 0) cannot_read(path, "the image has no pixels");
  require_within_limit(layout.width, layout.height, path);
  const std::size_t row_bytes = std::size_t(layout.width) * layout.channels * (layout.bits / 8);
  BulkVector<unsigned char> data(row_bytes * layout.height);
  std::vector<png_bytep> rows;
  for (png_uint_32 y = 0; y < layout.height; ++y) rows.push_back(data.data() + y * row_bytes);
  if (!read_rows(handle.png(), rows.data())) cannot_read(path, handle.message("libpng could not read its pixels"));

  StoredPixels stored;
  stored.width = static_cast<int>(layout.width), stored.height = static_cast<int>(layout.height);
  stored.format = FileFormat::png;
  stored.layout.grey = layout.channels <= 2;
  stored.layout.alpha = layout.channels == 2 || layout.channels == 4;
  stored.layout.integer = true;
  stored.layout.type = layout.bits == 16 ? "u16" : "u8";
  if (layout.bits == 16) store_codes(reinterpret_cast<const std::uint16_t*>(data.data()), layout.channels, stored);
  else store_codes(data.data(), layout.channels, stored);
  return stored;
}

void write_png(const fs::path& path, const fs::path& shown_as, const PngImage& image) {
  const FilePtr file(std::fopen(path.c_str(), "wb"));
  if (!file) cannot_write(shown_as, std::strerror(errno));
  const PngHandle handle(PngHandle::Mode::write);
  const std::size_t row_bytes = std::size_t(image.width) * image.channels * (image.bits / 8);
  std::vector<png_bytep> rows;
  for (int y = 0; y < image.height; ++y) rows.push_back(const_cast<png_bytep>(image.samples) + y * row_bytes);
  if (!write_rows(handle.png(), handle.info(), file.get(), image, rows.data()))
    cannot_write(shown_as, handle.message("libpng could not write it"));
  if (std::fflush(file.get()) != 0 || std::ferror(file.get())) cannot_write(shown_as, std::strerror(errno));
}

}  // namespace fur::cli::io
