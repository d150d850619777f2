// Area-averaging downsampling of the preview's inputs.

#include "preview/downsample.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "common/parallel.hpp"
#include "fur/error.hpp"
#include "fur/preview_session.hpp"

namespace fur {
namespace {

// The input pixels one output pixel covers along one axis, with the length of
// each inside it. In units of 1/out of an input pixel the lengths are whole
// numbers (output pixel o spans [o * in, (o + 1) * in), input pixel i spans
// [i * out, (i + 1) * out)), so the weights are exact and sum to `in`.
struct Footprint {
  int first = 0;
  std::vector<std::int64_t> weights;
};

std::vector<Footprint> footprints(int in, int out) {
  std::vector<Footprint> result(out);
  for (int o = 0; o < out; ++o) {
    const std::int64_t begin = std::int64_t(o) * in, end = begin + in;
    Footprint& f = result[o];
    f.first = static_cast<int>(begin / out);
    for (std::int64_t i = f.first; i * out < end; ++i)
      f.weights.push_back(std::min(end, (i + 1) * out) - std::max(begin, i * out));
  }
  return result;
}

void check_size(const Image& image, int width, int height) {
  if (width < 1 || height < 1 || width > image.width || height > image.height)
    throw Error("downsample: " + std::to_string(width) + "x" + std::to_string(height) +
                " is not a size between 1x1 and the image's " + std::to_string(image.width) + "x" +
                std::to_string(image.height));
}

}  // namespace

Image box_downsample(const Image& image, int width, int height) {
  if (image.empty()) return {};
  check_size(image, width, height);
  const std::vector<Footprint> columns = footprints(image.width, width);
  const std::vector<Footprint> rows = footprints(image.height, height);
  const int channels = image.channels;
  // Every weight is in units of 1/width by 1/height of an input pixel, so an
  // output pixel's weights sum to the input's pixel count.
  const double total = double(image.width) * image.height;
  Image out(width, height, channels);
  for_each_row(height, [&](int y) {
    std::vector<double> sums(std::size_t(width) * channels);
    const Footprint& row = rows[y];
    for (std::size_t j = 0; j < row.weights.size(); ++j) {
      const int in_y = row.first + static_cast<int>(j);
      const double wy = double(row.weights[j]);
      for (int x = 0; x < width; ++x) {
        const Footprint& column = columns[x];
        const float* in = &image.pixels[image.index(column.first, in_y)];
        double* sum = &sums[std::size_t(x) * channels];
        for (std::size_t i = 0; i < column.weights.size(); ++i, in += channels) {
          const double w = wy * double(column.weights[i]);
          for (int c = 0; c < channels; ++c) sum[c] += w * in[c];
        }
      }
    }
    float* dst = &out.pixels[out.index(0, y)];
    for (std::size_t i = 0; i < sums.size(); ++i) dst[i] = static_cast<float>(sums[i] / total);
  });
  return out;
}

PreviewInputs downsample_inputs(const PreviewInputs& inputs, int width, int height) {
  const Image* images[] = {&inputs.alpha, &inputs.mask, &inputs.maps.density, &inputs.maps.length,
                           &inputs.maps.direction, &inputs.color};
  for (const Image* image : images)
    if (!image->empty() && !image->same_size(inputs.photo))
      throw Error("preview: the photo, its alpha, the mask, the maps and the colour must be of one size");
  check_size(inputs.photo, width, height);
  PreviewInputs out;
  out.photo = box_downsample(inputs.photo, width, height);
  out.alpha = box_downsample(inputs.alpha, width, height);
  out.mask = box_downsample(inputs.mask, width, height);
  out.maps.density = box_downsample(inputs.maps.density, width, height);
  out.maps.length = box_downsample(inputs.maps.length, width, height);
  out.maps.direction = box_downsample(inputs.maps.direction, width, height);
  out.color = box_downsample(inputs.color, width, height);
  return out;
}

}  // namespace fur
