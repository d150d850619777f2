// The camera rasteriser's quality and determinism on grown fur: how close the
// fur layer at the default samples comes to a reference of 256 point samples
// a pixel, and the same bytes on any thread count.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include "fur/grow.hpp"
#include "fur/render.hpp"

namespace fur {
namespace {

// A dome of fur in the middle of a wider frame: most tiles hold no strand,
// the rest hold fine strands (narrower than a pixel, so widened) over the
// dome and its silhouette.
struct Scene {
  DepthField field;
  Strands strands;
  LightSet lights;
};

Scene fur_dome() {
  const int width = 160, height = 96;
  Scene s{{Image(width, height, 1), Image(width, height, 3), Image(width, height, 1)}, {}, {}};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float u = (x + 0.5f - 80) / 30, v = (y + 0.5f - 48) / 30, r2 = u * u + v * v;
      if (r2 >= 1.0f) {
        s.field.normals.at(x, y, 2) = 1.0f;
        continue;
      }
      const float z = std::sqrt(1 - r2);
      s.field.depth.at(x, y) = 30 * z;
      s.field.mask.at(x, y) = 1.0f;
      s.field.normals.at(x, y, 0) = u, s.field.normals.at(x, y, 1) = v, s.field.normals.at(x, y, 2) = z;
    }
  GrowSettings grow;
  grow.hair_density = 40000;
  grow.hair_length = 0.12f;
  s.strands = grow_fur(s.field, {}, grow);
  s.lights = {{DirectionalLight{glm::normalize(glm::vec3(1, -0.5f, 0.6f)), glm::vec3(1.0f)}}};
  return s;
}

FurLayer render_at(const Scene& s, int samples) {
  Settings settings;
  settings.render.samples = samples;
  return render_fur({s.field, s.strands, s.lights}, settings);
}

// Peak signal-to-noise ratio (dB, peak 1) of a's premultiplied RGBA against
// b's, over the pixels where either has fur (the empty frame would only
// dilute the error).
double psnr(const FurLayer& a, const FurLayer& b) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.rgba.pixel_count(); ++i) {
    const float alpha_a = a.rgba.pixels[4 * i + 3], alpha_b = b.rgba.pixels[4 * i + 3];
    if (alpha_a == 0.0f && alpha_b == 0.0f) continue;
    ++count;
    for (int c = 0; c < 3; ++c) {
      const double d = alpha_a * a.rgba.pixels[4 * i + c] - alpha_b * b.rgba.pixels[4 * i + c];
      sum += d * d;
    }
    sum += (alpha_a - alpha_b) * static_cast<double>(alpha_a - alpha_b);
  }
  return 10.0 * std::log10(1.0 / (sum / (4.0 * count)));
}

// The rasteriser before it skipped empty tiles and untouched pixels (16
// Hammersley point samples a pixel, every pixel) measured 49.62 dB here
// against 256 point samples a pixel (commit e3f6f68); the renderer must come
// at least as close (8 samples a pixel give 44.97 dB). The reference is the
// same point sampler with 256 samples: it shares no approximation beyond
// point sampling itself.
constexpr double kPsnrBefore = 49.62;

TEST(RenderQuality, DefaultSamplesComeAsCloseToTheReferenceAsBefore) {
  const Scene s = fur_dome();
  ASSERT_GT(s.strands.strand_count(), 1000u);
  const FurLayer reference = render_at(s, 256);
  const FurLayer layer = render_at(s, Settings{}.render.samples);
  // The scene has fur to compare, and empty frame around it.
  double coverage = 0.0;
  for (float a : reference.coverage.pixels) coverage += a;
  EXPECT_GT(coverage, 0.1 * reference.coverage.pixel_count());
  EXPECT_LT(coverage, 0.6 * reference.coverage.pixel_count());
  const double quality = psnr(layer, reference);
  std::printf("PSNR at %d samples a pixel against 256: %.3f dB\n", Settings{}.render.samples, quality);
  EXPECT_GE(quality, kPsnrBefore);
}

TEST(RenderQuality, SameBytesWithOneAndTwoThreads) {
  const Scene s = fur_dome();
  auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const FurLayer layer = render_at(s, Settings{}.render.samples);
    return std::make_tuple(layer.rgba.pixels, layer.depth.pixels, layer.coverage.pixels);
  };
  EXPECT_EQ(run(1), run(2));
}

}  // namespace
}  // namespace fur
