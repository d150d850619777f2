#include "render/piece_cover.hpp"

#include "common/debug_check.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define FUR_HAVE_AVX2_PATH 1
#endif

namespace fur {
namespace {

// Each path keeps one running sum per lane of a group of eight (lane l sums
// the samples l, l + 8, l + 16, ...) and adds the eight in this order.
float total(const float* t) { return ((t[0] + t[1]) + (t[2] + t[3])) + ((t[4] + t[5]) + (t[6] + t[7])); }

int bit_count(unsigned bits) {
  // Without POPCNT in the baseline instruction set std::popcount is a library call.
  constexpr std::uint8_t kCount[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
  return kCount[bits & 0xFu] + kCount[bits >> 4];
}

void set_group(std::uint64_t* words, int first, unsigned covered) {
  words[first >> 6] |= static_cast<std::uint64_t>(covered) << (first & 63);
}

PieceCover cover_portable(const PieceTest& p, const float* x, const float* y, const float* floor, int lanes,
                          std::uint64_t* words) {
  float t_sums[kCoverLanes] = {};
  PieceCover cover;
  for (int first = 0; first < lanes; first += kCoverLanes) {
    unsigned covered = 0;
    for (int lane = 0; lane < kCoverLanes; ++lane) {
      const int s = first + lane;
      const float qx = x[s] - p.a.x, qy = y[s] - p.a.y;
      const float t = (qx * p.d.x + qy * p.d.y) * p.inverse_length2;
      const float cross = qx * p.d.y - qy * p.d.x, radius = p.radius + t * p.dr;
      const bool in = t >= 0.0f && t < 1.0f && cross * cross * p.inverse_length2 < radius * radius &&
                      p.z + t * p.dz > floor[s];
      t_sums[lane] += in ? t : 0.0f;
      covered |= static_cast<unsigned>(in) << lane;
    }
    set_group(words, first, covered);
    cover.count += bit_count(covered);
  }
  cover.t_sum = total(t_sums);
  return cover;
}

#if defined(__SSE2__)
// Four samples: the lanes covered as bits, and their t added to `t_sums`.
unsigned cover_four(const PieceTest& p, const float* x, const float* y, const float* floor, __m128& t_sums) {
  const __m128 qx = _mm_sub_ps(_mm_loadu_ps(x), _mm_set1_ps(p.a.x));
  const __m128 qy = _mm_sub_ps(_mm_loadu_ps(y), _mm_set1_ps(p.a.y));
  const __m128 dx = _mm_set1_ps(p.d.x), dy = _mm_set1_ps(p.d.y), il2 = _mm_set1_ps(p.inverse_length2);
  const __m128 t = _mm_mul_ps(_mm_add_ps(_mm_mul_ps(qx, dx), _mm_mul_ps(qy, dy)), il2);
  const __m128 cross = _mm_sub_ps(_mm_mul_ps(qx, dy), _mm_mul_ps(qy, dx));
  const __m128 radius = _mm_add_ps(_mm_set1_ps(p.radius), _mm_mul_ps(t, _mm_set1_ps(p.dr)));
  __m128 in = _mm_and_ps(_mm_cmpge_ps(t, _mm_setzero_ps()), _mm_cmplt_ps(t, _mm_set1_ps(1.0f)));
  in = _mm_and_ps(in, _mm_cmplt_ps(_mm_mul_ps(_mm_mul_ps(cross, cross), il2), _mm_mul_ps(radius, radius)));
  const __m128 height = _mm_add_ps(_mm_set1_ps(p.z), _mm_mul_ps(t, _mm_set1_ps(p.dz)));
  in = _mm_and_ps(in, _mm_cmpgt_ps(height, _mm_loadu_ps(floor)));
  t_sums = _mm_add_ps(t_sums, _mm_and_ps(in, t));
  return static_cast<unsigned>(_mm_movemask_ps(in));
}

PieceCover cover_sse2(const PieceTest& p, const float* x, const float* y, const float* floor, int lanes,
                      std::uint64_t* words) {
  __m128 low = _mm_setzero_ps(), high = _mm_setzero_ps();
  PieceCover cover;
  for (int first = 0; first < lanes; first += kCoverLanes) {
    const unsigned covered = cover_four(p, x + first, y + first, floor + first, low) |
                             cover_four(p, x + first + 4, y + first + 4, floor + first + 4, high) << 4;
    set_group(words, first, covered);
    cover.count += bit_count(covered);
  }
  float t_sums[kCoverLanes];
  _mm_storeu_ps(t_sums, low), _mm_storeu_ps(t_sums + 4, high);
  cover.t_sum = total(t_sums);
  return cover;
}
#endif

#if defined(FUR_HAVE_AVX2_PATH)
// The SSE2 path's arithmetic on eight lanes. No FMA in the target, so that
// no multiply and add are fused into one rounding.
__attribute__((target("avx2,popcnt"))) PieceCover cover_avx2(const PieceTest& p, const float* x, const float* y,
                                                              const float* floor, int lanes, std::uint64_t* words) {
  const __m256 ax = _mm256_set1_ps(p.a.x), ay = _mm256_set1_ps(p.a.y);
  const __m256 dx = _mm256_set1_ps(p.d.x), dy = _mm256_set1_ps(p.d.y), il2 = _mm256_set1_ps(p.inverse_length2);
  const __m256 r0 = _mm256_set1_ps(p.radius), dr = _mm256_set1_ps(p.dr);
  const __m256 z0 = _mm256_set1_ps(p.z), dz = _mm256_set1_ps(p.dz);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  __m256 t_sums = _mm256_setzero_ps();
  PieceCover cover;
  for (int first = 0; first < lanes; first += kCoverLanes) {
    const __m256 qx = _mm256_sub_ps(_mm256_loadu_ps(x + first), ax);
    const __m256 qy = _mm256_sub_ps(_mm256_loadu_ps(y + first), ay);
    const __m256 t = _mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(qx, dx), _mm256_mul_ps(qy, dy)), il2);
    const __m256 cross = _mm256_sub_ps(_mm256_mul_ps(qx, dy), _mm256_mul_ps(qy, dx));
    const __m256 radius = _mm256_add_ps(r0, _mm256_mul_ps(t, dr));
    __m256 in = _mm256_and_ps(_mm256_cmp_ps(t, zero, _CMP_GE_OQ), _mm256_cmp_ps(t, one, _CMP_LT_OQ));
    in = _mm256_and_ps(in, _mm256_cmp_ps(_mm256_mul_ps(_mm256_mul_ps(cross, cross), il2),
                                         _mm256_mul_ps(radius, radius), _CMP_LT_OQ));
    const __m256 height = _mm256_add_ps(z0, _mm256_mul_ps(t, dz));
    in = _mm256_and_ps(in, _mm256_cmp_ps(height, _mm256_loadu_ps(floor + first), _CMP_GT_OQ));
    t_sums = _mm256_add_ps(t_sums, _mm256_and_ps(in, t));
    const unsigned covered = static_cast<unsigned>(_mm256_movemask_ps(in));
    set_group(words, first, covered);
    cover.count += __builtin_popcount(covered);
  }
  float sums[kCoverLanes];
  _mm256_storeu_ps(sums, t_sums);
  cover.t_sum = total(sums);
  return cover;
}
#endif

using CoverFunction = PieceCover (*)(const PieceTest&, const float*, const float*, const float*, int, std::uint64_t*);

CoverFunction path_function(CoverPath path) {
  switch (path) {
#if defined(FUR_HAVE_AVX2_PATH)
    case CoverPath::avx2: return cover_avx2;
#endif
#if defined(__SSE2__)
    case CoverPath::sse2: return cover_sse2;
#endif
    default: return cover_portable;
  }
}

CoverFunction fastest() {
  static const CoverFunction chosen = cover_path_available(CoverPath::avx2)   ? path_function(CoverPath::avx2)
                                      : cover_path_available(CoverPath::sse2) ? path_function(CoverPath::sse2)
                                                                              : cover_portable;
  return chosen;
}

}  // namespace

bool cover_path_available(CoverPath path) {
  switch (path) {
    case CoverPath::portable: return true;
    case CoverPath::sse2:
#if defined(__SSE2__)
      return true;
#else
      return false;
#endif
    case CoverPath::avx2:
#if defined(FUR_HAVE_AVX2_PATH)
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
#else
      return false;
#endif
  }
  return false;
}

PieceCover cover_samples(const PieceTest& piece, const float* x, const float* y, const float* floor, int lanes,
                         std::uint64_t* words) {
  FUR_DCHECK(lanes % kCoverLanes == 0);
  return fastest()(piece, x, y, floor, lanes, words);
}

PieceCover cover_samples_on(CoverPath path, const PieceTest& piece, const float* x, const float* y,
                            const float* floor, int lanes, std::uint64_t* words) {
  FUR_DCHECK(cover_path_available(path) && lanes % kCoverLanes == 0);
  return path_function(path)(piece, x, y, floor, lanes, words);
}

}  // namespace fur
