#pragma once
// The stages' results a preview session keeps from one frame to the next,
// each with the settings it was computed for, so that a change of one
// setting recomputes only the stages that read it.

#include <cstdint>
#include <optional>
#include <vector>

#include "fur/depth.hpp"
#include "fur/lights.hpp"
#include "fur/preview_session.hpp"
#include "fur/progress.hpp"
#include "fur/settings.hpp"
#include "fur/strands.hpp"
#include "job/fur_pipeline.hpp"

namespace fur {

// `settings` are always those a pass renders with (quick_render_settings for
// the quick pass), since they are what the stages read. The quick and the
// full pass keep their own lights and strands, so that going from one to the
// other and back recomputes nothing.
class StageCache {
 public:
  // `inputs` must outlive the cache.
  explicit StageCache(const PreviewInputs& inputs) : inputs_(inputs) {}

  // The depth recovered for settings.depth.
  const DepthField& depth(const Settings& settings, const Progress& progress);

  // The lights for settings.light at intensity 1 (the intensity scales them
  // afterwards, so changing it rebuilds nothing).
  const LightSet& unit_lights(const Settings& settings, PreviewPass pass);

  // The strands grown for settings.grow on the current depth.
  const Strands& strands(const Settings& settings, PreviewPass pass, const Progress& progress);

  // The shadow maps of `scene`, whose strands are this pass's strands():
  // kept while those strands, the lights and the maps' settings stay, so
  // that a change of the fur's look or of the camera's samples renders
  // without building them again.
  const FurShadows& shadows(const RenderScene& scene, const Settings& settings, PreviewPass pass,
                            const Progress& progress);

 private:
  template <typename Value>
  struct Entry {
    std::optional<Value> value;
    Settings made_for;  // the settings the value was computed from
  };
  // Shadow maps and what they were built from.
  struct ShadowEntry {
    std::optional<FurShadows> value;
    std::uint64_t strands_grown = 0;  // the strands' growth (PassEntries::strands_grown)
    std::vector<DirectionalLight> lights;
    int resolution = 0;
    bool deep = false;
  };
  struct PassEntries {
    Entry<LightSet> lights;
    Entry<Strands> strands;
    std::uint64_t strands_grown = 0;  // which growth of the cache the strands are: a new number each
    ShadowEntry shadows;
  };

  PassEntries& entries(PreviewPass pass) { return pass == PreviewPass::quick ? quick_ : full_; }

  const PreviewInputs& inputs_;
  Entry<DepthField> depth_;
  PassEntries quick_, full_;
  std::uint64_t growths_ = 0;
};

// The cache at one pass as the pipeline's source of stages.
class CachedStages final : public StageSource {
 public:
  CachedStages(StageCache& cache, PreviewPass pass) : cache_(cache), pass_(pass) {}

  const DepthField& depth(const Settings& settings, const Progress& progress) override {
    return cache_.depth(settings, progress);
  }
  // The kept lights scaled to light_intensity.
  LightSet lights(const Settings& settings) override;
  const Strands& strands(const Settings& settings, const Progress& progress) override {
    return cache_.strands(settings, pass_, progress);
  }
  const FurShadows& shadows(const RenderScene& scene, const Settings& settings, const Progress& progress) override {
    return cache_.shadows(scene, settings, pass_, progress);
  }

 private:
  StageCache& cache_;
  const PreviewPass pass_;
};

}  // namespace fur
