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
#include <vector>

#include <glm/vec3.hpp>

#include "common/debug_check.hpp"
#include "common/key_sort.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

  // Samples are composited four at a time: a pixel's transmittances are
  // kept in groups of four lanes (SSE2 where the CPU has it, the same
  // arithmetic lane by lane elsewhere), the lanes past `samples` at 0.
  static constexpr int kLanes = 4;
  static int padded(int samples) { return (samples + kLanes - 1) / kLanes * kLanes; }

  // Composites `fragments` (in any order; equal heights in the order given)
  // over `samples` samples, nearest first.
  template <int kWords>
  PixelValue composite(std::span<const PixelFragment<kWords>> fragments, int samples) {
    const auto at = [&](std::size_t i) -> const PixelFragment<kWords>& { return fragments[i]; };
    return composite<kWords>(fragments.size(), at, samples);
  }

  // The same for the `count` fragments fragment(0) .. fragment(count - 1):
  // the rasteriser's, read where they lie in its tile rather than copied
  // into a pixel's own list.
  template <int kWords, typename Fragment>
  PixelValue composite(std::size_t count, Fragment&& fragment, int samples) {
    FUR_DCHECK(samples >= 1 && samples <= SampleMask<kWords>::kMaxSamples);
    // Nearest first; the index breaks ties, so the order is the same however
    // sorted. One integer key a fragment: sorting them took half of a pixel's time
    // when they were (height, index) pairs compared field by field.
    order_.resize(count);
    for (std::size_t i = 0; i < count; ++i)
      order_[i] = std::uint64_t(~ascending_bits(fragment(i).z)) << 32 | static_cast<std::uint32_t>(i);
    sort_keys(order_, sort_scratch_);
    const int lanes = padded(samples);
    transmitted_.assign(lanes, 0.0f);
    std::fill_n(transmitted_.begin(), samples, 1.0f);
    SampleMask<kWords> open = SampleMask<kWords>::first(samples);
    PixelValue v;
    bool shown = false;
    for (const std::uint64_t key : order_) {
      const PixelFragment<kWords>& f = fragment(static_cast<std::uint32_t>(key));
      const SampleMask<kWords> seen = f.covers & open;
      if (!seen.any()) continue;
      if (!shown) v.z = f.z, shown = true;
      // Light that reaches this fragment, summed over the samples it covers.
      const float through = pass_through(seen, lanes, f.alpha, open);
      v.color += through * f.color;
      if (!open.any()) break;
    }
    float transmitted = 0.0f;
    for (int s = 0; s < samples; ++s) transmitted += transmitted_[s];
    v.color /= static_cast<float>(samples);
    v.alpha = 1.0f - transmitted / samples;
    return v;
  }

 private:
  // The samples `seen` of a fragment of opacity `alpha`: returns the light
  // they pass it (the sum of their transmittances), then dims them by it and
  // closes in `open` those that became opaque. Four samples at a time, SSE2
  // where the CPU has it (the sum kept in a register), the same arithmetic
  // lane by lane elsewhere.
  template <int kWords>
  float pass_through(const SampleMask<kWords>& seen, int lanes, float alpha, SampleMask<kWords>& open) {
#if defined(__SSE2__)
    const __m128i lane_bits = _mm_setr_epi32(1, 2, 4, 8);
    const __m128 kept = _mm_set1_ps(1.0f - alpha);
    const __m128 one = _mm_set1_ps(1.0f), closed = _mm_set1_ps(1.0f - kOpaque);
    __m128 through = _mm_setzero_ps();
    for (int first = 0; first < lanes; first += kLanes) {
      // Every group, the empty ones too (they change nothing): skipping them
      // mispredicted.
      const unsigned group = static_cast<unsigned>(seen.words[first >> 6] >> (first & 63)) & 0xFu;
      const __m128 set = _mm_castsi128_ps(
          _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(static_cast<int>(group)), lane_bits), lane_bits));
      const __m128 before = _mm_loadu_ps(&transmitted_[first]);
      through = _mm_add_ps(through, _mm_and_ps(set, before));
      const __m128 after = _mm_mul_ps(before, _mm_or_ps(_mm_and_ps(set, kept), _mm_andnot_ps(set, one)));
      _mm_storeu_ps(&transmitted_[first], after);
      const unsigned opaque = static_cast<unsigned>(_mm_movemask_ps(_mm_cmple_ps(after, closed)));
      open.words[first >> 6] &= ~(static_cast<std::uint64_t>(opaque & group) << (first & 63));
    }
    float sums[kLanes];
    _mm_storeu_ps(sums, through);
#else
    float sums[kLanes] = {};
    for (int first = 0; first < lanes; first += kLanes) {
      const unsigned group = static_cast<unsigned>(seen.words[first >> 6] >> (first & 63)) & 0xFu;
      if (group == 0) continue;
      unsigned opaque = 0;
      for (int lane = 0; lane < kLanes; ++lane) {
        float& t = transmitted_[first + lane];
        const bool in = (group >> lane) & 1u;
        sums[lane] += in ? t : 0.0f;
        t *= in ? 1.0f - alpha : 1.0f;
        if (t <= 1.0f - kOpaque) opaque |= 1u << lane;
      }
      open.words[first >> 6] &= ~(static_cast<std::uint64_t>(opaque & group) << (first & 63));
    }
#endif
    return (sums[0] + sums[1]) + (sums[2] + sums[3]);
  }

  // The bits of a float as an unsigned integer that orders as the floats do
  // (-0 and +0 alike).
  static std::uint32_t ascending_bits(float z) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(z + 0.0f);
    return bits & 0x80000000u ? ~bits : bits | 0x80000000u;
  }

  std::vector<std::uint64_t> order_;  // per fragment: the inverted ascending bits of its height, then its index
  std::vector<std::uint64_t> sort_scratch_;
  std::vector<float> transmitted_;
};

}  // namespace fur
