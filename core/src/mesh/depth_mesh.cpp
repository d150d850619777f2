#include "mesh/depth_mesh.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

#include "fur/error.hpp"

namespace fur {

glm::vec3 DepthMesh::triangle_cross(std::size_t t) const {
  const glm::vec3 p0 = triangle_vertex(t, 0);
  return glm::cross(triangle_vertex(t, 1) - p0, triangle_vertex(t, 2) - p0);
}

glm::vec3 DepthMesh::triangle_normal(std::size_t t) const {
  return glm::normalize(triangle_cross(t));
}

float DepthMesh::triangle_area(std::size_t t) const {
  return 0.5f * glm::length(triangle_cross(t));
}

double DepthMesh::total_area() const {
  // Summed in double: a large mesh has millions of triangles of area ~0.5.
  double area = 0.0;
  for (std::size_t t = 0; t < triangle_count(); ++t) area += triangle_area(t);
  return area;
}

glm::vec3 DepthMesh::triangle_point(std::size_t t, float u, float v) const {
  return (1.0f - u - v) * triangle_vertex(t, 0) + u * triangle_vertex(t, 1) +
         v * triangle_vertex(t, 2);
}

namespace {

constexpr std::uint32_t kUnusedVertex = std::numeric_limits<std::uint32_t>::max();

void check_inputs(const Image& depth, const Image& mask) {
  if (depth.channels != 1 || mask.channels != 1)
    throw Error("depth mesh: the depth and the mask must have one channel each");
  if (!depth.same_size(mask))
    throw Error("depth mesh: the depth (" + std::to_string(depth.width) + "x" +
                std::to_string(depth.height) + ") and the mask (" + std::to_string(mask.width) +
                "x" + std::to_string(mask.height) + ") differ in size");
}

// One flag per quad, quad (x, y) having pixels (x, y) .. (x + 1, y + 1) as corners.
std::vector<char> select_quads(const Image& mask, float min_mask, std::size_t& kept) {
  const int quads_x = mask.width - 1;
  const int quads_y = mask.height - 1;
  std::vector<char> keep(static_cast<std::size_t>(quads_x) * quads_y, 0);
  kept = 0;
  for (int y = 0; y < quads_y; ++y) {
    for (int x = 0; x < quads_x; ++x) {
      const bool touches_mask = mask.at(x, y) > min_mask || mask.at(x + 1, y) > min_mask ||
                                mask.at(x, y + 1) > min_mask || mask.at(x + 1, y + 1) > min_mask;
      keep[static_cast<std::size_t>(y) * quads_x + x] = touches_mask;
      kept += touches_mask;
    }
  }
  return keep;
}

// Per pixel, its vertex index in the mesh, or kUnusedVertex when no kept quad
// uses it. Numbering in row-major pixel order keeps the mesh deterministic and
// its vertices in scan-line order (good locality for the BVH build).
std::vector<std::uint32_t> number_used_vertices(const std::vector<char>& keep, int width,
                                                int height, std::uint32_t& count) {
  std::vector<std::uint32_t> vertex_of_pixel(static_cast<std::size_t>(width) * height,
                                             kUnusedVertex);
  const int quads_x = width - 1;
  const int quads_y = height - 1;
  auto quad_kept = [&](int qx, int qy) {
    return qx >= 0 && qy >= 0 && qx < quads_x && qy < quads_y &&
           keep[static_cast<std::size_t>(qy) * quads_x + qx];
  };
  count = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // A pixel is a corner of the up to four quads to its upper left .. lower right.
      if (quad_kept(x - 1, y - 1) || quad_kept(x, y - 1) || quad_kept(x - 1, y) || quad_kept(x, y))
        vertex_of_pixel[static_cast<std::size_t>(y) * width + x] = count++;
    }
  }
  return vertex_of_pixel;
}

void emit_vertices(const Image& depth, const std::vector<std::uint32_t>& vertex_of_pixel,
                   std::uint32_t count, DepthMesh& mesh) {
  mesh.positions.reserve(3 * static_cast<std::size_t>(count) + DepthMesh::kPositionPadding);
  mesh.vertex_pixels.reserve(count);
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y) * depth.width + x;
      if (vertex_of_pixel[pixel] == kUnusedVertex) continue;
      mesh.positions.insert(mesh.positions.end(), {x + 0.5f, y + 0.5f, depth.at(x, y)});
      mesh.vertex_pixels.push_back(static_cast<std::uint32_t>(pixel));
    }
  }
  if (count > 0) mesh.positions.resize(mesh.positions.size() + DepthMesh::kPositionPadding, 0.0f);
}

// Two triangles per kept quad, split along the top-right to bottom-left
// diagonal: (top-left, top-right, bottom-left) and (top-right, bottom-right,
// bottom-left). With y pointing down, that winding makes both cross products
// point toward +z whatever the depths.
void emit_triangles(const std::vector<char>& keep, const std::vector<std::uint32_t>& vertex_of_pixel,
                    int width, int height, std::size_t kept, DepthMesh& mesh) {
  mesh.indices.reserve(6 * kept);
  const int quads_x = width - 1;
  for (int y = 0; y + 1 < height; ++y) {
    for (int x = 0; x < quads_x; ++x) {
      if (!keep[static_cast<std::size_t>(y) * quads_x + x]) continue;
      const std::size_t top = static_cast<std::size_t>(y) * width + x;
      const std::size_t bottom = top + width;
      const std::uint32_t top_left = vertex_of_pixel[top];
      const std::uint32_t top_right = vertex_of_pixel[top + 1];
      const std::uint32_t bottom_left = vertex_of_pixel[bottom];
      const std::uint32_t bottom_right = vertex_of_pixel[bottom + 1];
      mesh.indices.insert(mesh.indices.end(), {top_left, top_right, bottom_left, top_right,
                                               bottom_right, bottom_left});
    }
  }
}

}  // namespace

DepthMesh build_depth_mesh(const Image& depth, const Image& mask, float min_mask) {
  check_inputs(depth, mask);
  DepthMesh mesh;
  mesh.width = depth.width;
  mesh.height = depth.height;
  if (depth.width < 2 || depth.height < 2) return mesh;

  std::size_t kept = 0;
  const std::vector<char> keep = select_quads(mask, min_mask, kept);
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> vertex_of_pixel =
      number_used_vertices(keep, depth.width, depth.height, count);
  emit_vertices(depth, vertex_of_pixel, count, mesh);
  emit_triangles(keep, vertex_of_pixel, depth.width, depth.height, kept, mesh);
  return mesh;
}

std::vector<glm::vec3> depth_mesh_vertex_normals(const DepthMesh& mesh) {
  // The unnormalised cross product weights each triangle by its area.
  std::vector<glm::vec3> normals(mesh.vertex_count(), glm::vec3(0.0f));
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::vec3 weighted = mesh.triangle_cross(t);
    for (int k = 0; k < 3; ++k) normals[mesh.indices[3 * t + k]] += weighted;
  }
  // Every sum has z > 0 (each term has z = 1), so normalising is always safe.
  for (glm::vec3& n : normals) n = glm::normalize(n);
  return normals;
}

}  // namespace fur
