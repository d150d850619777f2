#include "exported_layer.hpp"

#include "io/stored_pixels.hpp"

namespace fur::test {

ExportedLayer read_exported_layer(const std::filesystem::path& file) {
  const cli::io::StoredPixels stored = cli::io::read_stored(file);
  ExportedLayer layer;
  layer.width = stored.width;
  layer.height = stored.height;
  layer.channels = stored.stride();
  layer.has_alpha = stored.layout.alpha;
  layer.type = stored.layout.type;
  layer.values.assign(stored.values.begin(), stored.values.end());
  return layer;
}

}  // namespace fur::test
