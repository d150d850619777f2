// The model chart: a furry sphere under one light from the upper left front,
// in dark and blond fur (rows), shaded by each model (columns: Kajiya-Kay,
// Marschner et al., physically based, physically based without the light
// scattered between strands), written as one image to look at,
// model_chart.png in the test's working directory. The checks are the
// coarse facts the chart must show.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <vector>

#include <glm/geometric.hpp>

#include "fur/grow.hpp"
#include "fur/render.hpp"
#include "png_file.hpp"

namespace fur {
namespace {

constexpr int kCell = 160;

// A hemisphere of radius 0.36 of the cell, seen from the front.
DepthField sphere_field() {
  DepthField field{Image(kCell, kCell, 1), Image(kCell, kCell, 3), Image(kCell, kCell, 1)};
  const float radius = 0.36f * kCell, centre = 0.5f * kCell;
  for (int y = 0; y < kCell; ++y)
    for (int x = 0; x < kCell; ++x) {
      const float u = (x + 0.5f - centre) / radius, v = (y + 0.5f - centre) / radius, r2 = u * u + v * v;
      field.normals.at(x, y, 2) = 1.0f;
      if (r2 >= 1.0f) continue;
      const float z = std::sqrt(1.0f - r2);
      field.depth.at(x, y) = radius * z;
      field.mask.at(x, y) = 1.0f;
      field.normals.at(x, y, 0) = u, field.normals.at(x, y, 1) = v, field.normals.at(x, y, 2) = z;
    }
  return field;
}

Image uniform_image(const glm::vec3& color) {
  Image image(kCell, kCell, 3);
  for (std::size_t i = 0; i < image.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) image.pixels[3 * i + c] = color[c];
  return image;
}

// Linear light to 8-bit sRGB.
std::uint8_t encode(float linear) {
  const float x = std::clamp(linear, 0.0f, 1.0f);
  const float s = x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(255.0f * s));
}

struct Column {
  const char* name;
  LightingModel model;
  bool multiple_scattering;
};

TEST(ModelChart, FurrySphereForEachModelInDarkAndBlondFur) {
  const DepthField field = sphere_field();
  GrowSettings grow;
  grow.hair_density = 150000;
  grow.hair_length = 0.06f;
  grow.hair_width = 0.004f;
  grow.fur_opacity = 0.6f;
  const Strands strands = grow_fur(field, {}, grow);
  const LightSet lights{{DirectionalLight{glm::normalize(glm::vec3(-0.6f, -0.5f, 0.65f)), glm::vec3(2.5f)}}};
  const Image background = uniform_image(glm::vec3(0.05f));

  const glm::vec3 colors[2] = {{0.05f, 0.025f, 0.012f}, {0.6f, 0.4f, 0.18f}};  // dark brown, blond
  const Column columns[4] = {{"Kajiya-Kay", LightingModel::KajiyaKay, false},
                             {"Marschner et al.", LightingModel::Marschner, false},
                             {"physically based", LightingModel::PhysicallyBased, true},
                             {"physically based, single scattering", LightingModel::PhysicallyBased, false}};
  const int width = 4 * kCell, height = 2 * kCell;
  std::vector<std::uint8_t> chart(static_cast<std::size_t>(width) * height * 3);
  double brightness[2][4] = {};

  for (int row = 0; row < 2; ++row) {
    const Image color_map = uniform_image(colors[row]);
    for (int col = 0; col < 4; ++col) {
      Settings settings;
      settings.render.samples = 4;
      settings.grow.fur_opacity = grow.fur_opacity;
      settings.shade.lighting_model = columns[col].model;
      settings.shade.multiple_scattering = columns[col].multiple_scattering;
      const FurLayer layer = render_fur({field, strands, lights, &color_map}, settings);
      const Image image = composite_over(layer, background);
      double sum = 0.0, coverage = 0.0;
      for (int y = 0; y < kCell; ++y)
        for (int x = 0; x < kCell; ++x) {
          for (int c = 0; c < 3; ++c) {
            const float value = image.at(x, y, c);
            ASSERT_TRUE(std::isfinite(value)) << columns[col].name;
            chart[(static_cast<std::size_t>(row * kCell + y) * width + col * kCell + x) * 3 + c] = encode(value);
          }
          if (field.mask.at(x, y) > 0.0f) {
            sum += layer.rgba.at(x, y, 1) * layer.rgba.at(x, y, 3);
            coverage += layer.rgba.at(x, y, 3);
          }
        }
      brightness[row][col] = sum;
      EXPECT_GT(coverage / (std::acos(-1.0) * 0.36 * 0.36 * kCell * kCell), 0.8) << columns[col].name;
    }
  }

  const std::filesystem::path path = std::filesystem::absolute("model_chart.png");
  test::write_png(path.string(), width, height, chart);
  std::cout << "model chart (rows: dark, blond; columns: Kajiya-Kay, Marschner et al., physically based, "
               "physically based without multiple scattering): "
            << path.string() << "\n";

  for (int col = 0; col < 4; ++col)
    std::cout << columns[col].name << ": green light over the sphere, dark " << brightness[0][col] << ", blond "
              << brightness[1][col] << "\n";
  // Blond fur is brighter than dark in every model; the physically based
  // model's single scattering alone shows it least (a light fibre sends most
  // of its light on forward, into the fur).
  for (int col = 0; col < 3; ++col) EXPECT_GT(brightness[1][col], 2.0 * brightness[0][col]) << columns[col].name;
  EXPECT_GT(brightness[1][3], 1.3 * brightness[0][3]);
  // The light scattered between strands makes light fur much brighter and
  // changes dark fur less.
  EXPECT_GT(brightness[1][2], 2.0 * brightness[1][3]);
  EXPECT_LT(brightness[0][2] / brightness[0][3], brightness[1][2] / brightness[1][3]);
}

}  // namespace
}  // namespace fur
