#pragma once
// The live preview of a host's dialog, host-free: the whole job on a
// downsampled copy of the inputs, quick first and then as OK would render it,
// in a background thread that the next change of a setting cancels.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fur/grow.hpp"
#include "fur/image.hpp"
#include "fur/progress.hpp"
#include "fur/settings.hpp"

namespace fur {

// What the preview shows.
enum class PreviewView {
  fur,      // the fur layer over the photo
  relief,   // the recovered depth, lit and turned (render_relief)
  strands,  // where the strands grow and which way they point (draw_strand_preview)
  glass,    // the glass layer over the photo (glass_layer)
};

// How finely: the quick pass (quick_render_settings with kPreviewStrandFraction
// of the strands, the fur view at half the preview's size on previews of 256
// pixels and more) comes first; the full pass renders the settings as they are.
enum class PreviewPass { quick, full };
inline constexpr float kPreviewStrandFraction = 0.1f;

// Everything the job reads, every image the same size (maps and colour may be empty).
struct PreviewInputs {
  Image photo;  // 3 channels, linear light
  Image alpha;  // 1 channel: the photo's own alpha; empty = opaque
  Image mask;   // 1 channel in [0, 1]: the object
  FurMaps maps;
  Image color;  // 3 channels, linear light: the fur's colour; empty = none
};

// `inputs` box-filtered (each output pixel the mean of the input area it
// covers, pixels cut by its edges weighted by their part inside) down to
// width x height, at most the inputs' size; empty images stay empty. Throws
// fur::Error for inputs of different sizes or a size out of range.
PreviewInputs downsample_inputs(const PreviewInputs& inputs, int width, int height);

// One preview picture: sRGB-encoded 8-bit RGBA with straight alpha (the
// photo's alpha, or the fur's where it covers a transparent photo), rows top
// to bottom, the inputs' size.
struct PreviewFrame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
  PreviewView view = PreviewView::fur;
  PreviewPass pass = PreviewPass::quick;
  std::uint64_t request = 0;  // the PreviewWorker::request that asked for it
};

// The inputs' photo as a frame, without fur: what a host shows to compare.
PreviewFrame photo_frame(const PreviewInputs& inputs);

// Renders frames of one set of inputs, keeping each stage's result (depth,
// lights, strands) for the next frame as long as what it depends on is
// unchanged, so that a change of colour re-renders without regrowing. One
// call at a time.
class PreviewSession {
 public:
  // Throws fur::Error when the photo's alpha is not grey or not the photo's size.
  explicit PreviewSession(PreviewInputs inputs);
  ~PreviewSession();
  PreviewSession(const PreviewSession&) = delete;
  PreviewSession& operator=(const PreviewSession&) = delete;

  // The frame for `settings` (checked with validate_settings) in `view` at
  // `pass`; the fur view at the full pass equals add_fur's composite on the
  // same inputs, at the quick pass add_fur's with quick_render_settings on
  // the inputs downsampled to quick_side (the photo keeps its own detail:
  // only the change the fur makes is enlarged, with_enlarged_change). The
  // relief and the glass views are the same at both passes. Throws
  // fur::Error for bad input or settings, fur::Cancelled when `progress` is
  // cancelled; either leaves what the session keeps as it was before or
  // drops it, so the next frame is right.
  PreviewFrame render(const Settings& settings, PreviewView view, PreviewPass pass,
                      const Progress& progress = {});

 private:
  struct Cache;
  PreviewInputs inputs_;
  std::unique_ptr<Cache> cache_;
  // The quick pass's fur view, at quick_side: the inputs downsampled and
  // their own cache (the inputs themselves when quick_side is the full size).
  PreviewInputs quick_inputs_;
  std::unique_ptr<Cache> quick_cache_;
};

// A PreviewSession in a thread of its own. request() returns at once: the
// newest request cancels the one rendering, and each request is delivered
// as its quick frame and then, unless another request came meanwhile, its
// full frame (for the relief and the glass, the same picture again). Frames
// arrive in request order: none of an older request after one of a newer.
class PreviewWorker {
 public:
  // Called on the worker's thread with each finished frame, or with the
  // message of a fur::Error or of running out of memory (a frame without
  // pixels, its request, view and pass set, and the message; no full frame
  // follows it) so the host can show it; hosts pass the frame on to their
  // own thread. It must not throw, and it may call request().
  using Deliver = std::function<void(PreviewFrame frame, const std::string& error)>;

  // Throws fur::Error as PreviewSession does.
  PreviewWorker(PreviewInputs inputs, Deliver deliver);
  ~PreviewWorker();  // cancels what runs and waits for the thread
  PreviewWorker(const PreviewWorker&) = delete;
  PreviewWorker& operator=(const PreviewWorker&) = delete;

  // Returns the request's number (1, 2, ...), which its frames carry.
  std::uint64_t request(const Settings& settings, PreviewView view);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fur
