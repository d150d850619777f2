#include "preview_on_screen.hpp"

#include <algorithm>
#include <cmath>

#include "fur/luminance.hpp"

namespace fur::test {
namespace {

// A pixel's colour whether the file stored it grey (value, alpha) or RGBA.
float channel(const ExportedLayer& image, int x, int y, int c) {
  return image.value(x, y, image.channels >= 4 ? c : 0);
}

float largest_difference(const ExportedLayer& screen, int sx, int sy, const ExportedLayer& photo, int x, int y) {
  float largest = 0;
  for (int c = 0; c < 3; ++c)
    largest = std::max(largest, std::fabs(channel(screen, sx, sy, c) - channel(photo, x, y, c)));
  return largest;
}

// The photo as the dialog shows it: 8-bit, converted to linear light and
// back (a level off at most), through GIMP's colour transform for the display.
constexpr float kShownAsIs = 4.0f / 255;
// A difference no rounding or colour transform makes: about 20 levels.
constexpr float kClearlyChanged = 0.08f;

// Whether `photo` at (x0, y0) of `screen` matches on a coarse grid first,
// then on at least 98 % of its pixels.
bool shows_photo_at(const ExportedLayer& screen, const ExportedLayer& photo, int x0, int y0) {
  const int step = std::max(1, std::min(photo.width, photo.height) / 16);
  for (int y = step / 2; y < photo.height; y += step)
    for (int x = step / 2; x < photo.width; x += step)
      if (largest_difference(screen, x0 + x, y0 + y, photo, x, y) > kShownAsIs) return false;
  long matching = 0;
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x)
      matching += largest_difference(screen, x0 + x, y0 + y, photo, x, y) <= kShownAsIs;
  return matching >= 0.98 * photo.width * photo.height;
}

}  // namespace

std::optional<ScreenPoint> find_photo(const ExportedLayer& screen, const ExportedLayer& photo) {
  if (screen.values.empty() || photo.values.empty()) return std::nullopt;
  for (int y = 0; y + photo.height <= screen.height; ++y)
    for (int x = 0; x + photo.width <= screen.width; ++x)
      if (shows_photo_at(screen, photo, x, y)) return ScreenPoint{x, y};
  return std::nullopt;
}

std::ostream& operator<<(std::ostream& out, const PreviewReading& r) {
  return out << "changed inside " << r.changed_inside << ", luminance spread inside " << r.luminance_spread_inside
             << ", photo outside " << r.photo_outside << ", black " << r.black;
}

PreviewReading read_preview(const ExportedLayer& screen, ScreenPoint corner, const ExportedLayer& photo,
                            const Ellipse& selection, double reach) {
  long inside = 0, changed = 0, outside = 0, unchanged = 0, black = 0;
  double sum = 0, sum_of_squares = 0;
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const int sx = corner.x + x, sy = corner.y + y;
      if (sx < 0 || sy < 0 || sx >= screen.width || sy >= screen.height) continue;
      const float difference = largest_difference(screen, sx, sy, photo, x, y);
      black += channel(screen, sx, sy, 0) == 0 && channel(screen, sx, sy, 1) == 0 && channel(screen, sx, sy, 2) == 0;
      if (selection.contains(x, y, -4.0)) {
        ++inside;
        changed += difference > kClearlyChanged;
        const double luminance =
            rec709_luminance(channel(screen, sx, sy, 0), channel(screen, sx, sy, 1), channel(screen, sx, sy, 2));
        sum += luminance;
        sum_of_squares += luminance * luminance;
      } else if (!selection.contains(x, y, reach)) {
        ++outside;
        unchanged += difference <= kShownAsIs;
      }
    }
  PreviewReading reading;
  if (inside > 0) {
    reading.changed_inside = double(changed) / inside;
    const double mean = sum / inside;
    reading.luminance_spread_inside = std::sqrt(std::max(0.0, sum_of_squares / inside - mean * mean));
  }
  if (outside > 0) reading.photo_outside = double(unchanged) / outside;
  reading.black = double(black) / (double(photo.width) * photo.height);
  return reading;
}

}  // namespace fur::test
