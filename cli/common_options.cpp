#include "common_options.hpp"

#include <algorithm>
#include <cstdio>

#include "fur/error.hpp"
#include "fur/resolve_settings.hpp"

namespace fur::cli {
namespace {

std::string size_of(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

Image load_mask(const Job& job, const std::string& mask_file) {
  if (!mask_file.empty()) return same_size_as_input(load_map(mask_file), "mask", mask_file, job);
  if (job.image.alpha.empty())
    throw Error(job.input_path.string() +
                " has no alpha channel and no mask was given: pass a grayscale mask with "
                "--mask MASK (white = the object), or give the image an alpha channel");
  return job.image.alpha;
}

std::string input_file(const JobOptions& o, const Settings& settings) {
  return o.input.empty() ? settings.input.file : o.input;
}

std::string mask_file(const JobOptions& o, const Settings& settings) {
  return o.mask.empty() ? settings.input.mask : o.mask;
}

}  // namespace

void add_job_options(CLI::App& command, JobOptions& o) {
  command.add_option("INPUT", o.input,
                     "the photograph: HDR (.hdr, .exr, float TIFF) or 8/16-bit sRGB "
                     "(PNG, JPEG, TIFF, PGM/PPM)");
  command.add_option("--mask", o.mask,
                     "grayscale mask of the object, white = object (default: the input's alpha)");
  command.add_option("--preset", o.preset, "a preset file of 'key = value' lines");
  command.add_option("--set", o.assignments, "KEY=VALUE: one setting (repeatable; later wins; "
                                             "see fur --help-settings)")
      ->take_all()
      ->allow_extra_args(false);
  command.add_option("--threads", o.threads, "worker threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  command.add_flag("-q,--quiet", o.quiet, "no progress line, no notes");
}

Settings job_settings(const JobOptions& o) {
  return resolve_settings({.preset = o.preset, .assignments = o.assignments});
}

std::vector<std::filesystem::path> job_inputs(const JobOptions& o, const Settings& settings) {
  return {input_file(o, settings), mask_file(o, settings), o.preset};
}

Job load_job(const JobOptions& o, Settings settings) {
  Job job;
  job.settings = std::move(settings);
  const std::string input = input_file(o, job.settings);
  if (input.empty()) throw Error("no input image: give INPUT (or 'file' in the preset)");
  job.input_path = input;
  job.image = load_image(input);
  if (job.image.nonfinite_pixels > 0)
    warn(o, input + " has " + std::to_string(job.image.nonfinite_pixels) +
                " NaN or infinite values; NaN and -Inf were read as 0, +Inf as the brightest "
                "finite value");

  job.mask = load_mask(job, mask_file(o, job.settings));
  const auto [lo, hi] = std::minmax_element(job.mask.pixels.begin(), job.mask.pixels.end());
  if (*hi <= 0.0f)
    throw Error("the mask is empty (all black): mark the object white in the mask, or "
                "select it before taking its alpha");
  if (*lo >= 1.0f)
    warn(o, "the mask covers the whole image; the whole frame is taken as the object and "
            "its shape comes down at the image border");
  return job;
}

Image same_size_as_input(Image map, const std::string& what, const std::string& file, const Job& job) {
  if (!map.same_size(job.image.color))
    throw Error("the " + what + " " + file + " is " + size_of(map) + " pixels but " +
                job.input_path.string() + " is " + size_of(job.image.color) +
                "; give a " + what + " of the same size");
  return map;
}

void add_map_options(CLI::App& command, MapOptions& o) {
  command.add_option("--density", o.density,
                     "grayscale density map: white = full hair_density, black = no fur");
  command.add_option("--length", o.length, "grayscale map that scales hair_length");
  command.add_option("--direction", o.direction,
                     "RGB combing map: red right (> 50%) or left, green up (> 50%) or down, "
                     "mid-grey = no combing");
}

MapOptions map_files(const MapOptions& o, const Settings& settings) {
  const InputSettings& preset = settings.input;
  return {.density = o.density.empty() ? preset.fur_mask : o.density,
          .length = o.length.empty() ? preset.length_map : o.length,
          .direction = o.direction};
}

std::vector<std::filesystem::path> map_inputs(const MapOptions& o, const Settings& settings) {
  const MapOptions files = map_files(o, settings);
  return {files.density, files.length, files.direction};
}

FurMaps load_maps(const MapOptions& o, const Job& job) {
  const MapOptions files = map_files(o, job.settings);
  FurMaps maps;
  if (!files.density.empty())
    maps.density = same_size_as_input(load_map(files.density), "density map", files.density, job);
  if (!files.length.empty())
    maps.length = same_size_as_input(load_map(files.length), "length map", files.length, job);
  if (!files.direction.empty())
    maps.direction = same_size_as_input(load_direction_map(files.direction), "direction map", files.direction, job);
  return maps;
}

std::filesystem::path output_path(const std::string& given, const Settings& settings,
                                  const std::string& suffix) {
  return given.empty() ? std::filesystem::path(settings.input.output_prefix + suffix)
                       : std::filesystem::path(given);
}

ThreadLimit::ThreadLimit(int threads) {
  if (threads > 0)
    control_ = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, threads);
}

ThreadLimit::~ThreadLimit() = default;

void warn(const JobOptions& o, const std::string& message) {
  if (!o.quiet) std::fprintf(stderr, "fur: warning: %s\n", message.c_str());
}

Image photo_background(const Job& job) {
  Image color = job.image.floating_point ? tone_map(job.image.color) : job.image.color;
  if (job.image.alpha.empty()) return color;
  Image rgba(color.width, color.height, 4);
  for (std::size_t i = 0; i < color.pixel_count(); ++i) {
    for (int c = 0; c < 3; ++c) rgba.pixels[4 * i + c] = color.pixels[3 * i + c];
    rgba.pixels[4 * i + 3] = job.image.alpha.pixels[i];
  }
  return rgba;
}

const std::vector<std::string>& layer_extensions() {
  static const std::vector<std::string> extensions{".png", ".exr"};
  return extensions;
}

void save_layer(OutputBatch& batch, const std::filesystem::path& file, const Image& rgba) {
  if (lower_extension(file) == ".exr") save_exr(batch.file_for(file), rgba);
  else save_png(batch.file_for(file), rgba, Encoding::srgb, 16);
}

}  // namespace fur::cli
