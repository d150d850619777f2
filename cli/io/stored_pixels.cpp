#include "stored_pixels.hpp"

#include <gegl.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "file_checks.hpp"
#include "gegl_session.hpp"
#include "log_capture.hpp"
#include "parallel_pixels.hpp"
#include "png_file.hpp"
#include "radiance.hpp"
#include "structure_check.hpp"

namespace fur::cli::io {
namespace {

namespace fs = std::filesystem;

bool is_integer_type(const std::string& type) {
  return type == "u8" || type == "u16" || type == "u32";
}

// The TRC marker of a babl model name: "'" (perceptual), "~" (the space's own
// TRC) or "" (linear).
std::string trc_marker(const std::string& model) {
  if (model.find('~') != std::string::npos) return "~";
  if (model.find('\'') != std::string::npos) return "'";
  return "";
}

// The read format has the stored format's model family (linear, ' or ~) and
// space, so babl changes the type but never applies a TRC.
StoredLayout layout_of(const Babl* format) {
  StoredLayout layout;
  const std::string model = babl_get_name(babl_format_get_model(format));
  layout.type = babl_get_name(babl_format_get_type(format, 0));
  layout.integer = is_integer_type(layout.type);
  layout.alpha = babl_format_has_alpha(format) != 0;
  const std::string m = trc_marker(model);
  std::string family;
  if (!model.empty() && model[0] == 'Y') {
    layout.grey = true;
    family = "Y" + m + "A";
  } else if (!model.empty() && model[0] == 'R') {
    family = "R" + m + "G" + m + "B" + m + "A";
  } else {
    // CMYK, Lab, ...: no stored RGB to read, so let babl convert, to
    // sRGB-encoded values for integer data (decoded later) or linear for float.
    layout.read_format = babl_format(layout.integer ? "R'G'B'A float" : "RGBA float");
    return layout;
  }
  layout.read_format =
      babl_format_with_space((family + " float").c_str(), babl_format_get_space(format));
  return layout;
}

// Throws unless the file is safe to hand to its loader: its structure is whole
// where that needs checking. This comes before the loader is made, as a
// loader may read the header as soon as it has a path.
void require_whole(const StructureCheck& check, const fs::path& file) {
  require_within_limit(check.width, check.height, file);
  if (!check.damage.empty()) cannot_read(file, check.damage);
  if (check.width == 0 || check.height == 0) cannot_read(file, "the image has no pixels");
}

void require_sound_structure(FileFormat format, const fs::path& file) {
  if (const auto check = check_structure(format, file)) require_whole(*check, file);
}

// The format's own loader, not gegl:load: that one picks a loader from a
// registry that is empty until GEGL has initialised its operation classes,
// and falls back to gegl:text (a picture of an error message) and
// gegl:magick-load (an external ImageMagick) for files it has none for.
GeglNode* new_loader(GeglNode* graph, FileFormat format, const fs::path& file) {
  const char* operation = loader_operation(format);
  if (!gegl_has_operation(operation))
    cannot_read(file, std::string("this GEGL has no ") + format_name(format) + " loader (" +
                          operation + ")");
  return gegl_node_new_child(graph, "operation", operation, "path", file.c_str(), nullptr);
}

// The image's size, from the file's header before any pixel is decoded.
GeglRectangle checked_extent(GeglNode* load, const LogCapture& capture, const fs::path& file) {
  const GeglRectangle extent = gegl_node_get_bounding_box(load);
  if (extent.width > 0 && extent.height > 0)
    require_within_limit(extent.width, extent.height, file);
  throw_if_problem(capture, file);
  if (extent.width <= 0 || extent.height <= 0) cannot_read(file, "the image has no pixels");
  return extent;
}

BufferPtr render_to_buffer(GeglNode* graph, GeglNode* load) {
  GeglBuffer* buffer = nullptr;
  GeglNode* sink =
      gegl_node_new_child(graph, "operation", "gegl:buffer-sink", "buffer", &buffer, nullptr);
  gegl_node_link(load, sink);
  gegl_node_process(sink);
  return BufferPtr(buffer);
}

// Whether `format` stores straight (not premultiplied) grey or RGB samples,
// with or without alpha: samples read_as_stored can lay out itself.
bool is_plain_grey_or_rgb(const Babl* format) {
  const std::string model = babl_get_name(babl_format_get_model(format));
  const std::string m = trc_marker(model);
  const std::string grey = "Y" + m, rgb = "R" + m + "G" + m + "B" + m;
  return model == grey || model == grey + "A" || model == rgb || model == rgb + "A";
}

// Integer samples exactly as the loader stores them (babl copies, not
// converts), scaled by store_codes. babl's own integer-to-float conversion of
// 8-bit RGBA builds a lookup table of 2^24 colours the first time it runs
// (about 350 MB and seconds), and which conversion it runs is chosen by timing.
template <typename Sample>
void read_as_stored(GeglBuffer* buffer, const Babl* format, StoredPixels& stored) {
  const int components = babl_format_get_n_components(format);
  BulkVector<Sample> samples(stored.pixel_count() * components);
  gegl_buffer_get(buffer, gegl_buffer_get_extent(buffer), 1.0, format, samples.data(),
                  GEGL_AUTO_ROWSTRIDE, GEGL_ABYSS_NONE);
  store_codes(samples.data(), components, stored);
}

void read_values(GeglBuffer* buffer, StoredPixels& stored) {
  const Babl* format = gegl_buffer_get_format(buffer);
  stored.layout = layout_of(format);
  stored.values.resize(stored.pixel_count() * stored.stride());
  if (stored.layout.integer && is_plain_grey_or_rgb(format)) {
    if (stored.layout.type == "u8") return read_as_stored<std::uint8_t>(buffer, format, stored);
    if (stored.layout.type == "u16") return read_as_stored<std::uint16_t>(buffer, format, stored);
    return read_as_stored<std::uint32_t>(buffer, format, stored);
  }
  gegl_buffer_get(buffer, gegl_buffer_get_extent(buffer), 1.0, stored.layout.read_format,
                  stored.values.data(), GEGL_AUTO_ROWSTRIDE, GEGL_ABYSS_NONE);
}

}  // namespace

// code / top, the value of an integer sample: for 8 and 16 bits from a table
// of every code (the same floats as the division, several times faster).
template <typename Sample>
void store_codes(const Sample* samples, int components, StoredPixels& stored) {
  constexpr double top = std::numeric_limits<Sample>::max();
  std::vector<float> table;
  if constexpr (sizeof(Sample) <= 2) {
    for (std::size_t code = 0; code <= static_cast<std::size_t>(top); ++code)
      table.push_back(static_cast<float>(code / top));
    stored.layout.code_top = static_cast<unsigned>(top);
  }
  const auto scale = [&](Sample code) {
    if constexpr (sizeof(Sample) <= 2) return table[code];
    else return static_cast<float>(code / top);
  };
  const int stride = stored.stride();
  const int colours = stride - 1;  // the stored layout's last channel is alpha
  stored.values.resize(stored.pixel_count() * stride);
  for_each_index(stored.pixel_count(), [&](std::size_t i) {
    const Sample* in = samples + i * components;
    float* out = &stored.values[i * stride];
    for (int c = 0; c < colours; ++c) out[c] = scale(in[c]);
    out[colours] = stored.layout.alpha ? scale(in[components - 1]) : 1.0f;
  });
}

template void store_codes(const std::uint8_t*, int, StoredPixels&);
template void store_codes(const std::uint16_t*, int, StoredPixels&);
template void store_codes(const std::uint32_t*, int, StoredPixels&);

StoredPixels read_stored(const fs::path& file) {
  require_readable_file(file);
  StoredPixels stored;
  stored.format = detect_format(file);
  // Radiance, PNG and plain OpenEXR files by their own code or library,
  // without starting GEGL (png_file.hpp, radiance.hpp, read_openexr).
  if (stored.format == FileFormat::rgbe) return read_radiance(file);
  if (stored.format == FileFormat::exr)
    if (std::optional<StoredPixels> read = read_openexr(file)) return std::move(*read);
  if (stored.format == FileFormat::png) {  // the bytes checked are the bytes decoded
    const Bytes bytes = read_bytes(file);
    require_whole(check_png(bytes), file);
    return read_png(file, bytes);
  }
  require_sound_structure(stored.format, file);

  const GeglFileLock lock;
  LogCapture capture;
  NodePtr graph(gegl_node_new());
  GeglNode* load = new_loader(graph.get(), stored.format, file);
  const GeglRectangle extent = checked_extent(load, capture, file);

  BufferPtr buffer = render_to_buffer(graph.get(), load);
  throw_if_problem(capture, file);
  if (!buffer || gegl_buffer_get_extent(buffer.get())->width != extent.width ||
      gegl_buffer_get_extent(buffer.get())->height != extent.height)
    cannot_read(file, "the loader returned fewer pixels than the header promises");
  stored.width = extent.width;
  stored.height = extent.height;
  read_values(buffer.get(), stored);
  throw_if_problem(capture, file);
  return stored;
}

}  // namespace fur::cli::io
