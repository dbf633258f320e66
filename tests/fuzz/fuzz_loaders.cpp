// libFuzzer harnesses for the file loaders, one executable per TRAS_FUZZ_TARGET:
//   gain_file  runtime::parseGainFile (the rig's JSON gain-file loader, in memory)
//   model      config::loadModelString           design  config::loadDesignString
//   scenario   config::loadScenario              campaign  config::loadCampaignFile
//   controller config::loadControllerFile        identify  identify::loadIdentifyConfig
//   csv        config::readCsv                   excite    excite::loadExcitationSpec
// Any input must end in a value or a tras::InputError (runtime: a Status), never a crash, a
// sanitizer report, another exception or a huge allocation. File loaders read the input from a
// scratch copy of scenarios/ (so relative model/scenario/design paths of the seeds resolve).
// Build and run: see tests/fuzz/README.md.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "util/error.hpp"

#if TRAS_FUZZ_TARGET_gain_file
#include "runtime/gain_file.hpp"
#else
#include "config/campaign_file.hpp"
#include "config/controller_file.hpp"
#include "config/csv.hpp"
#include "config/design_file.hpp"
#include "config/model_file.hpp"
#include "config/scenario.hpp"
#if TRAS_FUZZ_TARGET_identify
#include "identify/identify_config.hpp"
#endif
#if TRAS_FUZZ_TARGET_excite
#include "excite/spec.hpp"
#endif
#endif

namespace fs = std::filesystem;

namespace {

#if !TRAS_FUZZ_TARGET_gain_file
/// A scratch tree mirroring scenarios/ by symlinks, with real folders where inputs are written.
const fs::path& scratch() {
  static const fs::path root = [] {
    const fs::path r = fs::temp_directory_path() / ("tras_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(r);
    fs::create_directories(r);
    const fs::path src = fs::path(TRAS_SOURCE_DIR) / "scenarios";
    for (const auto& e : fs::directory_iterator(src)) {
      const fs::path name = e.path().filename();
      if (e.is_directory()) {
        fs::create_directories(r / name);
        for (const auto& f : fs::directory_iterator(e.path()))
          fs::create_symlink(f.path(), r / name / f.path().filename());
      } else {
        fs::create_symlink(e.path(), r / name);
      }
    }
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(fs::temp_directory_path() / ("tras_fuzz_" + std::to_string(::getpid())), ec);
    });
    return r;
  }();
  return root;
}

[[maybe_unused]] std::string writeInput(const char* sub, const char* name, const std::uint8_t* d,
                                        std::size_t n) {
  const fs::path p = scratch() / sub / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(d), static_cast<std::streamsize>(n));
  return p.string();
}
#endif

void one(const std::uint8_t* d, std::size_t n) {
#if TRAS_FUZZ_TARGET_gain_file
  const std::string_view text(reinterpret_cast<const char*>(d), n);
  tras::runtime::LoadOptions o;
  volatile bool ok = tras::runtime::parseGainFile(text, o).status.ok;
  o.expected_Ts = 0.01;
  ok = tras::runtime::parseGainFile(text, o).status.ok;
  (void)ok;
#else
  const std::string text(reinterpret_cast<const char*>(d), n);
  try {
#if TRAS_FUZZ_TARGET_model
    (void)tras::config::loadModelString(text, writeInput("models", "fuzz_model.yaml", d, 0));
#elif TRAS_FUZZ_TARGET_design
    (void)tras::config::loadDesignString(text, (scratch() / "designs" / "fuzz.yaml").string());
#elif TRAS_FUZZ_TARGET_scenario
    (void)tras::config::loadScenario(writeInput(".", "fuzz_scenario.yaml", d, n));
#elif TRAS_FUZZ_TARGET_campaign
    (void)tras::config::loadCampaignFile(writeInput("campaigns", "fuzz_campaign.yaml", d, n));
#elif TRAS_FUZZ_TARGET_controller
    (void)tras::config::loadControllerFile(writeInput("controllers", "fuzz_ctl.yaml", d, n));
#elif TRAS_FUZZ_TARGET_identify
    (void)tras::identify::loadIdentifyConfig(writeInput("identify", "fuzz_identify.yaml", d, n));
#elif TRAS_FUZZ_TARGET_csv
    (void)tras::config::readCsv(writeInput("data", "fuzz.csv", d, n));
#elif TRAS_FUZZ_TARGET_excite
    (void)tras::excite::loadExcitationSpec(writeInput("excite", "fuzz_excite.yaml", d, n));
#endif
  } catch (const tras::InputError&) {
  }
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (1u << 20)) return 0;  // the loaders' inputs are small text files
  one(data, size);
  return 0;
}
