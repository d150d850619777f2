#pragma once
// The real GIMP driven by Script-Fu batch commands, with a profile of its own
// that finds the plug-in under test. The same tests drive GIMP 2.10 and GIMP
// 3: FUR_GIMP_MAJOR (2 or 3, set by the build from the libgimp found) picks
// the programs, and the helpers file (fur_test.scm, fur_test3.scm) gives
// each GIMP's PDB the same Script-Fu functions.
//
// GIMP exits 0 even when a batch command fails, so tests read what the
// commands report: fur_test.scm's fur-test-report writes "fur-test: KEY=VALUE"
// lines into the log, and the log holds GIMP's error messages.

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "gimp_process.hpp"
#include "sample_files.hpp"

namespace fur::test {

// A temporary GIMP profile (HOME, XDG_CONFIG_HOME) whose gimprc adds a plug-in
// folder holding fur/fur, a link to the plug-in under test (FUR_PLUGIN).
// Made once for the test program: GIMP's first start in a profile is slow.
class GimpProfile {
 public:
  GimpProfile();
  const std::filesystem::path& root() const { return dir_.path(); }
  // The environment GIMP runs in: the profile, the presets (FUR_PRESETS), the C locale.
  Environment environment() const;
  const std::filesystem::path& plugin() const { return plugin_; }
  std::filesystem::path gimprc() const { return root() / "gimprc"; }
  // Where GIMP 3 keeps `procedure`'s last values (libgimp 3.0 names the file
  // after the config type of a run, "GimpProcedureConfigRun-<procedure>").
  std::filesystem::path last_values3(const std::string& procedure) const {
    return root() / "config" / "GIMP" / "3.0" / "plug-in-settings" /
           ("GimpProcedureConfigRun-" + procedure + ".last");
  }

 private:
  ScratchDir dir_;
  std::filesystem::path plugin_;
};

GimpProfile& gimp_profile();

// The GIMP under test.
struct GimpVersion {
  int major;             // 2 or 3
  const char* console;   // gimp-console-2.10
  const char* gui;       // gimp-2.10, with its interface
};
const GimpVersion& gimp_version();

struct GimpRun {
  int exit_code = -1;
  std::string log;
  std::map<std::string, std::string> facts;  // from fur-test-report

  bool has(const std::string& key) const { return facts.count(key) > 0; }
  // The fact's value; "" when the batch never reported it.
  std::string fact(const std::string& key) const;
  int number(const std::string& key) const;
};

// A Script-Fu command that first loads fur_test.scm's helpers.
std::string with_helpers(const std::string& body);

// The facts and the log of a finished GIMP.
GimpRun gimp_run_of(int exit_code, const std::string& log);

// Runs the console GIMP (-i -d -f) with each of `commands` (given
// with_helpers), then quits.
GimpRun run_gimp_batch(const std::vector<std::string>& commands,
                       std::chrono::seconds limit = std::chrono::seconds(240));

// The arguments for gimp or gimp-console: the profile's gimprc, Script-Fu as
// the batch interpreter, the batch commands, then quit.
std::vector<std::string> batch_arguments(const std::vector<std::string>& commands);

// The arguments of a console GIMP that runs `commands`: no interface, data or fonts.
std::vector<std::string> console_arguments(const std::vector<std::string>& commands);

// Whether the log says `procedure` failed with a message that starts with `message`.
bool failed_with(const std::string& log, const std::string& procedure, const std::string& message);

// A Script-Fu string literal.
std::string scheme_string(const std::string& text);

}  // namespace fur::test
