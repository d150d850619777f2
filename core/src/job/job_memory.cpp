#include "job/job_memory.hpp"

#include <algorithm>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "common/memory.hpp"
#include "fur/error.hpp"
#include "render/fur_shadows.hpp"
#include "render/camera_raster.hpp"

namespace fur {
namespace {

// ---- Per strand point -------------------------------------------------------
// The point and its opacity (Strands), the radiance shaded there, at most a
// merged copy of both for the shadow maps (strand_merge.hpp: only made when it
// merges several strands into one, so it is at most as large), and the tile
// bins' 4-byte entries, a segment reaching two tiles on average.
constexpr std::uint64_t kStrandPointBytes = sizeof(glm::vec4) + sizeof(float);
constexpr std::uint64_t kRenderPointBytes =
    kStrandPointBytes + sizeof(glm::vec3) + kStrandPointBytes + 2 * sizeof(std::uint32_t);

// ---- Per pixel --------------------------------------------------------------
// Beyond the inputs (counted from their own sizes): the depth field (depth,
// normals, mask: 5 floats), the depth recovery's working planes (about 6
// floats), the fur layer (rgba, depth, coverage: 6), the background, the
// surface under the fur and the composite (4 each), and the saving of the
// result and the layer (the values a file stores, as floats and as the
// file's integers: about 8).
constexpr std::uint64_t kRenderPixelBytes = (5 + 6 + 6 + 3 * 4 + 8) * sizeof(float);

std::uint64_t image_bytes(const Image* image) { return image ? image->pixels.size() * sizeof(float) : 0; }

int worker_threads() {
  const int arena = tbb::this_task_arena::max_concurrency();
  const auto limit = static_cast<int>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  return std::max(1, std::min(arena, limit));
}

// Each thread keeps one tile's samples and at most a bounded number of its
// fragments (the rasteriser draws denser tiles in bands).
std::uint64_t sample_bytes(int samples, int threads) { return threads * raster_thread_bytes(samples); }

}  // namespace

JobMemory render_memory(const FurJob& job, std::uint64_t strands, std::size_t lights) {
  const Settings& s = job.settings;
  const std::uint64_t pixels = job.photo.pixel_count();
  const int threads = worker_threads();
  JobMemory m;
  m.held = image_bytes(&job.photo) + image_bytes(&job.mask) + image_bytes(&job.maps.density) +
           image_bytes(&job.maps.length) + image_bytes(&job.maps.direction) + image_bytes(job.color_map) +
           image_bytes(job.light_probe);
  m.pixels = pixels * kRenderPixelBytes + m.held;
  m.strands = strands * static_cast<std::uint64_t>(s.grow.hair_segments + 3) * kRenderPointBytes;
  m.shadows = strands > 0 ? FurShadows::memory_bound(s.light.shadowmap_resolution, lights, threads) : 0;
  m.samples = strands > 0 ? sample_bytes(s.render.samples, threads) : 0;
  return m;
}

void check_render_fits(const FurJob& job, const DepthField& field, std::size_t lights) {
  const GrowthEstimate growth = estimate_growth(field, job.maps, job.settings.grow);
  const JobMemory need = render_memory(job, growth.strands, lights);
  const std::string strands = std::to_string(growth.strands) + " strands";
  std::string what = "hair_density " + std::to_string(static_cast<long long>(job.settings.grow.hair_density)) +
                     " grows " + strands + "; rendering them";
  std::string advice = "lower hair_density, hair_segments or samples";
  // A big photo's planes can outweigh the fur: then fewer strands would not help.
  if (need.pixels > need.total() / 2) {
    what = "rendering " + strands + " on the " + std::to_string(job.photo.width) + "x" +
           std::to_string(job.photo.height) + " photo";
    advice = "scale the photo down (its images take most of it)";
  }
  check_memory(need, what, advice);
}

}  // namespace fur
