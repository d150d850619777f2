#pragma once
// The quick pass of the fur view at half the preview's size. Its camera's
// cost is the covered pixels': at half the size a quarter of them. On the
// 512 x 512 preview of bench_preview that brought the first frame after a
// change from 0.26-0.27 s to 0.14-0.20 s. The full pass follows at the
// preview's own size.

#include "fur/image.hpp"

namespace fur {

// Previews whose shorter side is below this render their quick pass at their
// own size: at half of it the fur would be a few pixels across.
inline constexpr int kMinHalfQuickSide = 256;
inline constexpr float kQuickScale = 0.5f;

// The size of the quick pass's inputs for a preview of width x height:
// half of it, rounded up, or the size itself below kMinHalfQuickSide.
int quick_side(int side, int shorter_side);

// `full` (the picture at the preview's size) changed as `small_after`
// differs from `small_before` (both at the quick pass's smaller size, of
// full's channels), where the fur covers `small_cover` (1 channel) of each
// pixel: the enlarged after, plus full's own detail (full less the enlarged
// before) where the fur leaves the picture visible. Enlarged bilinearly.
// Where no fur reaches (the small pictures agree and nothing is covered) the
// result is `full` exactly; under opaque fur it is the enlarged after, so
// that no edge of the photo shows through the fur.
Image with_enlarged_change(const Image& full, const Image& small_before, const Image& small_after,
                           const Image& small_cover);

}  // namespace fur
