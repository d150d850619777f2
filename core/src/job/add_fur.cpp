// The whole job: the pipeline over stages computed afresh from the job's inputs.

#include "fur/add_fur.hpp"

#include <optional>

#include "job/fur_pipeline.hpp"
#include "job/job_memory.hpp"
#include "render/render_in_shadows.hpp"

namespace fur {

namespace {

// Each stage computed once, from the job's photo, mask, maps and probe.
// Before the strands grow, the whole render is checked to fit in memory.
class FreshStages final : public StageSource {
 public:
  explicit FreshStages(const FurJob& job) : job_(job) {}

  const DepthField& depth(const Settings& settings, const Progress& progress) override {
    if (!field_) field_ = recover_depth(job_.photo, job_.mask, settings.depth, progress);
    return *field_;
  }

  LightSet lights(const Settings& settings) override {
    LightSet lights = build_lights(job_.photo, settings.light, job_.light_probe);
    light_count_ = lights.lights.size();
    return lights;
  }

  const Strands& strands(const Settings& settings, const Progress& progress) override {
    const DepthField& field = depth(settings, progress);
    if (!strands_) {
      check_render_fits(job_, field, light_count_);
      strands_ = grow_fur(field, job_.maps, settings.grow, progress);
    }
    return *strands_;
  }

  const FurShadows& shadows(const RenderScene& scene, const Settings& settings, const Progress& progress) override {
    shadows_.emplace(scene_shadows(scene, settings, progress));
    return *shadows_;
  }

  // The results, for the job's FurResult once the pipeline is done with them.
  DepthField take_field() { return std::move(*field_); }
  Strands take_strands() { return std::move(*strands_); }

 private:
  const FurJob& job_;
  std::optional<DepthField> field_;
  std::optional<Strands> strands_;
  std::optional<FurShadows> shadows_;
  // Of the lights last built: what the render will shade by (run_fur_stages
  // builds the lights before it grows the strands).
  std::size_t light_count_ = 0;
};

}  // namespace

FurResult add_fur(const FurJob& job, const Progress& progress) {
  FreshStages stages(job);
  FurRun run = run_fur_stages(stages, job.photo, job.color_map, job.settings, progress);
  FurResult result;
  result.lights = std::move(run.lights);
  result.photo_colors = std::move(run.colors.from_photo);
  result.bright_spots = std::move(run.colors.bright_spots);
  result.layer = std::move(run.layer);
  result.intensity = run.intensity;
  result.field = stages.take_field();
  result.strands = stages.take_strands();
  return result;
}

Image composite_result(const FurJob& job, const FurResult& result, const Image& background) {
  const RenderScene scene{result.field, result.strands, result.lights};
  return fur_over(scene, result.bright_spots, result.layer, background, job.settings);
}

}  // namespace fur
