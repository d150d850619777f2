#include "command_depth.hpp"

#include <cstdio>

#include "common_options.hpp"
#include "fur/depth.hpp"
#include "fur/relief.hpp"
#include "progress_line.hpp"

namespace fur::cli {
namespace {

struct DepthOptions {
  JobOptions job;
  std::string output;
  std::string normals;
  std::string relief;
} g_options;

// Unit normals as colours: red = right, green = up (the usual normal-map
// convention, hence -y), blue = toward the camera.
Image normal_map(const Image& normals) {
  Image rgb(normals.width, normals.height, 3);
  for (std::size_t i = 0; i < normals.pixel_count(); ++i) {
    rgb.pixels[3 * i + 0] = 0.5f * (1.0f + normals.pixels[3 * i + 0]);
    rgb.pixels[3 * i + 1] = 0.5f * (1.0f - normals.pixels[3 * i + 1]);
    rgb.pixels[3 * i + 2] = 0.5f * (1.0f + normals.pixels[3 * i + 2]);
  }
  return rgb;
}

int run_depth() {
  const DepthOptions& o = g_options;
  ThreadLimit threads(o.job.threads);
  Settings settings = job_settings(o.job);
  const std::filesystem::path output = output_path(o.output, settings, "-depth.exr");
  check_outputs({{"-o", output, {".exr"}}, {"--normals", o.normals, {".png"}}, {"--relief", o.relief, {".png"}}},
                job_inputs(o.job, settings));
  Job job = load_job(o.job, std::move(settings));

  ProgressLine line(!o.job.quiet);
  DepthField field = recover_depth(job.image.color, job.mask, job.settings.depth, line.progress());
  Image relief;
  if (!o.relief.empty()) {
    line.update("rendering relief", 0.0);
    relief = render_relief(field);
  }
  line.finish();

  // Everything is computed before anything is written, and written all or none.
  OutputBatch batch;
  save_exr(batch.file_for(output), field.depth);
  if (!o.normals.empty()) save_png(batch.file_for(o.normals), normal_map(field.normals), Encoding::raw);
  if (!o.relief.empty()) save_png(batch.file_for(o.relief), relief, Encoding::srgb);
  batch.commit();

  if (!o.job.quiet) {
    float top = 0.0f;
    for (float d : field.depth.pixels) top = std::max(top, d);
    std::fprintf(stderr, "fur: %s (%s): depth 0 - %.1f pixels written to %s\n",
                 job.input_path.string().c_str(), job.image.description.c_str(), top,
                 output.string().c_str());
  }
  return 0;
}

}  // namespace

void add_depth_command(CLI::App& app, int (*&run)()) {
  CLI::App* command = app.add_subcommand(
      "depth", "recover the object's 2.5D shape: depth (float EXR), normals and a relief view");
  add_job_options(*command, g_options.job);
  command->add_option("-o,--output", g_options.output,
                      "the depth as a single-channel float OpenEXR, in pixels toward the camera "
                      "(default: OUTPUT_PREFIX-depth.exr)");
  command->add_option("--normals", g_options.normals,
                      "an RGB normal map (PNG; red = right, green = up, blue = toward you)");
  command->add_option("--relief", g_options.relief,
                      "a shaded relief of the shape seen from 30 degrees to the side (PNG)");
  command->callback([&run] { run = run_depth; });
}

}  // namespace fur::cli
