#pragma once
// What a dialog's live preview shows, read from a screenshot of the dialog:
// where the preview stands is found by the photo itself (with the preview
// switched off the dialog shows the photo pixel for pixel), and what it
// shows with the preview on is then compared with the photo inside and
// outside the selection. No guess about the theme's colours is needed: a
// black preview, the bare photo and a picture drawn elsewhere all read as
// what they are.

#include <optional>
#include <ostream>

#include "exported_layer.hpp"
#include "fur_scenario.hpp"

namespace fur::test {

// The top left corner of `photo` (shown 1:1) in `screen`; nothing when no
// place of `screen` shows it. Screenshots may be stored grey or RGB.
struct ScreenPoint {
  int x = 0, y = 0;
};
std::optional<ScreenPoint> find_photo(const ExportedLayer& screen, const ExportedLayer& photo);

// The preview at `corner` of `screen`, against `photo` and its `selection`.
struct PreviewReading {
  // Of the pixels well inside the selection, the fraction that differ
  // clearly from the photo, and the spread of their luminance.
  double changed_inside = 0;
  double luminance_spread_inside = 0;
  // Of the pixels farther than `reach` from the selection, the fraction
  // that still show the photo.
  double photo_outside = 0;
  // Of all the preview's pixels, the fraction that are pure black.
  double black = 0;
};
std::ostream& operator<<(std::ostream& out, const PreviewReading& reading);
PreviewReading read_preview(const ExportedLayer& screen, ScreenPoint corner, const ExportedLayer& photo,
                            const Ellipse& selection, double reach);

}  // namespace fur::test
