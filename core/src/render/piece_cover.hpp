#pragma once
// Which of a pixel's point samples a straight ribbon piece covers: the camera
// rasteriser's inner test, run for every pixel a piece reaches. Samples are
// tested eight at a time: in AVX2 where the CPU has it (chosen once, when the
// program first asks), otherwise as two halves of four in SSE2, or lane by
// lane. Every path does the same float operations in the same order, none of
// them fused, so the covered samples and the sum of their positions are bit
// for bit the same on every machine.

#include <cstdint>

#include <glm/vec2.hpp>

namespace fur {

// A straight ribbon piece from a to a + d as the sample tests see it.
struct PieceTest {
  glm::vec2 a, d;
  float inverse_length2;
  float radius, dr;  // at a, and its change to the far end
  float z, dz;       // height at a, and its change to the far end
};

// Samples are tested in groups of this many: a pixel's sample arrays are
// padded to a multiple of it with NaN, which no piece covers.
inline constexpr int kCoverLanes = 8;
inline int cover_padded(int samples) { return (samples + kCoverLanes - 1) / kCoverLanes * kCoverLanes; }

struct PieceCover {
  int count = 0;       // samples covered
  float t_sum = 0.0f;  // the sum of their positions t along the piece
};

// The `lanes` samples (x, y, surface height under it) a piece covers: their
// projection t onto it lies in [0, 1) (half open, so that consecutive pieces
// share no sample), their distance from its centre line is under its radius
// there, and they lie below its height there. Sets sample s's bit in
// words[s / 64].
PieceCover cover_samples(const PieceTest& piece, const float* x, const float* y, const float* floor, int lanes,
                         std::uint64_t* words);

// The paths cover_samples chooses from, for the tests that hold them equal.
enum class CoverPath { portable, sse2, avx2 };
bool cover_path_available(CoverPath path);
PieceCover cover_samples_on(CoverPath path, const PieceTest& piece, const float* x, const float* y,
                            const float* floor, int lanes, std::uint64_t* words);

}  // namespace fur
