#include "command_render.hpp"

#include <cstdio>

#include "common_options.hpp"
#include "fur/add_fur.hpp"
#include "progress_line.hpp"

namespace fur::cli {
namespace {

struct RenderOptions {
  JobOptions job;
  MapOptions maps;
  std::string color;
  std::string background;
  std::string light_probe;
  std::string output;
  std::string layer;
} g_options;

std::string color_file(const RenderOptions& o, const Settings& settings) {
  return o.color.empty() ? settings.input.color_map : o.color;
}

std::string background_file(const RenderOptions& o, const Settings& settings) {
  return o.background.empty() ? settings.input.background_image : o.background;
}

// The background the fur goes over: the given LDR image, or the photo.
Image background_for(const RenderOptions& o, const Job& job) {
  const std::string file = background_file(o, job.settings);
  if (!file.empty()) return same_size_as_input(load_color_map(file), "background", file, job);
  return photo_background(job);
}

void check_render_outputs(const RenderOptions& o, const Settings& settings,
                          const std::filesystem::path& output) {
  std::vector<std::filesystem::path> inputs = job_inputs(o.job, settings);
  for (const std::filesystem::path& map : map_inputs(o.maps, settings)) inputs.push_back(map);
  inputs.insert(inputs.end(), {color_file(o, settings), background_file(o, settings), o.light_probe});
  check_outputs({{"-o", output, {".png"}}, {"--layer", o.layer, layer_extensions()}}, inputs);
}

int run_render() {
  const RenderOptions& o = g_options;
  ThreadLimit threads(o.job.threads);
  Settings settings = job_settings(o.job);
  const std::filesystem::path output = output_path(o.output, settings, ".png");
  check_render_outputs(o, settings, output);

  Job job = load_job(o.job, std::move(settings));
  FurMaps maps = load_maps(o.maps, job);
  const std::string colors = color_file(o, job.settings);
  Image color_map;
  if (!colors.empty()) color_map = same_size_as_input(load_color_map(colors), "colour map", colors, job);
  Image probe;
  if (!o.light_probe.empty()) probe = load_image(o.light_probe).color;
  const Image background = background_for(o, job);

  ProgressLine line(!o.job.quiet);
  const FurJob fur_job{.photo = job.image.color, .mask = job.mask, .maps = maps,
                       .settings = job.settings,
                       .color_map = color_map.empty() ? nullptr : &color_map,
                       .light_probe = probe.empty() ? nullptr : &probe};
  FurResult fur = add_fur(fur_job, line.progress());
  fur.photo_colors = Image{};  // not written: let go before the composite's peak (0.55 GiB at 48 megapixels)
  const Image result = composite_result(fur_job, fur, background);
  line.finish();

  // Everything is computed before anything is written, and written all or none.
  OutputBatch batch;
  save_png(batch.file_for(output), result, Encoding::srgb);
  if (!o.layer.empty()) save_layer(batch, o.layer, fur.layer.rgba);
  batch.commit();
  if (fur.strands.strand_count() == 0)
    warn(o.job, "no strands grew (black density map, hair_density 0 or a tiny mask): the result "
                "is the background");
  if (!o.job.quiet)
    std::fprintf(stderr, "fur: rendered %zu strands under %zu lights (intensity %.3g) to %s\n",
                 fur.strands.strand_count(), fur.lights.lights.size(), fur.intensity, output.string().c_str());
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int (*&run)()) {
  CLI::App* command = app.add_subcommand("render", "the whole job: add rendered fur to the object in the photo");
  add_job_options(*command, g_options.job);
  add_map_options(*command, g_options.maps);
  command->add_option("--color", g_options.color, "RGB image that sets the fur's colour at each root");
  command->add_option("--background", g_options.background,
                      "LDR background for the result (default: the photo, tone-mapped if HDR)");
  command->add_option("--light-probe", g_options.light_probe,
                      "an equirectangular HDR light probe to light the fur instead of the photo");
  command->add_option("-o,--output", g_options.output, "the furry photo (PNG; default: OUTPUT_PREFIX.png)");
  command->add_option("--layer", g_options.layer,
                      "the fur alone with straight alpha: 16-bit PNG, or float OpenEXR for .exr");
  command->callback([&run] { run = run_render; });
}

}  // namespace fur::cli
