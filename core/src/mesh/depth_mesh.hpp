#pragma once
// The depth map as a triangle mesh (thesis section 4.3.1): every four
// neighbouring pixel centres form a quad, split into two triangles. Strand
// roots are placed on it and the renderers ray-trace it, so it is plain data in
// a layout Embree can share without a copy (structure of arrays, padded).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "fur/image.hpp"

namespace fur {

struct DepthMesh {
  // Floats kept after the last vertex. Embree reads float3 vertices with 16-byte
  // loads, so a shared vertex buffer must stay readable past its last element.
  static constexpr std::size_t kPositionPadding = 4;

  // x, y, z of each vertex, then kPositionPadding zeros (or nothing at all when
  // the mesh has no vertex). Ready for RTC_FORMAT_FLOAT3 with a 12-byte stride.
  std::vector<float> positions;
  // Three vertex indices per triangle, wound so that the cross product of
  // (p1 - p0) and (p2 - p0) points toward +z. Ready for RTC_FORMAT_UINT3.
  std::vector<std::uint32_t> indices;
  // The pixel each vertex stands for, as y * width + x: the way back from the
  // mesh to per-pixel maps (mask, normals, density, length, colour).
  std::vector<std::uint32_t> vertex_pixels;
  // Size of the depth image the mesh was built from.
  int width = 0;
  int height = 0;

  std::size_t vertex_count() const {
    return positions.size() < kPositionPadding ? 0 : (positions.size() - kPositionPadding) / 3;
  }
  std::size_t triangle_count() const { return indices.size() / 3; }
  bool empty() const { return indices.empty(); }

  glm::vec3 vertex(std::size_t i) const {
    return {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
  }
  // Pixel coordinates (x, y) of vertex i.
  glm::ivec2 vertex_pixel(std::size_t i) const {
    const auto pixel = static_cast<int>(vertex_pixels[i]);
    return {pixel % width, pixel / width};
  }
  // Vertex k (0, 1 or 2) of triangle t.
  glm::vec3 triangle_vertex(std::size_t t, int k) const { return vertex(indices[3 * t + k]); }

  // (p1 - p0) x (p2 - p0): twice the area times the unit normal. Its z is always
  // +1 for a depth mesh, because every triangle covers half a unit pixel square
  // in the image plane; hence normals face the camera by construction.
  glm::vec3 triangle_cross(std::size_t t) const;
  glm::vec3 triangle_normal(std::size_t t) const;  // unit, z > 0
  float triangle_area(std::size_t t) const;        // in world units squared
  double total_area() const;

  // The point (1 - u - v) p0 + u p1 + v p2 of triangle t: the barycentric
  // convention of Embree's hits, also used to place strand roots (eq. 4.16).
  glm::vec3 triangle_point(std::size_t t, float u, float v) const;
};

// Vertices at pixel centres (x + 0.5, y + 0.5, depth(x, y)). The quad between
// four neighbouring pixel centres is kept when any of its four pixels has
// mask > min_mask; min_mask < 0 keeps every quad (the whole image plane). Each
// quad is split along its top-right to bottom-left diagonal. Only vertices of
// kept quads are emitted, in row-major pixel order, so a small mask gives a
// small mesh. `depth` and `mask` must be single-channel images of one size
// (fur::Error otherwise); an image narrower or shorter than 2 pixels has no quad.
DepthMesh build_depth_mesh(const Image& depth, const Image& mask, float min_mask = 0.0f);

// The height of build_depth_mesh(depth, mask, min_mask)'s surface at world
// (x, y), read straight from the images (the same quads and triangles), or
// -infinity where the mesh has no triangle: what an orthographic camera
// looking down -z sees of the surface, without building the mesh. Inline: the
// camera's rasteriser asks it for every sample of every pixel the fur reaches.
float depth_mesh_height(const Image& depth, const Image& mask, float x, float y, float min_mask = 0.0f);

// Area-weighted unit vertex normals (the sum of the adjacent triangles' cross
// products), one per vertex: smooth shading normals for the renderers.
std::vector<glm::vec3> depth_mesh_vertex_normals(const DepthMesh& mesh);

inline float depth_mesh_height(const Image& depth, const Image& mask, float x, float y, float min_mask) {
  // Quad (qx, qy) spans the pixel centres (qx + 0.5 .. qx + 1.5, qy + 0.5 .. qy + 1.5).
  const float fx = x - 0.5f, fy = y - 0.5f;
  if (!(fx >= 0.0f && fy >= 0.0f && fx <= depth.width - 1.0f && fy <= depth.height - 1.0f))
    return -std::numeric_limits<float>::infinity();
  const int qx = std::min(static_cast<int>(fx), depth.width - 2), qy = std::min(static_cast<int>(fy), depth.height - 2);
  if (qx < 0 || qy < 0) return -std::numeric_limits<float>::infinity();
  if (!(mask.at(qx, qy) > min_mask || mask.at(qx + 1, qy) > min_mask || mask.at(qx, qy + 1) > min_mask ||
        mask.at(qx + 1, qy + 1) > min_mask))
    return -std::numeric_limits<float>::infinity();
  const float u = fx - qx, v = fy - qy;
  const float top_left = depth.at(qx, qy), top_right = depth.at(qx + 1, qy);
  const float bottom_left = depth.at(qx, qy + 1), bottom_right = depth.at(qx + 1, qy + 1);
  // The diagonal from top right to bottom left is u + v = 1 (see emit_triangles).
  if (u + v <= 1.0f) return top_left + u * (top_right - top_left) + v * (bottom_left - top_left);
  return bottom_right + (1.0f - u) * (bottom_left - bottom_right) + (1.0f - v) * (top_right - bottom_right);
}

}  // namespace fur
