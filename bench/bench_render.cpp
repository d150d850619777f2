// The whole render (issue goals on the 2-core reference machine):
// - standard scene: a 1024 x 1024 photo-like input with an object covering
//   about half of it, 500,000 strands of 8 segments, 64 lights from the image
//   plus the test light, soft fur shadows, 16 samples a pixel: at most 3 s;
// - photo12: a 12-megapixel photo (4000 x 3000) with the object a third of
//   the frame, at the default settings: at most 6 s and 1 GiB peak memory;
// - preview scene: 512 x 512, 50,000 strands, 1 sample a pixel, 8 lights: at
//   most 0.3 s;
// - scaling: time and peak memory of the default look at 0.25 to 24
//   megapixels, and of 125k to 2M strands at 1 megapixel, each case in a
//   process of its own so that its peak memory is its own.
// Each run prints where the time goes (depth, growing, lights, shadows,
// shading, rasterising) and the peak memory.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "fur/depth.hpp"
#include "fur/grow.hpp"
#include "fur/lights.hpp"
#include "fur/quick_render.hpp"
#include "fur/render.hpp"
#include "bench_scene.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// The process's user + system CPU seconds so far: on a shared machine a
// fairer measure of the work than the wall clock.
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_utime.tv_usec * 1e-6 + usage.ru_stime.tv_sec + usage.ru_stime.tv_usec * 1e-6;
}

struct Timings {
  std::map<std::string, std::pair<double, double>> stage_seconds;  // wall, CPU
  std::string current;
  Clock::time_point since = Clock::now();
  double cpu_since = cpu_seconds();
  void on(std::string_view stage) {
    const auto now = Clock::now();
    const double cpu = cpu_seconds();
    if (!current.empty()) {
      stage_seconds[current].first += std::chrono::duration<double>(now - since).count();
      stage_seconds[current].second += cpu - cpu_since;
    }
    current = std::string(stage);
    since = now, cpu_since = cpu;
  }
};

struct Result {
  double seconds;
  std::size_t strands;
};

Result run(const char* name, int width, int height, float object_share, const fur::Settings& settings,
           bool verbose = true) {
  fur::Image rgb, mask;
  fur::bench::photo_like(width, height, object_share, rgb, mask);
  Timings t;
  fur::Progress progress([&](std::string_view stage, double) { if (stage != t.current) t.on(stage); }, nullptr);
  const auto start = Clock::now();
  fur::DepthField field = fur::recover_depth(rgb, mask, settings.depth, progress);
  fur::Strands strands = fur::grow_fur(field, {}, settings.grow, progress);
  t.on("building lights");
  fur::LightSet light_set = fur::build_lights(rgb, settings.light);
  fur::FurLayer layer = fur::render_fur({field, strands, light_set}, settings, progress);
  t.on("");
  const double total = std::chrono::duration<double>(Clock::now() - start).count();
  (void)layer;
  if (!verbose) return {total, strands.strand_count()};

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("%s, lighting model %d: %dx%d, %zu strands, %zu lights, %d samples a pixel: %.2f s, peak memory %.0f MiB\n",
              name, static_cast<int>(settings.shade.lighting_model), width, height, strands.strand_count(),
              light_set.lights.size(), settings.render.samples, total, usage.ru_maxrss / 1024.0);
  for (const auto& [stage, seconds] : t.stage_seconds)
    std::printf("  %-22s %6.2f s, %6.2f s CPU\n", stage.c_str(), seconds.first, seconds.second);
  return {total, strands.strand_count()};
}

// One row of the scaling table: the case run in a child process, whose
// resource usage (peak resident memory, CPU time) the parent collects.
void scaling_row(int width, int height, float hair_density) {
  std::fflush(stdout);
  int pipe_ends[2];
  if (pipe(pipe_ends) != 0) std::exit(1);
  const pid_t child = fork();
  if (child < 0) std::exit(1);
  if (child == 0) {
    close(pipe_ends[0]);
    fur::Settings settings;
    settings.grow.hair_density = hair_density;
    const Result r = run("", width, height, 1.0f / 3.0f, settings, false);
    if (write(pipe_ends[1], &r, sizeof r) != sizeof r) _exit(1);
    _exit(0);
  }
  close(pipe_ends[1]);
  Result r{};
  const bool got = read(pipe_ends[0], &r, sizeof r) == sizeof r;
  close(pipe_ends[0]);
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  if (!got || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::printf("  %5dx%-5d  failed\n", width, height);
    return;
  }
  const double cpu = usage.ru_utime.tv_sec + usage.ru_utime.tv_usec * 1e-6 + usage.ru_stime.tv_sec +
                     usage.ru_stime.tv_usec * 1e-6;
  std::printf("  %5dx%-5d %6.2f MP %9zu strands %7.2f s %7.2f s CPU %6.0f MiB peak\n", width, height,
              width * 1e-6 * height, r.strands, r.seconds, cpu, usage.ru_maxrss / 1024.0);
}

// A 4:3 frame of about `megapixels`.
void scaling_row_at(double megapixels, float hair_density = fur::GrowSettings{}.hair_density) {
  const int width = static_cast<int>(std::lround(std::sqrt(megapixels * 1e6 * 4.0 / 3.0)));
  scaling_row(width, width * 3 / 4, hair_density);
}

void scaling_table() {
  std::printf("scaling, default settings, object a third of a 4:3 frame (time from the depth to the fur layer; "
              "CPU and peak memory of the whole case's process):\n");
  for (double megapixels : {0.25, 1.0, 4.0, 12.0, 24.0}) scaling_row_at(megapixels);
  // hair_density is strands per square of the shorter edge: the object takes
  // a third of a 4:3 frame, 4/9 of that square.
  for (double strands : {125e3, 500e3, 2e6}) scaling_row_at(1.0, static_cast<float>(strands / (4.0 / 9.0)));
}

}  // namespace

// `bench_render [standard|photo12|preview|scaling] [LIGHTING_MODEL]`: one
// scene or the scaling table, or all; with Kajiya-Kay (0, the default),
// Marschner et al. (1) or the physically based model (2).
int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";
  const auto lighting_model = static_cast<fur::LightingModel>(argc > 2 ? std::atoi(argv[2]) : 0);  // the key's number
  const int size = fur::bench::kPreviewSize;
  // The preview is the dialog's quick render of the standard look: a tenth of
  // the strands (50,000 at 512 x 512), one sample a pixel, 8 lights.
  if (only.empty() || only == "preview")
    run("preview scene", size, size, fur::bench::kStandardObjectShare,
        fur::quick_render_settings(fur::bench::standard_settings(lighting_model), 0.1f));
  if (only.empty() || only == "standard")
    run("standard scene", 1024, 1024, fur::bench::kStandardObjectShare, fur::bench::standard_settings(lighting_model));
  if (only.empty() || only == "photo12") {
    fur::Settings settings;
    settings.shade.lighting_model = fur::bench::standard_settings(lighting_model).shade.lighting_model;
    run("photo12", 4000, 3000, 1.0f / 3.0f, settings);
  }
  if (only.empty() || only == "scaling") scaling_table();
  return 0;
}
