// save_exr and read_exr, with the OpenEXR library itself (not GEGL): float
// channels named Y, RGB or RGBA, written and read back exactly; and photos
// of such channels, or of luminance and chroma, read as stored (read_openexr).

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfRgbaFile.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "file_checks.hpp"
#include "stored_pixels.hpp"
#include "fur/error.hpp"
#include "image_io.hpp"
#include "fur/atomic_file.hpp"

namespace fur::cli {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> channel_names(int channels) {
  switch (channels) {
    case 1: return {"Y"};
    case 3: return {"R", "G", "B"};
    default: return {"R", "G", "B", "A"};
  }
}

// The channels read_exr takes from a file, in order: RGB(A) or else Y.
std::vector<std::string> channels_in(const Imf::ChannelList& channels) {
  auto has = [&](const char* name) { return channels.findChannel(name) != nullptr; };
  if (has("R") && has("G") && has("B")) return channel_names(has("A") ? 4 : 3);
  if (has("Y")) return channel_names(1);
  return {};
}

// `read()`, with OpenEXR's exceptions as errors naming the file.
template <typename Read>
auto reading(const fs::path& file, Read&& read) {
  try {
    return read();
  } catch (const fur::Error&) {
    throw;  // our own messages, already naming the file
  } catch (const std::exception& error) {
    io::cannot_read(file, error.what());
  }
}

// The data window's size, checked.
std::pair<int, int> window_size(const Imath::Box2i& window, const fs::path& file) {
  const std::int64_t width = std::int64_t(window.max.x) - window.min.x + 1;
  const std::int64_t height = std::int64_t(window.max.y) - window.min.y + 1;
  if (width <= 0 || height <= 0) io::cannot_read(file, "the image has no pixels");
  io::require_within_limit(width, height, file);
  return {int(width), int(height)};
}

void write_exr_file(const fs::path& temp, const fur::Image& image) {
  Imf::Header header(image.width, image.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  Imf::FrameBuffer frame;
  const std::size_t x_stride = sizeof(float) * image.channels;
  const std::size_t y_stride = x_stride * image.width;
  const auto names = channel_names(image.channels);
  // OpenEXR only reads the frame buffer while writing.
  char* base = reinterpret_cast<char*>(const_cast<float*>(image.pixels.data()));
  for (int c = 0; c < image.channels; ++c) {
    header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), x_stride, y_stride));
  }
  Imf::OutputFile out(temp.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(image.height);
}

}  // namespace

void save_exr(const fs::path& file, const fur::Image& image) {
  io::require_savable(image, file);
  AtomicFile temp(file);
  try {
    write_exr_file(temp.path(), image);
  } catch (const std::exception& error) {
    io::cannot_write(file, error.what());
  }
  temp.commit();
}

fur::Image read_exr(const fs::path& file) {
  io::require_readable_file(file);
  return reading(file, [&] {
    Imf::InputFile in(file.c_str());
    const Imath::Box2i window = in.header().dataWindow();
    const auto [width, height] = window_size(window, file);
    const auto names = channels_in(in.header().channels());
    if (names.empty()) io::cannot_read(file, "it has neither R, G, B nor Y channels");

    fur::Image image(width, height, static_cast<int>(names.size()));
    const std::size_t x_stride = sizeof(float) * image.channels;
    const std::size_t y_stride = x_stride * image.width;
    Imf::FrameBuffer frame;
    for (std::size_t c = 0; c < names.size(); ++c)
      frame.insert(names[c], Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + c, window,
                                              x_stride, y_stride));
    in.setFrameBuffer(frame);
    in.readPixels(window.min.y, window.max.y);
    return image;
  });
}

namespace io {
namespace {

// Luminance and chroma (Y, RY, BY, chroma subsampled; GEGL's exr-load
// corrupts memory on them) as RGB(A), through OpenEXR's RGBA interface,
// which converts them: half floats, as such files store.
StoredPixels read_luminance_chroma(const fs::path& file) {
  Imf::RgbaInputFile in(file.c_str());
  const Imath::Box2i window = in.dataWindow();
  const auto [width, height] = window_size(window, file);
  std::vector<Imf::Rgba> pixels(static_cast<std::size_t>(width) * height);
  in.setFrameBuffer(pixels.data() - window.min.x - static_cast<std::ptrdiff_t>(window.min.y) * width, 1, width);
  in.readPixels(window.min.y, window.max.y);
  StoredPixels stored;
  stored.width = width, stored.height = height, stored.format = FileFormat::exr;
  stored.layout.alpha = (in.channels() & Imf::WRITE_A) != 0;
  stored.layout.type = "half";
  stored.values.resize(stored.pixel_count() * 4);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const Imf::Rgba& p = pixels[i];
    stored.values[4 * i] = p.r, stored.values[4 * i + 1] = p.g, stored.values[4 * i + 2] = p.b;
    stored.values[4 * i + 3] = stored.layout.alpha ? float(p.a) : 1.0f;
  }
  return stored;
}

}  // namespace

std::optional<StoredPixels> read_openexr(const fs::path& file) {
  return reading(file, [&]() -> std::optional<StoredPixels> {
    Imf::InputFile in(file.c_str());
    const Imf::ChannelList& channels = in.header().channels();
    if (channels.findChannel("RY") || channels.findChannel("BY")) return read_luminance_chroma(file);
    // R, G, B or Y, then A if there is one.
    std::vector<std::string> names = channels_in(channels);
    if (names.size() == 1 && channels.findChannel("A")) names.push_back("A");  // channels_in gives RGB's A
    if (names.empty()) return std::nullopt;
    // Only these channels, all of one float type, none subsampled; others
    // (more layers, integers) are for GEGL's loader.
    const Imf::PixelType type = channels.findChannel(names[0])->type;
    if (type == Imf::UINT) return std::nullopt;
    for (auto c = channels.begin(); c != channels.end(); ++c)
      if (std::find(names.begin(), names.end(), c.name()) == names.end() || c.channel().type != type ||
          c.channel().xSampling != 1 || c.channel().ySampling != 1)
        return std::nullopt;

    const Imath::Box2i window = in.header().dataWindow();
    const auto [width, height] = window_size(window, file);
    StoredPixels stored;
    stored.width = width, stored.height = height, stored.format = FileFormat::exr;
    stored.layout.grey = names[0] == "Y";
    stored.layout.alpha = names.back() == "A";
    stored.layout.type = type == Imf::HALF ? "half" : "float";
    const int stride = stored.stride();
    stored.values.resize(stored.pixel_count() * stride);
    const std::size_t x_stride = sizeof(float) * stride, y_stride = x_stride * width;
    Imf::FrameBuffer frame;
    const std::vector<std::string> slots =
        stored.layout.grey ? std::vector<std::string>{"Y", "A"} : std::vector<std::string>{"R", "G", "B", "A"};
    for (std::size_t c = 0; c < slots.size(); ++c)  // a missing A reads as its fill, 1
      frame.insert(slots[c], Imf::Slice::Make(Imf::FLOAT, stored.values.data() + c, window, x_stride, y_stride,
                                              1, 1, slots[c] == "A" ? 1.0 : 0.0));
    in.setFrameBuffer(frame);
    in.readPixels(window.min.y, window.max.y);
    return stored;
  });
}

}  // namespace io

}  // namespace fur::cli
