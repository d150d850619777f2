#pragma once
// The strands as the camera sees them. Every strand segment is a piece of a
// uniform cubic B-spline (Strands); seen by an orthographic camera looking
// down -z it is a ribbon facing the camera, as wide as the strand, whose
// centre line is the curve's (x, y). The camera's rasteriser cuts each segment
// into short straight pieces and reads the look it interpolates along them.

#include <algorithm>
#include <cstddef>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "fur/bulk_memory.hpp"
#include "fur/strands.hpp"

namespace fur {

// A point on a segment's centre line with what is interpolated there.
struct RibbonPoint {
  glm::vec2 xy;
  float z;       // height toward the camera
  float radius;  // half the ribbon's width, widened to min_strand_width / 2
  glm::vec3 color;  // shaded radiance, premultiplied by alpha
  float alpha;      // opacity, scaled down by the widening
};

struct ScreenBounds {
  float x0, y0, x1, y1;  // inclusive, world units (pixels)
};

class StrandRibbons {
 public:
  // Longest piece a segment is cut into, in pixels (fur bends little within
  // a segment), and most pieces a segment.
  static constexpr float kPieceLength = 4.0f;
  static constexpr int kMaxPieces = 16;

  // `radiance`: the shaded colour of every strand point (Strands' layout).
  // Strands thinner than `min_strand_width` are drawn that wide with their
  // opacity scaled down alike, so that fine fur neither aliases nor vanishes.
  StrandRibbons(const Strands& strands, const BulkVector<glm::vec3>& radiance, float min_strand_width);

  std::size_t segment_count() const { return strands_.strand_count() * strands_.segments; }

  // Bounds of segment i on the screen: a B-spline segment lies in the hull of
  // its four control points, widened by their greatest radius.
  ScreenBounds bounds(std::size_t segment) const;

  // False for a segment that cannot show: fully transparent or zero-width.
  bool visible(std::size_t segment) const;

  // Cuts segment i into pieces about kPieceLength long on the screen (at
  // most kMaxPieces); writes their count + 1 end points in order and returns the count.
  int cut(std::size_t segment, RibbonPoint* points) const;

 private:
  std::size_t first_control(std::size_t segment) const {
    return strands_.first_point(segment / strands_.segments) + segment % strands_.segments;
  }
  float widened(float radius) const { return std::max(radius, min_radius_); }

  const Strands& strands_;
  const BulkVector<glm::vec3>& radiance_;
  float min_radius_;
};

}  // namespace fur
