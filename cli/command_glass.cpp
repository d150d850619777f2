#include "command_glass.hpp"

#include <cstdio>

#include "common_options.hpp"
#include "fur/glass.hpp"
#include "fur/render.hpp"
#include "progress_line.hpp"

namespace fur::cli {
namespace {

struct GlassOptions {
  JobOptions job;
  std::string output;
  std::string layer;
} g_options;

int run_glass() {
  const GlassOptions& o = g_options;
  ThreadLimit threads(o.job.threads);
  Settings settings = job_settings(o.job);
  const std::filesystem::path output = output_path(o.output, settings, "-glass.png");
  check_outputs({{"-o", output, {".png"}}, {"--layer", o.layer, layer_extensions()}}, job_inputs(o.job, settings));
  Job job = load_job(o.job, std::move(settings));

  ProgressLine line(!o.job.quiet);
  const Image glass = make_glass(job.image.color, job.mask, job.settings, line.progress());
  const Image result = layer_over(glass, photo_background(job));
  line.finish();

  // Everything is computed before anything is written, and written all or none.
  OutputBatch batch;
  save_png(batch.file_for(output), result, Encoding::srgb);
  if (!o.layer.empty()) save_layer(batch, o.layer, glass);
  batch.commit();
  if (!o.job.quiet) std::fprintf(stderr, "fur: the object turned to glass in %s\n", output.string().c_str());
  return 0;
}

}  // namespace

void add_glass_command(CLI::App& app, int (*&run)()) {
  CLI::App* command = app.add_subcommand(
      "glass", "turn the object into clear or frosted glass (Khan et al. 2006, on the same shape recovery)");
  add_job_options(*command, g_options.job);
  command->add_option("-o,--output", g_options.output, "the photo with the glass object (PNG; default: OUTPUT_PREFIX-glass.png)");
  command->add_option("--layer", g_options.layer,
                      "the glass object alone with straight alpha: 16-bit PNG, or float OpenEXR for .exr");
  command->callback([&run] { run = run_glass; });
}

}  // namespace fur::cli
