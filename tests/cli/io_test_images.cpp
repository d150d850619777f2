#include "io_test_images.hpp"

#include <ImfRgbaFile.h>
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <stdexcept>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace fur::test {

namespace fs = std::filesystem;

fur::Image gradient(int channels) {
  fur::Image image(test_width, test_height, channels);
  for (int y = 0; y < test_height; ++y)
    for (int x = 0; x < test_width; ++x) {
      const float r = float(x) / (test_width - 1);
      const float g = float(y) / (test_height - 1);
      const float b = 0.1f + 0.8f * (r + g) / 2;
      const std::array<float, 4> rgba{r, g, b, 1.0f - 0.9f * r};
      if (channels == 1) {
        image.at(x, y) = (r + g + b) / 3;
        continue;
      }
      for (int c = 0; c < channels; ++c) image.at(x, y, c) = rgba[c];
    }
  return image;
}

void set_pixel(fur::Image& image, int x, int y, std::array<float, 3> rgb) {
  for (int c = 0; c < std::min(image.channels, 3); ++c) image.at(x, y, c) = rgb[c];
}

fur::Image pattern(int channels) {
  fur::Image image = gradient(channels);
  set_pixel(image, 0, 0, {0, 0, 0});
  set_pixel(image, 36, 22, {1, 1, 1});
  set_pixel(image, 5, 7, {1, 0, 0});
  set_pixel(image, 20, 3, {0, 0.5f, 1});
  set_pixel(image, 11, 17, {0.002f, 0.0005f, 0.9f});  // on the sRGB curve's linear toe
  return image;
}

fur::Image hdr_pattern(bool with_negative) {
  fur::Image image = pattern(3);
  for (float& v : image.pixels) v *= 4.0f;
  set_pixel(image, 30, 10, {100.0f, 50.0f, 25.0f});
  if (with_negative) set_pixel(image, 2, 20, {-0.25f, 0.5f, 1.5f});
  return image;
}

fur::Image image_for(SampleFormat format) {
  switch (format) {
    case SampleFormat::jpeg: return gradient(3);  // lossy: no sharp pixels
    case SampleFormat::hdr: return hdr_pattern(false);  // RGBE has no negative values
    case SampleFormat::tiff_float:
    case SampleFormat::exr_half:
    case SampleFormat::exr_float: return hdr_pattern(true);
    default: return pattern(sample_channels(format));
  }
}

fur::Image expected_color(const fur::Image& image) {
  fur::Image color(image.width, image.height, 3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) color.at(x, y, c) = image.at(x, y, image.channels == 1 ? 0 : c);
  return color;
}

fur::Image solid(int width, int height, std::vector<float> value) {
  fur::Image image(width, height, static_cast<int>(value.size()));
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = value[i % value.size()];
  return image;
}

float rgbe_value(const Rgbe& pixel, int channel) {
  return pixel[3] == 0 ? 0.0f : std::ldexp(float(pixel[channel]), int(pixel[3]) - 136);
}

namespace {

// One component of a scanline: runs where at least 3 values repeat, literals
// of up to 128 values in between.
void append_rle_component(std::string& out, const std::vector<unsigned char>& values) {
  std::size_t i = 0;
  auto run_at = [&](std::size_t k) {
    std::size_t n = 1;
    while (k + n < values.size() && values[k + n] == values[k] && n < 127) ++n;
    return n;
  };
  while (i < values.size()) {
    if (const std::size_t run = run_at(i); run >= 3) {
      out += char(128 + run);
      out += char(values[i]);
      i += run;
      continue;
    }
    std::size_t end = i;
    while (end < values.size() && end - i < 128 && run_at(end) < 3) ++end;
    out += char(end - i);
    out.append(values.begin() + i, values.begin() + end);
    i = end;
  }
}

}  // namespace

std::string radiance_rle(int width, int height, const std::vector<Rgbe>& pixels,
                         bool bottom_up) {
  std::string file = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" +
                     std::string(bottom_up ? "+Y " : "-Y ") + std::to_string(height) + " +X " +
                     std::to_string(width) + "\n";
  for (int line = 0; line < height; ++line) {
    const int y = bottom_up ? height - 1 - line : line;
    file += {2, 2, char(width >> 8), char(width & 0xFF)};
    for (int c = 0; c < 4; ++c) {
      std::vector<unsigned char> component(width);
      for (int x = 0; x < width; ++x) component[x] = pixels[y * width + x][c];
      append_rle_component(file, component);
    }
  }
  return file;
}

void write_luminance_chroma_exr(const fs::path& file, const fur::Image& image) {
  std::vector<Imf::Rgba> pixels;
  for (std::size_t i = 0; i < image.pixel_count(); ++i)
    pixels.emplace_back(image.pixels[3 * i], image.pixels[3 * i + 1], image.pixels[3 * i + 2], 1.0f);
  Imf::RgbaOutputFile out(file.c_str(), image.width, image.height, Imf::WRITE_YC);
  out.setFrameBuffer(pixels.data(), 1, image.width);
  out.writePixels(image.height);
}

namespace {

// libpng's calls, with nothing a longjmp on an error could skip.
bool write_png_rows(png_structp png, png_infop info, std::FILE* file, const RawPng& raw, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, raw.width, raw.height, raw.bits, raw.palette_image ? PNG_COLOR_TYPE_PALETTE : PNG_COLOR_TYPE_GRAY,
               raw.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (raw.palette_image) {
    std::vector<png_color> colors;
    for (std::size_t i = 0; i + 2 < raw.palette.size(); i += 3)
      colors.push_back({raw.palette[i], raw.palette[i + 1], raw.palette[i + 2]});
    png_set_PLTE(png, info, colors.data(), static_cast<int>(colors.size()));
    if (!raw.alpha.empty())
      png_set_tRNS(png, info, raw.alpha.data(), static_cast<int>(raw.alpha.size()), nullptr);
  }
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

void write_raw_png(const fs::path& file, const RawPng& raw) {
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (!out) throw std::runtime_error("cannot write " + file.string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows;
  for (const auto& row : raw.rows) rows.push_back(const_cast<png_bytep>(row.data()));
  const bool written = write_png_rows(png, info, out, raw, rows.data());
  png_destroy_write_struct(&png, &info);
  std::fclose(out);
  if (!written) throw std::runtime_error("libpng could not write " + file.string());
}

void write_text(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

std::set<std::string> names_in(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    names.insert(entry.path().filename().string());
  return names;
}

}  // namespace fur::test
