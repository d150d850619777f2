#pragma once
// What every fur command shares: the input photo and mask, presets and --set,
// threads, and the loading of all of it into a ready job.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "fur/grow.hpp"
#include "fur/image.hpp"
#include "fur/settings.hpp"
#include "image_io.hpp"
#include "output_files.hpp"

namespace fur::cli {

struct JobOptions {
  std::string input;
  std::string mask;
  std::string preset;
  std::vector<std::string> assignments;  // --set key=value, in order
  int threads = 0;                       // 0: all cores
  bool quiet = false;
};

void add_job_options(CLI::App& command, JobOptions& options);

// Defaults, then the preset file, then each --set (later wins); validated
// (resolve_settings).
Settings job_settings(const JobOptions& options);

// The files the job reads (the photo, --mask or the preset's mask, the
// preset), as the outputs are checked against them.
std::vector<std::filesystem::path> job_inputs(const JobOptions& options, const Settings& settings);

struct Job {
  Settings settings;
  std::filesystem::path input_path;
  LoadedImage image;
  Image mask;  // 1 channel, same size as the image
};

// Loads the photo and its mask (--mask, else the preset's mask, else the
// photo's alpha) and says on stderr what it found; throws fur::Error.
Job load_job(const JobOptions& options, Settings settings);

// The painted maps that steer the fur; each falls back to its preset key
// (fur_mask, length_map) when not given.
struct MapOptions {
  std::string density;
  std::string length;
  std::string direction;
};

void add_map_options(CLI::App& command, MapOptions& options);

// The map files in use: each option, else its preset key; "" for none.
MapOptions map_files(const MapOptions& options, const Settings& settings);
std::vector<std::filesystem::path> map_inputs(const MapOptions& options, const Settings& settings);

// Loads the maps, checking each against the image's size; throws fur::Error.
FurMaps load_maps(const MapOptions& options, const Job& job);

// `map` unchanged if it has the photo's size; otherwise a fur::Error naming
// `what` (e.g. "density map"), its file and both sizes.
Image same_size_as_input(Image map, const std::string& what, const std::string& file, const Job& job);

// The photo as the background of a result: tone-mapped when it is HDR, with
// its alpha as a fourth channel when it has one (what was transparent around
// the object stays so).
Image photo_background(const Job& job);

// The names a layer output may have: .png (16-bit PNG) or .exr (float OpenEXR).
const std::vector<std::string>& layer_extensions();

// A layer with straight alpha, into `batch`: float OpenEXR when `file` ends
// in .exr, else a 16-bit PNG.
void save_layer(OutputBatch& batch, const std::filesystem::path& file, const Image& rgba);

// An output path: the given one, or the preset's output_prefix + suffix.
std::filesystem::path output_path(const std::string& given, const Settings& settings,
                                  const std::string& suffix);

// Limits the worker threads while it lives (0: no limit).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();

 private:
  std::unique_ptr<tbb::global_control> control_;
};

// Prints "fur: warning: ..." unless quiet.
void warn(const JobOptions& options, const std::string& message);

}  // namespace fur::cli
