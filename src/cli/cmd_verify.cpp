// `tras verify GAIN_FILE`: validates an exported gain file (.json with the rig runtime's loader;
// .mat, .m, .h by their variables checksum and against the .json next to them) and prints a
// summary. Exit 0 when accepted, 2 when refused (with the reason).
#include <cstdio>

#include "cli/commands.hpp"
#include "export/formats.hpp"

namespace tras::cli {
namespace {

struct Options {
  std::string file;
  double Ts = 0;
};

int runVerify(const Options& o) {
  const exporter::Verification v = exporter::verify(o.file, o.Ts);
  if (!v.ok) {
    std::fprintf(stderr, "refused: %s\n", v.error.c_str());
    return 2;
  }
  std::printf("accepted: %s\n%s", o.file.c_str(), v.summary.c_str());
  return 0;
}

}  // namespace

void addVerifyCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand(
      "verify",
      "Validate an exported gain file (.json, .mat, .m, .h) and print a summary.\n"
      "JSON: exactly as the rig runtime loads it (schema version, checksum, finite values,\n"
      "dimensions, limits, sample time); .mat/.m/.h: their variables checksum, finite values and\n"
      "limits, and identity with the .json of the same name next to them.");
  c->footer("Exit codes: 0 accepted, 2 refused (the reason names the field).");
  c->add_option("file", o->file, "gain file (.json, .mat, .m, .h)")->required();
  c->add_option("--Ts", o->Ts, "the rig's sample time in s: the file must match it");
  c->callback([o, &run] { run = [o] { return runVerify(*o); }; });
}

}  // namespace tras::cli
