// save_png, through libpng (io/png_file.cpp).

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <system_error>

#include "file_checks.hpp"
#include "image_io.hpp"
#include "parallel_pixels.hpp"
#include "png_file.hpp"
#include "fur/atomic_file.hpp"
#include "unit_range.hpp"

namespace fur::cli {
namespace {

namespace fs = std::filesystem;

// The sample storing `v` (in [0,1]): sRGB-encoded or not, rounded to the
// nearest of the 2^bits - 1 steps.
template <typename Sample>
Sample quantised(float v, bool srgb) {
  constexpr float top = std::numeric_limits<Sample>::max();
  return static_cast<Sample>(std::lround((srgb ? linear_to_srgb(v) : v) * top));
}

// quantised<std::uint8_t>(v, true) without a power. The codes rise with v
// and step up at 255 linear values (found once, by bisecting the floats of
// [0,1], whose bits order as they do), no two of them closer than 1/4096
// (the closest are 1/255/12.92 apart, at the curve's linear foot). So in
// each of 4096 equal bins of [0,1] the code is the one at the bin's start,
// plus one past the step the bin may hold: the same codes as the power.
class Srgb8Quantiser {
 public:
  static constexpr int kBins = 4096;
  Srgb8Quantiser() {
    std::array<float, 256> steps;
    for (int code = 1; code <= 255; ++code) steps[code - 1] = first_with_code(code);
    steps[255] = 2.0f;  // past every bin
    int code = 0;
    for (int bin = 0; bin <= kBins; ++bin) {
      const float start = static_cast<float>(bin) / kBins;
      while (steps[code] <= start) ++code;
      bins_[bin] = {static_cast<std::uint8_t>(code), steps[code]};
    }
  }
  std::uint8_t operator()(float v) const {  // v in [0,1]
    const Bin& bin = bins_[static_cast<int>(v * kBins)];
    return static_cast<std::uint8_t>(bin.code + (v >= bin.next_step));
  }

 private:
  static float first_with_code(int code) {
    std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(1.0f);  // 1 has code 255
    while (lo < hi) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      if (quantised<std::uint8_t>(std::bit_cast<float>(mid), true) >= code) hi = mid;
      else lo = mid + 1;
    }
    return std::bit_cast<float>(lo);
  }
  struct Bin {
    std::uint8_t code;  // at the bin's start
    float next_step;    // where the code next steps up (past the bin when it does not within it)
  };
  std::array<Bin, kBins + 1> bins_;  // the last one holds v = 1 alone
};

// The integers a PNG stores: colour sRGB-encoded or raw, alpha linear, each
// clamped to [0,1] and rounded to the nearest of the 2^bits - 1 steps, by
// our own code on every machine (babl, which once converted them, picked
// among conversions of different rounding by timing them).
template <typename Sample>
BulkVector<Sample> png_samples(const fur::Image& image, Encoding encoding) {
  BulkVector<Sample> samples(image.pixels.size());
  static const Srgb8Quantiser srgb8;
  io::for_each_index(samples.size(), [&](std::size_t i) {
    const bool srgb = encoding == Encoding::srgb && !(image.channels == 4 && i % 4 == 3);  // alpha is linear
    const float v = io::clamp01(image.pixels[i]);
    if constexpr (sizeof(Sample) == 1) samples[i] = srgb ? srgb8(v) : quantised<Sample>(v, false);
    else samples[i] = quantised<Sample>(v, srgb);
  });
  return samples;
}

template <typename Sample>
void write_samples(const fs::path& temp, const fs::path& target, const BulkVector<Sample>& samples,
                   const fur::Image& image) {
  io::write_png(temp, target,
                {.samples = reinterpret_cast<const unsigned char*>(samples.data()), .width = image.width,
                 .height = image.height, .channels = image.channels, .bits = 8 * sizeof(Sample)});
  std::error_code error;
  if (fs::file_size(temp, error) == 0 || error) io::cannot_write(target, "libpng wrote nothing");
}

}  // namespace

void save_png(const fs::path& file, const fur::Image& image, Encoding encoding, int bits) {
  io::require_savable(image, file);
  if (bits != 8 && bits != 16)
    io::cannot_write(file, "PNG bit depth must be 8 or 16, not " + std::to_string(bits));
  AtomicFile temp(file);
  if (bits == 16) write_samples(temp.path(), file, png_samples<std::uint16_t>(image, encoding), image);
  else write_samples(temp.path(), file, png_samples<std::uint8_t>(image, encoding), image);
  temp.commit();
}

}  // namespace fur::cli
