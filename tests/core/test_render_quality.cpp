// The camera rasteriser on grown fur: how close the fur layer at the default
// samples comes to a reference of 256 point samples a pixel, the fringe at
// the silhouette, tapering strands, and the same bytes on any thread count.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include "fur/grow.hpp"
#include "hand_strands.hpp"
#include "fur/render.hpp"
#include "mesh/depth_mesh.hpp"
#include "render/fur_shadows.hpp"
#include "render/strand_ribbons.hpp"
#include "render/strand_shading.hpp"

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

// The dome and its reference, made once for all the tests here.
const Scene& dome() {
  static const Scene scene = fur_dome();
  return scene;
}
const FurLayer& dome_reference();

FurLayer render_at(const Scene& s, int samples) {
  Settings settings;
  settings.render.samples = samples;
  return render_fur({s.field, s.strands, s.lights}, settings);
}

// The reference: the shaded ribbons render_fur draws at the default
// settings, seen by 256 point samples a pixel (a 16 x 16 grid) each of which
// takes every piece that covers it with the depth, opacity and colour at its
// own point, sorted and composited front to back with nothing merged or cut
// off: only point sampling itself is approximated.
FurLayer point_sampled_reference(const Scene& s) {
  const Settings settings;
  const RenderScene scene{s.field, s.strands, s.lights};
  const FurShadows shadows(s.strands, s.field, s.lights.lights, settings.light.shadowmap_resolution,
                           settings.light.deep_shadows, {});
  const BulkVector<glm::vec3> radiance = shade_strand_points(scene, settings, shadows, {});
  const StrandRibbons ribbons(s.strands, radiance, settings.render.min_strand_width);
  const int width = s.field.depth.width, height = s.field.depth.height, grid = 16;
  FurLayer layer{Image(width, height, 4), Image(width, height, 1), Image(width, height, 1)};
  struct Hit {
    float z, alpha;
    glm::vec3 color;  // premultiplied
  };
  const int per_pixel = grid * grid;
  std::vector<std::vector<Hit>> hits(static_cast<std::size_t>(width) * per_pixel);  // a row of pixels' samples
  RibbonPoint points[StrandRibbons::kMaxPieces + 1];
  for (int y = 0; y < height; ++y) {
    for (auto& h : hits) h.clear();
    for (std::size_t segment = 0; segment < ribbons.segment_count(); ++segment) {
      if (!ribbons.visible(segment)) continue;
      const ScreenBounds bounds = ribbons.bounds(segment);
      if (bounds.y1 < y || bounds.y0 > y + 1) continue;
      const int pieces = ribbons.cut(segment, points);
      for (int i = 0; i < pieces; ++i) {
        const RibbonPoint &a = points[i], &b = points[i + 1];
        const glm::vec2 d = b.xy - a.xy;
        const float length2 = glm::dot(d, d);
        if (!(length2 > 1e-12f)) continue;
        const float reach = std::max(a.radius, b.radius);
        const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.xy.x, b.xy.x) - reach)));
        const int x1 = std::min(width - 1, static_cast<int>(std::floor(std::max(a.xy.x, b.xy.x) + reach)));
        for (int x = x0; x <= x1; ++x)
          for (int k = 0; k < per_pixel; ++k) {
            const glm::vec2 at(x + (k % grid + 0.5f) / grid, y + (k / grid + 0.5f) / grid), r = at - a.xy;
            const float t = glm::dot(r, d) / length2, across = (r.x * d.y - r.y * d.x) / std::sqrt(length2);
            if (!(t >= 0.0f && t < 1.0f) || std::abs(across) >= a.radius + t * (b.radius - a.radius)) continue;
            const float z = a.z + t * (b.z - a.z);
            // Roots sit on the surface: a hair's breadth of slack keeps them.
            if (z <= depth_mesh_height(s.field.depth, s.field.mask, at.x, at.y) - 1e-3f) continue;
            hits[static_cast<std::size_t>(x) * per_pixel + k].push_back(
                {z, a.alpha + t * (b.alpha - a.alpha), a.color + t * (b.color - a.color)});
          }
      }
    }
    for (int x = 0; x < width; ++x) {
      glm::vec3 color(0.0f);
      float alpha = 0.0f, depth = 0.0f;
      for (int k = 0; k < per_pixel; ++k) {
        std::vector<Hit>& h = hits[static_cast<std::size_t>(x) * per_pixel + k];
        std::stable_sort(h.begin(), h.end(), [](const Hit& p, const Hit& q) { return p.z > q.z; });
        float through = 1.0f;
        for (const Hit& hit : h) color += through * hit.color, through *= 1.0f - hit.alpha;
        alpha += 1.0f - through;
        if (!h.empty()) depth = std::max(depth, h.front().z);
      }
      const glm::vec3 straight = alpha > 0.0f ? color / alpha : glm::vec3(0.0f);
      for (int c = 0; c < 3; ++c) layer.rgba.at(x, y, c) = straight[c];
      layer.rgba.at(x, y, 3) = layer.coverage.at(x, y) = alpha / per_pixel;
      layer.depth.at(x, y) = depth;
    }
  }
  return layer;
}

