#include "gegl_session.hpp"

#include <cstdlib>
#include <stdexcept>

#include "image_io.hpp"

namespace fur::cli {
namespace {

std::mutex session_mutex;
int session_depth = 0;
bool gegl_started = false;

std::mutex file_mutex;

// Starts GEGL the first time a file needs it (with session_mutex held): a
// job whose files GEGL does not read or write never pays for its start, which
// loads every one of its modules (0.35 s).
void start_gegl() {
  if (gegl_started) return;
  gegl_started = true;
  // babl keeps the conversions it has timed in a cache file and, at the next
  // start, rebuilds every one listed there before anything else: once it
  // holds "R'G'B'A u8 -> R'G'B'A float" (which reading an 8-bit RGBA file
  // adds), each later run spent 1.5-3 s and about 330 MB on it. The few
  // conversions used here cost the same without the cache. (The user may
  // still set BABL_INHIBIT_CACHE themselves; any value inhibits it.)
  setenv("BABL_INHIBIT_CACHE", "1", 0);
  gegl_init(nullptr, nullptr);
  // GEGL only decodes and encodes files here; the engine does the heavy work
  // on its own threads. So: no swap files (a null swap folder; the name
  // "RAM" means that only in GEGL_SWAP, as a property it is a folder that
  // GEGL creates in the working directory), no worker pool, no OpenCL.
  g_object_set(gegl_config(), "swap", static_cast<const char*>(nullptr), "threads", 1,
               "use-opencl", FALSE, nullptr);
}

}  // namespace

GeglSession::GeglSession() {
  std::lock_guard lock(session_mutex);
  ++session_depth;
}

GeglSession::~GeglSession() {
  std::lock_guard lock(session_mutex);
  if (--session_depth > 0 || !gegl_started) return;
  gegl_exit();
  gegl_started = false;
}

namespace io {

GeglFileLock::GeglFileLock() : lock_(file_mutex) {
  std::lock_guard lock(session_mutex);
  if (session_depth == 0)
    throw std::logic_error("fur::cli image I/O used without a GeglSession");
  start_gegl();
}

}  // namespace io
}  // namespace fur::cli
