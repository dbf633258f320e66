#pragma once
// Headless Chromium for the HTML tests (Debian `chromium`; setup.sh --test installs it): the
// executable found on the PATH and one run of it with stdout and stderr to files.
#include <cstdlib>
#include <filesystem>
#include <string>

namespace tras::report::test {

/// The first of chromium, chromium-browser, google-chrome on the PATH; "" if none.
inline std::string chromium() {
  for (const char* c : {"chromium", "chromium-browser", "google-chrome"}) {
    const std::string cmd = std::string("command -v ") + c + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return c;
  }
  return "";
}

/// Runs headless Chromium on `url` with extra arguments (profile in work/profile); stdout and
/// stderr to files; the exit status of the shell command.
inline int runChromium(const std::string& exe, const std::filesystem::path& work,
                       const std::string& args, const std::string& url,
                       const std::filesystem::path& out, const std::filesystem::path& err) {
  const std::string cmd =
      "timeout 90 " + exe +
      " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run"
      " --disable-extensions --hide-scrollbars --user-data-dir=" +
      (work / "profile").string() + " " + args + " '" + url + "' > '" + out.string() + "' 2> '" +
      err.string() + "'";
  return std::system(cmd.c_str());
}

}  // namespace tras::report::test
