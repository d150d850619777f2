#pragma once
// The stages' results a preview session keeps from one frame to the next,
// each with the settings it was computed for, so that a change of one
// setting recomputes only the stages that read it.

#include <optional>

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

 private:
  template <typename Value>
  struct Entry {
    std::optional<Value> value;
    Settings made_for;  // the settings the value was computed from
  };
  struct PassEntries {
    Entry<LightSet> lights;
    Entry<Strands> strands;
  };

  PassEntries& entries(PreviewPass pass) { return pass == PreviewPass::quick ? quick_ : full_; }

  const PreviewInputs& inputs_;
  Entry<DepthField> depth_;
  PassEntries quick_, full_;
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

 private:
  StageCache& cache_;
  const PreviewPass pass_;
};

}  // namespace fur
