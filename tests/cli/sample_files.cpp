#include "sample_files.hpp"

#include <gegl.h>
#include <stdlib.h>  // mkdtemp

#include <ImfRgbaFile.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "image_io.hpp"
#include "io/gegl_session.hpp"

namespace fur::test {
namespace {

namespace fs = std::filesystem;

using cli::io::BufferPtr;
using cli::io::NodePtr;

[[noreturn]] void fail(const fs::path& file, const std::string& why) {
  throw std::runtime_error("write_sample " + file.string() + ": " + why);
}

bool is_integer_format(SampleFormat format) { return !sample_is_floating_point(format); }

// The image's pixels with the channel count the format stores.
std::vector<float> with_channels(const fur::Image& image, int channels, const fs::path& file) {
  const bool grey_to_rgb = image.channels == 1 && channels == 3;
  const bool make_opaque = image.channels == 3 && channels == 4;
  if (image.channels != channels && !grey_to_rgb && !make_opaque)
    fail(file, "cannot write a " + std::to_string(image.channels) + "-channel image as " +
                   std::to_string(channels) + " channels");
  std::vector<float> values;
  values.reserve(image.pixel_count() * channels);
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    const float* pixel = &image.pixels[i * image.channels];
    for (int c = 0; c < channels; ++c) {
      if (grey_to_rgb)
        values.push_back(pixel[0]);
      else if (make_opaque && c == 3)
        values.push_back(1.0f);
      else
        values.push_back(pixel[c]);
    }
  }
  return values;
}

// Integer files store [0,1], sRGB-encoded unless the caller gave stored values.
void to_file_values(std::vector<float>& values, int channels, SampleFormat format,
                    SampleValues meaning) {
  if (!is_integer_format(format)) return;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const bool is_alpha = channels == 4 && i % 4 == 3;
    float v = std::clamp(values[i], 0.0f, 1.0f);
    if (meaning == SampleValues::linear && !is_alpha) v = fur::cli::linear_to_srgb(v);
    values[i] = v;
  }
}

// How GEGL writes one format: the saver, the babl format of the values handed
// to it, the format the buffer keeps them in (tiff-save writes the type it is
// given) and the saver's settings.
struct GeglSaver {
  const char* operation;
  const char* values_format;
  const char* storage_format;
  std::function<void(GeglNode*)> configure;
};

std::function<void(GeglNode*)> bit_depth(int bits) {
  return [bits](GeglNode* saver) { gegl_node_set(saver, "bitdepth", bits, nullptr); };
}

std::function<void(GeglNode*)> tiff_depth(int bits, bool floating_point) {
  return [bits, floating_point](GeglNode* saver) {
    gegl_node_set(saver, "bitdepth", bits, "fp", floating_point ? 1 : 0, nullptr);
  };
}

GeglSaver gegl_saver(SampleFormat format) {
  switch (format) {
    case SampleFormat::png8: return {"gegl:png-save", "R'G'B' float", "R'G'B' float", bit_depth(8)};
    case SampleFormat::png16:
      return {"gegl:png-save", "R'G'B' float", "R'G'B' float", bit_depth(16)};
    case SampleFormat::png8_rgba:
      return {"gegl:png-save", "R'G'B'A float", "R'G'B'A float", bit_depth(8)};
    case SampleFormat::png16_gray: return {"gegl:png-save", "Y' float", "Y' float", bit_depth(16)};
    case SampleFormat::jpeg:
      return {"gegl:jpg-save", "R'G'B' float", "R'G'B' float",
              [](GeglNode* saver) { gegl_node_set(saver, "quality", 100, nullptr); }};
    case SampleFormat::tiff8:
      return {"gegl:tiff-save", "R'G'B' float", "R'G'B' u8", tiff_depth(8, false)};
    case SampleFormat::tiff16:
      return {"gegl:tiff-save", "R'G'B' float", "R'G'B' u16", tiff_depth(16, false)};
    case SampleFormat::tiff_float:
      // tiff-save converts to the R'G'B' model: labelling the linear values
      // R'G'B' makes it store them unchanged, as float TIFFs should be.
      return {"gegl:tiff-save", "R'G'B' float", "R'G'B' float", tiff_depth(32, true)};
    case SampleFormat::hdr: return {"gegl:rgbe-save", "RGB float", "RGB float", nullptr};
    case SampleFormat::exr_float: return {"gegl:exr-save", "RGB float", "RGB float", nullptr};
    case SampleFormat::ppm:
      return {"gegl:ppm-save", "R'G'B' float", "R'G'B' float", [](GeglNode* saver) {
                gegl_node_set(saver, "bitdepth", 8, "rawformat", TRUE, nullptr);
              }};
    case SampleFormat::exr_half:  // written with OpenEXR: exr-save writes only float
    case SampleFormat::pgm:       // written by hand: ppm-save writes only P6
      break;
  }
  throw std::logic_error("no GEGL saver for " + sample_format_name(format));
}

void save_with_gegl(const fs::path& file, const std::vector<float>& values, int width,
                    int height, const GeglSaver& saver) {
  const cli::io::GeglFileLock lock;  // starts GEGL if nothing has yet
  const GeglRectangle extent{0, 0, width, height};
  BufferPtr buffer(gegl_buffer_new(&extent, babl_format(saver.storage_format)));
  gegl_buffer_set(buffer.get(), &extent, 0, babl_format(saver.values_format), values.data(),
                  GEGL_AUTO_ROWSTRIDE);
  NodePtr graph(gegl_node_new());
  GeglNode* source = gegl_node_new_child(graph.get(), "operation", "gegl:buffer-source",
                                         "buffer", buffer.get(), nullptr);
  GeglNode* sink = gegl_node_new_child(graph.get(), "operation", saver.operation, "path",
                                       file.c_str(), nullptr);
  if (saver.configure) saver.configure(sink);
  gegl_node_link(source, sink);
  gegl_node_process(sink);
}

