#include "render/strand_shading.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "common/counting_sort.hpp"
#include "common/debug_check.hpp"
#include "common/random.hpp"
#include "common/sample.hpp"
#include "render/light_sampler.hpp"
#include "shade/hair_model.hpp"
#include "shade/unit_vector.hpp"

namespace fur {
namespace {

constexpr std::string_view kStage = "shading fur";
constexpr int kLightBatch = 16;  // lights a strand point hands the model at once
const glm::vec3 kToCamera(0.0f, 0.0f, 1.0f);

// A colour map may be an HDR photo: a reflectance is at most 1.
glm::vec3 root_color(const RenderScene& scene, const ShadeSettings& s, const glm::vec3& root) {
  if (!scene.color_map) return default_fur_color(s);
  const glm::vec3 c(sample_bilinear(*scene.color_map, root.x, root.y, 0),
                    sample_bilinear(*scene.color_map, root.x, root.y, 1),
                    sample_bilinear(*scene.color_map, root.x, root.y, 2));
  return glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
}

// What sets one strand apart from its neighbours (strand_variation = s, since
// uniform fur looks synthetic): its colour's brightness times 1 + s u and each
// channel times a further 1 + s u / 4, its roughness times 1 + s u (u uniform
// in [-1, 1], a new one each), and a random number for the model's own
// per-strand choices. From a stream of its own, so that nothing else changes
// with it.
struct StrandLook {
  glm::vec3 color;
  float roughness_scale;
  float random;
};

StrandLook strand_look(std::size_t strand, const glm::vec3& base, const Settings& settings) {
  Random random(strand, 5, settings.grow.seed);
  const float s = settings.shade.strand_variation;
  const auto spread = [&](float amount) { return 1.0f + amount * (2.0f * random.uniform() - 1.0f); };
  const float brightness = spread(s);
  const glm::vec3 tint(spread(0.25f * s), spread(0.25f * s), spread(0.25f * s));
  const float roughness = spread(s);
  return {glm::clamp(base * brightness * tint, glm::vec3(0.0f), glm::vec3(1.0f)), roughness, random.uniform()};
}

// Which points of a strand are shaded: every other one from the root, and
// the tip; the points between take the mean of their two neighbours. The
// light along a strand changes smoothly (its tangent turns slowly, its
// shadows deepen toward the root), so a strand of the default 16 segments
// shaded at 9 points looks the same as at 17, for half the lookups and
// evaluations. Short strands (under 4 segments) are shaded at every point.
constexpr int kFewestSegmentsToSkip = 4;

bool is_shaded(int j, int segments) { return segments < kFewestSegmentsToSkip || j % 2 == 0 || j == segments; }

int shaded_points(int segments) {
  int count = 0;
  for (int j = 0; j <= segments; ++j) count += is_shaded(j, segments);
  return count;
}

// Strands are shaded a batch at a time in three passes: every point of the
// batch chooses its lights, the shadow maps are read light by light, and then
// the points are shaded. Point by point, each lookup went to another of the
// lights' maps (up to 256 MiB together) and nearly always missed the cache.
// Light by light, a batch's lookups fall in the few cells of each map that
// its strands cover, which stay in cache while they are read. The strands of
// a batch are neighbours in a square of the image (grown strands run in rows,
// and a row's strands cover a long strip of every map, of cells read once).
constexpr std::size_t kBatchLookups = std::size_t(1) << 18;  // lookups a batch, about
constexpr float kBatchSquare = 64.0f;                        // px: a batch's strands are rooted in one such square
constexpr float kMaxSquares = 4096.0f;

// The strands in the order they are shaded: square by square of the image
// (row after row of squares), in their own order within a square.
std::vector<std::uint32_t> strands_by_square(const Strands& strands) {
  const std::size_t count = strands.strand_count();
  constexpr float kInfinity = std::numeric_limits<float>::infinity();
  glm::vec2 lo(kInfinity), hi(-kInfinity);
  for (std::size_t s = 0; s < count; ++s) {
    const glm::vec2 root(strands.root(s));
    if (std::isfinite(root.x) && std::isfinite(root.y)) lo = glm::min(lo, root), hi = glm::max(hi, root);
  }
  // Squares of kBatchSquare, wider where strands placed by hand spread so far
  // that the squares would outnumber kMaxSquares a side.
  const float extent = lo.x <= hi.x ? std::max(hi.x - lo.x, hi.y - lo.y) : 0.0f;
  const float side = std::max(kBatchSquare, extent / kMaxSquares);
  const auto square = [&](float at, float from) {
    // Non-finite roots (none are grown) go to the first square.
    return std::isfinite(at) ? static_cast<std::size_t>((at - from) / side) : std::size_t(0);
  };
  const std::size_t across = lo.x <= hi.x ? square(hi.x, lo.x) + 1 : 1;
  const std::size_t down = lo.y <= hi.y ? square(hi.y, lo.y) + 1 : 1;
  std::vector<std::uint32_t> squares(count), starts, order;
  for (std::size_t s = 0; s < count; ++s) {
    const glm::vec2 root(strands.root(s));
    squares[s] = static_cast<std::uint32_t>(square(root.y, lo.y) * across + square(root.x, lo.x));
  }
  counting_order(count, across * down, [&](std::size_t s) { return squares[s]; }, starts, order);
  return order;
}

// One batch's lights and their lookups, kept per thread from batch to batch.
struct BatchScratch {
  std::vector<glm::vec3> positions;     // per point of the batch, strand by strand
  std::vector<LightChoice> choices;     // per point its distinct lights (at most samples())
  std::vector<std::uint32_t> point_begin;  // where each point's choices start, then the end
  std::vector<std::uint32_t> choice_point;  // per choice: its point
  std::vector<float> lit;               // the transmittance of each choice
  std::vector<std::uint32_t> by_light;  // choices ordered by their light (and by position in choices)
  std::vector<std::uint32_t> light_begin;  // where each light's choices start in by_light, then the end
};

// Pass 1: the points' positions and their stratified light choices, with the
// point's random offset drawn in the order the strand's points come. The
// choices of a point come in the lights' order, so one light chosen several
// times (a strong one takes every stratum of its energy share) comes in a
// row: it is kept once with their weights summed, which shades the same and
// costs one lookup and one evaluation.
void choose_lights(const RenderScene& scene, const Settings& settings, const LightSampler& sampler,
                   std::span<const std::uint32_t> batch_strands, BatchScratch& batch) {
  const Strands& strands = scene.strands;
  const int samples = sampler.samples();
  batch.positions.clear(), batch.choices.clear(), batch.point_begin.clear(), batch.choice_point.clear();
  for (const std::size_t strand : batch_strands) {
    Random random(strand, 3, settings.grow.seed);
    for (int j = 0; j <= strands.segments; ++j) {
      if (!is_shaded(j, strands.segments)) continue;
      const auto point = static_cast<std::uint32_t>(batch.positions.size());
      batch.positions.emplace_back(strands.path_point(strand, j));
      batch.point_begin.push_back(static_cast<std::uint32_t>(batch.choices.size()));
      const float xi = random.uniform();
      for (int k = 0; k < samples; ++k) {
        const LightChoice choice = sampler.choose(k, xi);
        if (k > 0 && batch.choices.back().light == choice.light) {
          batch.choices.back().weight += choice.weight;
        } else {
          batch.choices.push_back(choice);
          batch.choice_point.push_back(point);
        }
      }
    }
  }
  batch.point_begin.push_back(static_cast<std::uint32_t>(batch.choices.size()));
}

// Pass 2: every choice's transmittance, the lookups grouped by light (a
// counting sort, so that they keep the order of the points within a light).
void look_up_shadows(const FurShadows& shadows, std::size_t lights, BatchScratch& batch) {
  const std::size_t count = batch.choices.size();
  counting_order(count, lights, [&](std::size_t e) { return batch.choices[e].light; }, batch.light_begin,
                 batch.by_light);
  batch.lit.resize(count);
  std::size_t e = 0;
  for (std::size_t l = 0; l < lights; ++l)
    for (const std::size_t end = batch.light_begin[l + 1]; e < end; ++e) {
      const std::uint32_t choice = batch.by_light[e];
      // 0 also behind the object's surface, where no light arrives at all.
      batch.lit[choice] = shadows.transmittance(l, batch.positions[batch.choice_point[choice]]);
      FUR_DCHECK(batch.lit[choice] >= 0.0f && batch.lit[choice] <= 1.0f);
    }
}

// Pass 3: one strand's shaded points, from their chosen lights and
// transmittances (`point` is the strand's first point in the batch), and
// the points between them.
void shade_strand(const RenderScene& scene, const Settings& settings, const HairModel& model,
                  const BatchScratch& batch, std::size_t point, std::size_t strand,
                  BulkVector<glm::vec3>& radiance) {
  const Strands& strands = scene.strands;
  const StrandLook look = strand_look(strand, root_color(scene, settings.shade, strands.root(strand)), settings);
  for (int j = 0; j <= strands.segments; ++j) {
    if (!is_shaded(j, strands.segments)) continue;
    const std::size_t i = strands.path_index(strand, j);
    const glm::vec3 along = glm::vec3(strands.points[i + 1]) - glm::vec3(strands.points[i - 1]);
    const float length = glm::length(along);
    const HairGeometry geometry{.tangent = length > 0.0f ? along / length : glm::vec3(0, 0, 1),
                                .to_eye = kToCamera,
                                .v = static_cast<float>(j) / strands.segments,
                                .roughness_scale = look.roughness_scale,
                                .strand_random = look.random};
    FUR_DCHECK(is_unit(geometry.tangent) && is_unit(geometry.to_eye));
    // The lights that reach the point, shaded a batch at a time (the model
    // does the point's own share of the work once a batch).
    std::array<LightArrival, kLightBatch> arrivals;
    std::array<glm::vec3, kLightBatch> weights, scales;
    glm::vec3 sum(0.0f);
    const std::uint32_t begin = batch.point_begin[point], end = batch.point_begin[point + 1];
    for (std::uint32_t first = begin; first < end; first += kLightBatch) {
      std::size_t count = 0;
      for (std::uint32_t k = first; k < std::min(end, first + kLightBatch); ++k) {
        const LightChoice& choice = batch.choices[k];
        const float lit = batch.lit[k];
        if (lit <= 0.0f) continue;
        const DirectionalLight& light = scene.lights.lights[choice.light];
        FUR_DCHECK(is_unit(light.direction));
        arrivals[count] = {light.direction, lit};
        weights[count++] = choice.weight * light.color;
      }
      model.shade_lights(geometry, look.color, std::span(arrivals.data(), count), std::span(scales.data(), count));
      for (std::size_t k = 0; k < count; ++k) sum += weights[k] * scales[k];
    }
    radiance[i] = sum;
    ++point;
  }
  for (int j = 1; j < strands.segments; ++j)
    if (!is_shaded(j, strands.segments)) {
      const std::size_t i = strands.path_index(strand, j);
      radiance[i] = 0.5f * (radiance[i - 1] + radiance[i + 1]);
    }
}

void shade_batch(const RenderScene& scene, const Settings& settings, const HairModel& model,
                 const LightSampler& sampler, const FurShadows& shadows, std::span<const std::uint32_t> batch_strands,
                 BatchScratch& batch, BulkVector<glm::vec3>& radiance) {
  choose_lights(scene, settings, sampler, batch_strands, batch);
  look_up_shadows(shadows, scene.lights.lights.size(), batch);
  const std::size_t points = shaded_points(scene.strands.segments);
  for (std::size_t s = 0; s < batch_strands.size(); ++s)
    shade_strand(scene, settings, model, batch, s * points, batch_strands[s], radiance);
}

}  // namespace

BulkVector<glm::vec3> shade_strand_points(const RenderScene& scene, const Settings& settings,
                                          const FurShadows& shadows, const Progress& progress) {
  const Strands& strands = scene.strands;
  BulkVector<glm::vec3> radiance(strands.points.size(), glm::vec3(0.0f));
  const std::unique_ptr<HairModel> model = make_hair_model(settings.shade, settings.grow.fur_opacity);
  const LightSampler sampler(scene.lights, settings.render.light_samples);
  const std::size_t count = strands.strand_count(), chunk = 65536;
  const std::vector<std::uint32_t> order = strands_by_square(strands);
  const std::size_t lookups_a_strand = std::size_t(shaded_points(strands.segments)) * std::max(sampler.samples(), 1);
  const std::size_t batch = std::max<std::size_t>(1, kBatchLookups / lookups_a_strand);
  tbb::enumerable_thread_specific<BatchScratch> scratch;
  progress.report(kStage, 0.0);  // the stage starts now, not after its first chunk
  for (std::size_t begin = 0; begin < count; begin += chunk) {
    const std::size_t end = std::min(count, begin + chunk);
    tbb::parallel_for(std::size_t(0), (end - begin + batch - 1) / batch, [&](std::size_t b) {
      // Once cancelled, the rest of the chunk is skipped: report() throws after it.
      if (progress.cancelled()) return;
      const std::size_t first = begin + b * batch;
      const std::span<const std::uint32_t> strands_of_batch(order.data() + first, std::min(end, first + batch) - first);
      shade_batch(scene, settings, *model, sampler, shadows, strands_of_batch, scratch.local(), radiance);
    });
    progress.report(kStage, static_cast<double>(end) / count);
  }
  return radiance;
}

}  // namespace fur
