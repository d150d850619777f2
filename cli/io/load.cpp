// From the values a file stores to images: load_image, load_map, load_color_map.

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "fur/luminance.hpp"
#include "image_io.hpp"
#include "parallel_pixels.hpp"
#include "stored_pixels.hpp"
#include "unit_range.hpp"

namespace fur::cli {
namespace {

namespace fs = std::filesystem;
using io::StoredPixels;

std::string bit_depth_name(const std::string& type) {
  if (type == "u8") return "8-bit";
  if (type == "u16") return "16-bit";
  if (type == "u32") return "32-bit";
  if (type == "half") return "16-bit float";
  if (type == "float") return "32-bit float";
  if (type == "double") return "64-bit float";
  return type;
}

std::string describe(const StoredPixels& stored) {
  const io::StoredLayout& layout = stored.layout;
  const char* channels = layout.grey ? (layout.alpha ? "grey+alpha" : "grey")
                                     : (layout.alpha ? "RGBA" : "RGB");
  return std::to_string(stored.width) + "x" + std::to_string(stored.height) + " " +
         bit_depth_name(layout.type) + " " + channels + " " + io::format_name(stored.format);
}

// `body(i)` for every pixel i of `stored`, the pixels shared among the threads.
template <typename Body>
void for_each_pixel(const StoredPixels& stored, const Body& body) {
  io::for_each_index(stored.pixel_count(), body);
}

// Our rule's decoding of a stored value: integer data is sRGB-encoded, float
// data linear. Values that are codes (code / code_top) are decoded from a
// table of every code: the same floats as srgb_to_linear, without a power
// for each of a 12-megapixel photo's 36 M samples.
class ValueDecoder {
 public:
  explicit ValueDecoder(const io::StoredLayout& layout) : layout_(layout) {
    if (layout.integer && layout.code_top > 0)
      for (unsigned code = 0; code <= layout.code_top; ++code)
        table_.push_back(srgb_to_linear(static_cast<float>(code / double(layout.code_top))));
  }
  float operator()(float v) const {
    if (!table_.empty()) return table_[static_cast<std::size_t>(std::lround(v * static_cast<float>(layout_.code_top)))];
    return layout_.integer ? srgb_to_linear(v) : v;
  }

 private:
  const io::StoredLayout& layout_;
  std::vector<float> table_;
};

fur::Image linear_color(const StoredPixels& stored) {
  fur::Image color(stored.width, stored.height, 3);
  const int stride = stored.stride();
  const ValueDecoder decode(stored.layout);
  for_each_pixel(stored, [&](std::size_t i) {
    const float* pixel = &stored.values[i * stride];
    for (int c = 0; c < 3; ++c) color.pixels[i * 3 + c] = decode(stored.layout.grey ? pixel[0] : pixel[c]);
  });
  return color;
}

fur::Image alpha_channel(const StoredPixels& stored) {
  if (!stored.layout.alpha) return {};
  fur::Image alpha(stored.width, stored.height, 1);
  const int stride = stored.stride();
  for_each_pixel(stored, [&](std::size_t i) { alpha.pixels[i] = stored.values[i * stride + stride - 1]; });
  return alpha;
}

// Replaces NaN and -Inf by 0 and +Inf by the channel's largest finite value
// (a blown highlight stays the brightest thing), marking the pixels touched.
void replace_nonfinite(fur::Image& image, std::vector<bool>& touched) {
  for (int c = 0; c < image.channels; ++c) {
    std::optional<float> largest;
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
      const float v = image.pixels[i * image.channels + c];
      if (std::isfinite(v)) largest = largest ? std::max(*largest, v) : v;
    }
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
      float& v = image.pixels[i * image.channels + c];
      if (std::isfinite(v)) continue;
      v = (std::isinf(v) && v > 0) ? largest.value_or(0.0f) : 0.0f;
      touched[i] = true;
    }
  }
}

// Channel c (0-2) of pixel i as stored, clamped to [0,1]; grey repeated.
float stored_channel(const StoredPixels& stored, std::size_t i, int c) {
  return io::clamp01(stored.values[i * stored.stride() + (stored.layout.grey ? 0 : c)]);
}

}  // namespace

LoadedImage load_image(const fs::path& file) {
  const StoredPixels stored = io::read_stored(file);
  LoadedImage loaded;
  loaded.color = linear_color(stored);
  loaded.alpha = alpha_channel(stored);
  loaded.floating_point = !stored.layout.integer;
  loaded.description = describe(stored);
  if (stored.layout.integer) return loaded;  // integer samples are all finite
  std::vector<bool> touched(stored.pixel_count(), false);
  replace_nonfinite(loaded.color, touched);
  replace_nonfinite(loaded.alpha, touched);
  loaded.nonfinite_pixels =
      static_cast<std::size_t>(std::count(touched.begin(), touched.end(), true));
  return loaded;
}

fur::Image load_direction_map(const fs::path& file) {
  const StoredPixels stored = io::read_stored(file);
  fur::Image map(stored.width, stored.height, 3);
  for_each_pixel(stored, [&](std::size_t i) {
    for (int c = 0; c < 3; ++c) map.pixels[3 * i + c] = stored_channel(stored, i, c);
  });
  return map;
}

fur::Image load_map(const fs::path& file) {
  const StoredPixels stored = io::read_stored(file);
  fur::Image map(stored.width, stored.height, 1);
  for_each_pixel(stored, [&](std::size_t i) {
    const float r = stored_channel(stored, i, 0), g = stored_channel(stored, i, 1), b = stored_channel(stored, i, 2);
    // Grey stays exact (the weights' float sum is not exactly 1).
    map.pixels[i] = r == g && g == b ? r : fur::rec709_luminance(r, g, b);
  });
  return map;
}

fur::Image load_color_map(const fs::path& file) { return load_image(file).color; }

}  // namespace fur::cli
