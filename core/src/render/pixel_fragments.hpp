#pragma once
// What the camera sees in one pixel: every ribbon piece that reaches it as
// one fragment with the mask of the pixel's point samples it covers, sorted
// nearest first and composited front to back per sample (an A-buffer, as in
// Carpenter 1984). Sorting and shading cost once per piece and pixel, not
// once per covered sample; per sample remain a bit of the mask and its
// transmittance. A sample stops taking fragments once it is opaque.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "common/debug_check.hpp"

namespace fur {

// The samples of a pixel a fragment covers: bit s of word s / 64.
template <int kWords>
struct SampleMask {
  std::uint64_t words[kWords] = {};

  static constexpr int kMaxSamples = 64 * kWords;

  void set(int s) { words[s >> 6] |= std::uint64_t(1) << (s & 63); }
  void clear(int s) { words[s >> 6] &= ~(std::uint64_t(1) << (s & 63)); }
  bool any() const {
    for (std::uint64_t w : words)
      if (w != 0) return true;
    return false;
  }
  SampleMask operator&(const SampleMask& o) const {
    SampleMask m;
    for (int k = 0; k < kWords; ++k) m.words[k] = words[k] & o.words[k];
    return m;
  }
  // The first `samples` samples.
  static SampleMask first(int samples) {
    SampleMask m;
    for (int s = 0; s < samples; ++s) m.set(s);
    return m;
  }
  template <typename Visit>
  void for_each(Visit&& visit) const {
    for (int k = 0; k < kWords; ++k)
      for (std::uint64_t w = words[k]; w != 0; w &= w - 1) visit(64 * k + std::countr_zero(w));
  }
};

template <int kWords>
struct PixelFragment {
  SampleMask<kWords> covers;
  float z;          // height toward the camera at the pixel: greater is nearer
  float alpha;
  glm::vec3 color;  // premultiplied by alpha
  std::uint16_t pixel;  // which pixel of its tile (the rasteriser's bookkeeping)
};

// A pixel's mean over its samples: premultiplied colour and alpha, and the
// height of the nearest fragment that shows (0 if none).
struct PixelValue {
  glm::vec3 color{0.0f};
  float alpha = 0.0f;
  float z = 0.0f;
};

class PixelCompositor {
 public:
  // A sample this opaque takes no fragment behind the one that made it so.
  static constexpr float kOpaque = 0.999f;

  // Composites `fragments` (in any order; equal heights in the order given)
  // over `samples` samples, nearest first.
  template <int kWords>
  PixelValue composite(std::span<const PixelFragment<kWords>> fragments, int samples) {
    FUR_DCHECK(samples >= 1 && samples <= SampleMask<kWords>::kMaxSamples);
    order_.clear();
    for (std::size_t i = 0; i < fragments.size(); ++i)
      order_.emplace_back(fragments[i].z, static_cast<std::uint32_t>(i));
    // Nearest first; the index breaks ties, so the order is the same however sorted.
    std::sort(order_.begin(), order_.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    transmitted_.assign(samples, 1.0f);
    SampleMask<kWords> open = SampleMask<kWords>::first(samples);
    PixelValue v;
    bool shown = false;
    for (const auto& [z, i] : order_) {
      const PixelFragment<kWords>& f = fragments[i];
      const SampleMask<kWords> seen = f.covers & open;
      if (!seen.any()) continue;
      if (!shown) v.z = z, shown = true;
      float through = 0.0f;  // light that reaches this fragment, summed over the samples it covers
      seen.for_each([&](int s) {
        through += transmitted_[s];
        transmitted_[s] *= 1.0f - f.alpha;
        if (transmitted_[s] <= 1.0f - kOpaque) open.clear(s);
      });
      v.color += through * f.color;
      if (!open.any()) break;
    }
    float transmitted = 0.0f;
    for (float t : transmitted_) transmitted += t;
    v.color /= static_cast<float>(samples);
    v.alpha = 1.0f - transmitted / samples;
    return v;
  }

 private:
  std::vector<std::pair<float, std::uint32_t>> order_;
  std::vector<float> transmitted_;
};

}  // namespace fur
