// Shading-model evaluations per model: one call of shade_in_fur (a strand
// point's tangent, the camera's +z, one light and its transmittance through
// the fur), and eight lights at one point through shade_lights, as the
// renderer calls it. The inputs cycle through 4096 random tangents and lights
// so that the tables' reads are as scattered as in a render. The renderer's
// standard scene makes about 40 million light evaluations (551,000 strands x
// 9 points x 8 lights), so 100 ns a light is 4 s of one core.
//
//   build/bench/bench_shading

#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "shade/hair_model.hpp"

namespace {

struct Inputs {
  std::vector<glm::vec3> tangents, lights;
  std::vector<float> transmittances;
};

const Inputs& inputs() {
  static const Inputs all = [] {
    Inputs in;
    std::mt19937 random(1);
    std::normal_distribution<float> normal;
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    for (int i = 0; i < 4096; ++i) {
      in.tangents.push_back(glm::normalize(glm::vec3(normal(random), normal(random), normal(random))));
      // Lights from the camera's hemisphere, as the photo's are.
      glm::vec3 l = glm::normalize(glm::vec3(normal(random), normal(random), normal(random)));
      in.lights.push_back(l.z < 0.0f ? glm::vec3(l.x, l.y, -l.z) : l);
      in.transmittances.push_back(uniform(random));
    }
    return in;
  }();
  return all;
}

void shade(benchmark::State& state, fur::LightingModel lighting_model, bool through_fur) {
  fur::ShadeSettings settings;
  settings.lighting_model = lighting_model;
  const auto model = fur::make_hair_model(settings, fur::GrowSettings{}.fur_opacity);
  const Inputs& in = inputs();
  const glm::vec3 color(0.4f, 0.25f, 0.12f);
  std::size_t i = 0;
  for (auto _ : state) {
    const fur::HairGeometry geometry{.tangent = in.tangents[i], .to_eye = glm::vec3(0, 0, 1), .v = 0.5f,
                                     .roughness_scale = 0.9f + 0.05f * (i % 5), .strand_random = 0.3f};
    const glm::vec3 c = through_fur ? model->shade_in_fur(geometry, in.lights[i], color, in.transmittances[i])
                                    : model->shade(geometry, in.lights[i], color);
    benchmark::DoNotOptimize(c);
    i = (i + 1) & 4095;
  }
}

// As the renderer calls them: eight lights a strand point through
// shade_lights, the point's own work done once. Reports the time per light.
void shade_eight(benchmark::State& state, fur::LightingModel lighting_model) {
  fur::ShadeSettings settings;
  settings.lighting_model = lighting_model;
  const auto model = fur::make_hair_model(settings, fur::GrowSettings{}.fur_opacity);
  const Inputs& in = inputs();
  const glm::vec3 color(0.4f, 0.25f, 0.12f);
  std::array<fur::LightArrival, 8> lights;
  std::array<glm::vec3, 8> scales;
  std::size_t i = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < 8; ++k) lights[k] = {in.lights[(i + 37 * k) & 4095], in.transmittances[(i + k) & 4095]};
    const fur::HairGeometry geometry{.tangent = in.tangents[i], .to_eye = glm::vec3(0, 0, 1), .v = 0.5f,
                                     .roughness_scale = 0.9f + 0.05f * (i % 5), .strand_random = 0.3f};
    model->shade_lights(geometry, color, lights, scales);
    benchmark::DoNotOptimize(scales);
    i = (i + 1) & 4095;
  }
  state.counters["ns_per_light"] =
      benchmark::Counter(8.0 * state.iterations(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_KajiyaKay(benchmark::State& state) { shade(state, fur::LightingModel::KajiyaKay, true); }
void BM_Marschner(benchmark::State& state) { shade(state, fur::LightingModel::Marschner, true); }
void BM_PhysicallyBased(benchmark::State& state) { shade(state, fur::LightingModel::PhysicallyBased, true); }
void BM_PhysicallyBasedSingleScattering(benchmark::State& state) { shade(state, fur::LightingModel::PhysicallyBased, false); }
void BM_KajiyaKayEightLights(benchmark::State& state) { shade_eight(state, fur::LightingModel::KajiyaKay); }
void BM_MarschnerEightLights(benchmark::State& state) { shade_eight(state, fur::LightingModel::Marschner); }
void BM_PhysicallyBasedEightLights(benchmark::State& state) { shade_eight(state, fur::LightingModel::PhysicallyBased); }

BENCHMARK(BM_KajiyaKay);
BENCHMARK(BM_Marschner);
BENCHMARK(BM_PhysicallyBased);
BENCHMARK(BM_PhysicallyBasedSingleScattering);
BENCHMARK(BM_KajiyaKayEightLights);
BENCHMARK(BM_MarschnerEightLights);
BENCHMARK(BM_PhysicallyBasedEightLights);

}  // namespace

BENCHMARK_MAIN();
