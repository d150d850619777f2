#include "render/strand_ribbons.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace fur {
namespace {

// The uniform cubic B-spline basis at t in [0, 1] (the curve Embree's
// B-spline curves and Strands' phantom end points are made for).
void bspline_basis(float t, float b[4]) {
  const float s = 1.0f - t, t2 = t * t, t3 = t2 * t;
  b[0] = s * s * s / 6.0f;
  b[1] = (3.0f * t3 - 6.0f * t2 + 4.0f) / 6.0f;
  b[2] = (-3.0f * t3 + 3.0f * t2 + 3.0f * t + 1.0f) / 6.0f;
  b[3] = t3 / 6.0f;
}

}  // namespace

StrandRibbons::StrandRibbons(const Strands& strands, const BulkVector<glm::vec3>& radiance, float min_strand_width)
    : strands_(strands), radiance_(radiance), min_radius_(0.5f * min_strand_width) {}

ScreenBounds StrandRibbons::bounds(std::size_t segment) const {
  const glm::vec4* p = &strands_.points[first_control(segment)];
  ScreenBounds b{p[0].x, p[0].y, p[0].x, p[0].y};
  float radius = p[0].w;
  for (int k = 1; k < 4; ++k) {
    b.x0 = std::min(b.x0, p[k].x), b.x1 = std::max(b.x1, p[k].x);
    b.y0 = std::min(b.y0, p[k].y), b.y1 = std::max(b.y1, p[k].y);
    radius = std::max(radius, p[k].w);
  }
  radius = widened(radius);
  b.x0 -= radius, b.y0 -= radius, b.x1 += radius, b.y1 += radius;
  return b;
}

bool StrandRibbons::visible(std::size_t segment) const {
  // The segment runs between path points first + 1 and first + 2.
  const std::size_t a = first_control(segment) + 1;
  return (strands_.opacity[a] > 0.0f || strands_.opacity[a + 1] > 0.0f) &&
         (strands_.points[a].w > 0.0f || strands_.points[a + 1].w > 0.0f);
}

int StrandRibbons::cut(std::size_t segment, RibbonPoint* points) const {
  const std::size_t first = first_control(segment), a = first + 1, b = first + 2;
  const glm::vec4* p = &strands_.points[first];
  // The segment follows the path from point 1 to point 2 (on the screen).
  const float length = glm::length(glm::vec2(p[2]) - glm::vec2(p[1]));
  const int pieces = std::clamp(static_cast<int>(std::ceil(length / kPieceLength)), 1, kMaxPieces);

  // The look is linear in the segment's parameter between its two path points,
  // as the shading left it; the opacity is scaled by how much widening thinned it.
  glm::vec4 control[4];
  for (int k = 0; k < 4; ++k) control[k] = glm::vec4(glm::vec3(p[k]), widened(p[k].w));
  const float alpha_a = strands_.opacity[a] * (p[1].w / control[1].w);
  const float alpha_b = strands_.opacity[b] * (p[2].w / control[2].w);
  for (int i = 0; i <= pieces; ++i) {
    const float t = static_cast<float>(i) / pieces;
    float w[4];
    bspline_basis(t, w);
    glm::vec4 c(0.0f);
    for (int k = 0; k < 4; ++k) c += w[k] * control[k];
    const float alpha = alpha_a + t * (alpha_b - alpha_a);
    points[i] = {glm::vec2(c), c.z, c.w, alpha * glm::mix(radiance_[a], radiance_[b], t), alpha};
  }
  return pieces;
}

}  // namespace fur
