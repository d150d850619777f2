#include "command_grow.hpp"

#include <cstdio>

#include "common_options.hpp"
#include "fur/depth.hpp"
#include "fur/grow.hpp"
#include "fur/hair_file.hpp"
#include "fur/strand_preview.hpp"
#include "progress_line.hpp"

namespace fur::cli {
namespace {

struct GrowOptions {
  JobOptions job;
  MapOptions maps;
  std::string output;
  std::string preview;
} g_options;

int run_grow() {
  const GrowOptions& o = g_options;
  ThreadLimit threads(o.job.threads);
  Settings settings = job_settings(o.job);
  const std::filesystem::path output = output_path(o.output, settings, ".hair");
  std::vector<std::filesystem::path> inputs = job_inputs(o.job, settings);
  for (const std::filesystem::path& map : map_inputs(o.maps, settings)) inputs.push_back(map);
  check_outputs({{"-o", output, {".hair"}}, {"--preview", o.preview, {".png"}}}, inputs);
  Job job = load_job(o.job, std::move(settings));
  FurMaps maps = load_maps(o.maps, job);

  ProgressLine line(!o.job.quiet);
  DepthField field = recover_depth(job.image.color, job.mask, job.settings.depth, line.progress());
  Strands strands = grow_fur(field, maps, job.settings.grow, line.progress());
  Image preview;
  if (!o.preview.empty()) {
    line.update("drawing preview", 0.0);
    preview = draw_strand_preview(job.image.color, strands);
  }
  line.finish();

  // Everything is computed before anything is written, and written all or none.
  OutputBatch batch;
  write_hair_file(batch.file_for(output), strands);
  if (!o.preview.empty()) save_png(batch.file_for(o.preview), preview, Encoding::srgb);
  batch.commit();

  if (strands.strand_count() == 0)
    warn(o.job, "no strands grew: the density map is black, hair_density is 0 or the mask is "
                "too small; " + output.string() + " holds no strands");
  if (!o.job.quiet)
    std::fprintf(stderr, "fur: grew %zu strands of %d segments, written to %s\n",
                 strands.strand_count(), strands.segments, output.string().c_str());
  return 0;
}

}  // namespace

void add_grow_command(CLI::App& app, int (*&run)()) {
  CLI::App* command = app.add_subcommand(
      "grow", "grow strands on the recovered shape: a HAIR file and a preview over the photo");
  add_job_options(*command, g_options.job);
  add_map_options(*command, g_options.maps);
  command->add_option("-o,--output", g_options.output,
                      "the strands as a HAIR file (Cem Yuksel's format; default: OUTPUT_PREFIX.hair)");
  command->add_option("--preview", g_options.preview,
                      "the strands drawn over the photo as lines, root orange to tip white (PNG)");
  command->callback([&run] { run = run_grow; });
}

}  // namespace fur::cli