const FurLayer& dome_reference() {
  static const FurLayer layer = point_sampled_reference(dome());
  return layer;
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

// Today's rasteriser (16 Hammersley point samples a pixel, a k-buffer of 8
// fragments per sample) measured 49.57 dB here against the reference (at
// commit 50c3242, which draws the same pixels as e3f6f68; 8 samples a pixel
// gave 44.97 dB against a 256-sample render of that rasteriser); the renderer
// must come at least as close.
constexpr double kPsnrBefore = 49.57;

TEST(RenderQuality, DefaultSamplesComeAsCloseToTheReferenceAsBefore) {
  const Scene& s = dome();
  ASSERT_GT(s.strands.strand_count(), 1000u);
  const FurLayer& reference = dome_reference();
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

// Samples are tested and composited four at a time; counts that fill the
// last four only in part (and more than one mask word's 64) come as close to
// the reference as their number allows, their unused lanes covering nothing:
// 6 samples score 43.3 dB, 100 score 60.3 dB.
TEST(RenderQuality, SampleCountsOutsideTheLanesComeCloseToTheReference) {
  const Scene& s = dome();
  const FurLayer& reference = dome_reference();
  const double six = psnr(render_at(s, 6), reference), hundred = psnr(render_at(s, 100), reference);
  std::printf("PSNR at 6 and 100 samples a pixel against 256: %.3f dB, %.3f dB\n", six, hundred);
  EXPECT_GT(six, 41.0);
  EXPECT_GT(hundred, 57.0);
}

TEST(RenderQuality, SameBytesWithOneAndTwoThreads) {
  const Scene& s = dome();
  auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const FurLayer layer = render_at(s, Settings{}.render.samples);
    return std::make_tuple(layer.rgba.pixels, layer.depth.pixels, layer.coverage.pixels);
  };
  EXPECT_EQ(run(1), run(2));
}

// At the dome's silhouette, strands hang beyond the object over the empty
// frame: a fringe of partly covered pixels outside the mask, as much of it as
// the point-sampled reference has.
TEST(RenderQuality, SilhouetteHasAFringeOfPartlyCoveredPixels) {
  const Scene& s = dome();
  const FurLayer layer = render_at(s, Settings{}.render.samples);
  const FurLayer& reference = dome_reference();
  double fringe = 0.0, reference_fringe = 0.0;
  int partial = 0;
  for (std::size_t i = 0; i < s.field.mask.pixel_count(); ++i) {
    if (s.field.mask.pixels[i] > 0.0f) continue;
    const float alpha = layer.coverage.pixels[i];
    fringe += alpha, reference_fringe += reference.coverage.pixels[i];
    partial += alpha > 0.02f && alpha < 0.9f;
  }
  EXPECT_GT(partial, 300);
  EXPECT_NEAR(fringe, reference_fringe, 0.03 * reference_fringe);
}

// A strand that narrows from 4 pixels at its root to under one at its tip
// covers less of each column toward the tip, about its width there.
TEST(RenderQuality, TipsAreThinnerThanRoots) {
  DepthField field{Image(64, 64, 1), Image(64, 64, 3), Image(64, 64, 1, 1.0f)};
  for (std::size_t i = 0; i < field.normals.pixel_count(); ++i) field.normals.pixels[3 * i + 2] = 1.0f;
  std::vector<glm::vec3> path;
  for (int j = 0; j <= 8; ++j) path.push_back({8.0f + 6.0f * j, 32.0f, 5.0f});
  Strands strands = strands_from({path}, 2.0f, 1.0f);
  for (int j = 0; j <= 8; ++j) strands.points[strands.path_index(0, j)].w = 2.0f - 1.6f * j / 8.0f;
  strands.set_phantoms(0);
  const LightSet lights{{DirectionalLight{glm::vec3(0, 0, 1), glm::vec3(1.0f)}}};
  const FurLayer layer = render_fur({field, strands, lights}, Settings{});
  const auto column = [&](int x) {
    float sum = 0.0f;
    for (int y = 0; y < 64; ++y) sum += layer.coverage.at(x, y);
    return sum;
  };
  // The width 2 r at the column's centre, r falling by 1.6 over the 48 pixels.
  const auto width_at = [](float x) { return 2.0f * (2.0f - 1.6f * (x - 8.0f) / 48.0f); };
  for (int x : {14, 24, 34}) EXPECT_NEAR(column(x), width_at(x + 0.5f), 0.08f * width_at(x + 0.5f)) << x;
  EXPECT_GT(column(14), column(34));
  EXPECT_GT(column(34), column(50));
}

// A tile far denser than the rasteriser keeps fragments of at once (2000
// strands across one 32-pixel tile, about 400,000 fragments) is drawn in
// bands of rows: every row is still drawn once, so the stack is opaque and
// of one colour everywhere.
TEST(RenderQuality, DenseTileIsDrawnWhole) {
  DepthField field{Image(32, 32, 1), Image(32, 32, 3), Image(32, 32, 1, 1.0f)};
  for (std::size_t i = 0; i < field.normals.pixel_count(); ++i) field.normals.pixels[3 * i + 2] = 1.0f;
  std::vector<std::vector<glm::vec3>> paths;
  for (int k = 0; k < 2000; ++k) {
    const float y = 2.0f + 28.0f * k / 2000, z = 1.0f + 0.01f * (k % 997);
    paths.push_back({{-2, y, z}, {8, y, z}, {18, y, z}, {28, y, z}, {38, y, z}});
  }
  const Strands strands = strands_from(paths, 1.5f, 0.5f);
  const LightSet lights{{DirectionalLight{glm::vec3(0, 0, 1), glm::vec3(1.0f)}}};
  Settings settings;
  settings.shade.strand_variation = 0.0f;  // every strand the same colour
  const FurLayer layer = render_fur({field, strands, lights}, settings);
  const float green = layer.rgba.at(16, 16, 1);
  EXPECT_GT(green, 0.0f);
  for (int y = 4; y < 28; ++y)
    for (int x = 2; x < 30; ++x) {
      ASSERT_GT(layer.rgba.at(x, y, 3), 0.99f) << x << ", " << y;
      ASSERT_NEAR(layer.rgba.at(x, y, 1), green, 0.02f * green) << x << ", " << y;
    }
}

}  // namespace
}  // namespace fur
