#include "grow/strand_shape.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "common/random.hpp"
#include "common/sample.hpp"

namespace fur {
namespace {

constexpr float kTwoPi = 6.28318530718f;
// How far above the surface a pushed-out point sits, in pixels.
constexpr float kAboveSurface = 0.05f;

glm::vec3 random_in_ball(Random& random) {
  const float z = 2.0f * random.uniform() - 1.0f, phi = kTwoPi * random.uniform();
  const float r = std::cbrt(random.uniform()), s = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return r * glm::vec3(s * std::cos(phi), s * std::sin(phi), z);
}

glm::vec3 surface_normal(const DepthField& field, const glm::vec3& at) {
  glm::vec3 n(sample_bilinear(field.normals, at.x, at.y, 0), sample_bilinear(field.normals, at.x, at.y, 1),
              sample_bilinear(field.normals, at.x, at.y, 2));
  const float length = glm::length(n);
  return length > 1e-6f ? n / length : glm::vec3(0, 0, 1);
}

// The painted combing direction at the root: red and green about mid-grey,
// green up (hence -y), as in a normal map.
glm::vec3 combing(const ShapeContext& c, const glm::vec3& root) {
  if (c.maps.direction.empty()) return glm::vec3(0.0f);
  const float red = sample_bilinear(c.maps.direction, root.x, root.y, 0);
  const float green = sample_bilinear(c.maps.direction, root.x, root.y, 1);
  return c.settings.comb_strength * glm::vec3(2.0f * red - 1.0f, 1.0f - 2.0f * green, 0.0f);
}

// Eqs. 4.17-4.19 with unit mass and unit flight time: a = g, v0 = n + r,
// p0 = s. The force is constant, so the particle flies the parabola
// p(t) = s + v0 t + a t^2 / 2, taken at t = j / segments. Solved exactly
// rather than stepped (semi-implicit Euler steps bent the strand by a dt / 2
// more at the root), so that a strand's shape does not depend on how many
// segments it has: the preview's quick strands have half as many.
void fly_particle(const glm::vec3& root, const glm::vec3& velocity, const glm::vec3& acceleration,
                  int segments, std::vector<glm::vec3>& path) {
  for (int j = 0; j <= segments; ++j) {
    const float t = static_cast<float>(j) / segments;
    path[j] = root + velocity * t + acceleration * (0.5f * t * t);
  }
}

// Scales the path about its root so that its arc length is `length`.
void set_arc_length(std::vector<glm::vec3>& path, float length) {
  const float current = arc_length(path);
  const float scale = current > 1e-12f ? length / current : 0.0f;
  for (glm::vec3& p : path) p = path[0] + (p - path[0]) * scale;
}

// A helix about the strand's overall direction whose radius grows over the
// first third of the strand, so the root stays put.
void add_curl(const ShapeContext& c, Random& random, float length, std::vector<glm::vec3>& path) {
  const GrowSettings& s = c.settings;
  const int segments = static_cast<int>(path.size()) - 1;
  glm::vec3 axis = path[segments] - path[0];
  if (glm::length(axis) < 1e-6f) return;
  axis = glm::normalize(axis);
  const glm::vec3 helper = std::abs(axis.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 b1 = glm::normalize(glm::cross(axis, helper)), b2 = glm::cross(axis, b1);
  const float phase = kTwoPi * random.uniform(), radius = s.curl * length;
  for (int j = 1; j <= segments; ++j) {
    const float t = static_cast<float>(j) / segments, angle = kTwoPi * s.curl_turns * t + phase;
    const float ramp = std::min(1.0f, 3.0f * t);
    path[j] += radius * ramp * (std::cos(angle) * b1 + std::sin(angle) * b2);
  }
}

// The clump centre nearest to the root: one per cell of a jittered grid.
glm::vec2 clump_centre(const ShapeContext& c, const glm::vec3& root) {
  const float size = c.clump_size_pixels;
  const glm::ivec2 cell(static_cast<int>(std::floor(root.x / size)), static_cast<int>(std::floor(root.y / size)));
  glm::vec2 best(root.x, root.y);
  float best_distance = INFINITY;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const glm::ivec2 n = cell + glm::ivec2(dx, dy);
      Random jitter((static_cast<std::uint64_t>(n.y + (1 << 20)) << 32) | static_cast<std::uint32_t>(n.x + (1 << 20)),
                    2, c.settings.seed);
      const glm::vec2 centre = (glm::vec2(n) + 0.5f + 0.8f * (glm::vec2(jitter.uniform(), jitter.uniform()) - 0.5f)) * size;
      const float d = glm::distance(centre, glm::vec2(root.x, root.y));
      if (d < best_distance) best_distance = d, best = centre;
    }
  return best;
}

// Draws the strand toward its clump's centre, more toward the tip.
void clump(const ShapeContext& c, std::vector<glm::vec3>& path) {
  const glm::vec2 pull = clump_centre(c, path[0]) - glm::vec2(path[0].x, path[0].y);
  const int segments = static_cast<int>(path.size()) - 1;
  for (int j = 1; j <= segments; ++j) {
    const float t = static_cast<float>(j) / segments;
    path[j] += c.settings.clumping * t * t * glm::vec3(pull, 0.0f);
  }
}

// Strands do not pass through the surface (or, beyond the object, the image plane).
void keep_above_surface(const DepthField& field, std::vector<glm::vec3>& path) {
  for (std::size_t j = 1; j < path.size(); ++j) {
    const float surface = sample_bilinear(field.depth, path[j].x, path[j].y);
    path[j].z = std::max(path[j].z, surface + kAboveSurface);
  }
}

}  // namespace

float arc_length(const std::vector<glm::vec3>& path) {
  float length = 0.0f;
  for (std::size_t j = 1; j < path.size(); ++j) length += glm::distance(path[j], path[j - 1]);
  return length;
}

void shape_strand(const ShapeContext& c, std::uint64_t strand, const glm::vec3& root,
                  std::vector<glm::vec3>& path) {
  const GrowSettings& s = c.settings;
  Random random(strand, 0, s.seed);
  float length = c.length_pixels * (1.0f - s.length_variation * random.uniform());
  if (!c.maps.length.empty()) length *= std::max(0.0f, sample_bilinear(c.maps.length, root.x, root.y));

  const glm::vec3 start_velocity = surface_normal(c.field, root) + s.hair_randomness * random_in_ball(random);
  fly_particle(root, start_velocity, c.styling_force + combing(c, root), s.hair_segments, path);
  if (s.curl > 0.0f) {
    set_arc_length(path, length);
    add_curl(c, random, length, path);
  }
  set_arc_length(path, length);
  if (s.clumping > 0.0f) clump(c, path);
  keep_above_surface(c.field, path);
}

}  // namespace fur