void write_half_exr(const fs::path& file, const std::vector<float>& rgb, int width,
                    int height) {
  std::vector<Imf::Rgba> pixels(rgb.size() / 3);
  for (std::size_t i = 0; i < pixels.size(); ++i)
    pixels[i] = Imf::Rgba(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2], 1.0f);
  Imf::RgbaOutputFile out(file.c_str(), width, height, Imf::WRITE_RGB);
  out.setFrameBuffer(pixels.data(), 1, width);
  out.writePixels(height);
}

// GEGL's ppm-save writes only P6, so PGM is written here.
void write_pgm(const fs::path& file, const std::vector<float>& grey, int width, int height) {
  std::ofstream out(file, std::ios::binary);
  out << "P5\n" << width << ' ' << height << "\n255\n";
  for (float v : grey) out.put(static_cast<char>(std::lround(v * 255.0f)));
  if (!out) fail(file, "cannot write the file");
}

void write_file(const fs::path& file, const std::vector<float>& values, int width, int height,
                SampleFormat format) {
  if (format == SampleFormat::exr_half) return write_half_exr(file, values, width, height);
  if (format == SampleFormat::pgm) return write_pgm(file, values, width, height);
  save_with_gegl(file, values, width, height, gegl_saver(format));
}

}  // namespace

const std::vector<SampleFormat>& all_sample_formats() {
  static const std::vector<SampleFormat> formats{
      SampleFormat::png8,     SampleFormat::png16,      SampleFormat::png8_rgba,
      SampleFormat::png16_gray, SampleFormat::jpeg,     SampleFormat::tiff8,
      SampleFormat::tiff16,   SampleFormat::tiff_float, SampleFormat::hdr,
      SampleFormat::exr_half, SampleFormat::exr_float,  SampleFormat::pgm,
      SampleFormat::ppm};
  return formats;
}

std::string sample_format_name(SampleFormat format) {
  switch (format) {
    case SampleFormat::png8: return "png8";
    case SampleFormat::png16: return "png16";
    case SampleFormat::png8_rgba: return "png8_rgba";
    case SampleFormat::png16_gray: return "png16_gray";
    case SampleFormat::jpeg: return "jpeg";
    case SampleFormat::tiff8: return "tiff8";
    case SampleFormat::tiff16: return "tiff16";
    case SampleFormat::tiff_float: return "tiff_float";
    case SampleFormat::hdr: return "hdr";
    case SampleFormat::exr_half: return "exr_half";
    case SampleFormat::exr_float: return "exr_float";
    case SampleFormat::pgm: return "pgm";
    case SampleFormat::ppm: return "ppm";
  }
  return "unknown";
}

std::string sample_extension(SampleFormat format) {
  switch (format) {
    case SampleFormat::png8:
    case SampleFormat::png16:
    case SampleFormat::png8_rgba:
    case SampleFormat::png16_gray: return ".png";
    case SampleFormat::jpeg: return ".jpg";
    case SampleFormat::tiff8:
    case SampleFormat::tiff16:
    case SampleFormat::tiff_float: return ".tif";
    case SampleFormat::hdr: return ".hdr";
    case SampleFormat::exr_half:
    case SampleFormat::exr_float: return ".exr";
    case SampleFormat::pgm: return ".pgm";
    case SampleFormat::ppm: return ".ppm";
  }
  return "";
}

int sample_channels(SampleFormat format) {
  switch (format) {
    case SampleFormat::png8_rgba: return 4;
    case SampleFormat::png16_gray:
    case SampleFormat::pgm: return 1;
    default: return 3;
  }
}

bool sample_is_floating_point(SampleFormat format) {
  return format == SampleFormat::tiff_float || format == SampleFormat::hdr ||
         format == SampleFormat::exr_half || format == SampleFormat::exr_float;
}

void write_sample(const fs::path& file, const fur::Image& image, SampleFormat format,
                  SampleValues values) {
  if (image.empty()) fail(file, "the image is empty");
  const int channels = sample_channels(format);
  std::vector<float> file_values = with_channels(image, channels, file);
  to_file_values(file_values, channels, format, values);
  fs::remove(file);
  write_file(file, file_values, image.width, image.height, format);
  std::error_code error;
  if (fs::file_size(file, error) == 0 || error) fail(file, "the saver wrote nothing");
}

void write_truncated_copy(const fs::path& source, const fs::path& target, double fraction) {
  std::ifstream in(source, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail()) throw std::runtime_error("cannot read " + source.string());
  const auto keep = static_cast<std::size_t>(std::clamp(fraction, 0.0, 1.0) * bytes.size());
  std::ofstream out(target, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(keep));
  if (!out) throw std::runtime_error("cannot write " + target.string());
}

ScratchDir::ScratchDir() {
  std::string pattern = (fs::temp_directory_path() / "fur-test-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr)
    throw std::system_error(errno, std::generic_category(), "cannot make a scratch folder");
  path_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;  // a destructor must not throw; a leftover temp folder is harmless
  fs::remove_all(path_, ignored);
}

}  // namespace fur::test
