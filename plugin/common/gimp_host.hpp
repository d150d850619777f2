#pragma once
// What the hosts of both GIMPs do alike: libgimp 2.10 and libgimp 3 share
// the progress bar's calls and the user's GIMP folder. Header-only, so that
// each plug-in compiles it against its own libgimp; the library built from
// this folder stays free of libgimp.

#include <libgimp/gimp.h>

#include <filesystem>
#include <string>

#include "host.hpp"

namespace fur::plugin {

class GimpHost : public Host {
 public:
  void progress_start(const std::string& text) override { gimp_progress_init(text.c_str()); }
  void progress_text(const std::string& text) override { gimp_progress_set_text(text.c_str()); }
  void progress_update(double fraction) override { gimp_progress_update(fraction); }
  void progress_end() override { gimp_progress_end(); }
  std::filesystem::path gimp_directory() const override { return ::gimp_directory(); }
};

}  // namespace fur::plugin
