// Mutated files never grow `tras` beyond a bound (issue 18: a 2.2 KB gain .mat declaring
// 1 x 1.9e9 grew `verify` to 15.8 GB; a 758-byte data .mat made matio ask for ~103 GB). Every
// command runs under a 2 GiB address-space limit (limited_run.hpp) on deterministic mutations
// (fixed seed) of an exported gain .mat and .json (`tras verify`; the JSON's forged contents
// re-signed) and of the rig-log fixture
// rig_real_layout.mat (`tras identify`, a two-iteration fit): each size field of the first
// variables set to absurd values, and random byte flips. Every run must end with exit 0 (the
// mutation left a valid file) or 2 (refused with a message), never an internal error, a
// bad_alloc or a signal.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "runtime/gain_file.hpp"
#include "runtime/json.hpp"
#include "tests/cli/limited_run.hpp"
#include "util/file.hpp"

namespace fs = std::filesystem;

namespace {

namespace json = tras::runtime::json;
const std::string kSrc = TRAS_SOURCE_DIR;

json::Value* member(json::Value& v, const std::string& key) {
  for (auto& m : v.object)
    if (m.first == key) return &m.second;
  ADD_FAILURE() << "no member " << key;
  static json::Value none;
  return &none;
}

struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return s >> 33;
  }
};

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("tras_membound_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void writeBytes(const fs::path& p, const std::string& b) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << b;
}

/// Mutations of `good`: the 32-bit words at every 4-byte offset in [from, to) set to each of
/// the absurd sizes, then `flips` copies with 1-4 random bytes changed.
std::vector<std::string> mutations(const std::string& good, std::size_t from, std::size_t to,
                                   int flips, Rng& r) {
  std::vector<std::string> v;
  for (std::size_t at = from; at + 4 <= std::min(to, good.size()); at += 4)
    for (std::uint32_t big : {0x7fffffffu, 0xffffffffu, 1900000000u}) {
      std::string b = good;
      std::memcpy(b.data() + at, &big, 4);
      v.push_back(b);
    }
  for (int i = 0; i < flips; ++i) {
    std::string b = good;
    const int n = 1 + static_cast<int>(r.next() % 4);
    for (int k = 0; k < n; ++k) b[r.next() % b.size()] = static_cast<char>(r.next() & 0xff);
    v.push_back(b);
  }
  return v;
}

struct Tally {
  int accepted = 0, refused = 0;
};

/// Runs `args` on each mutation written to `file`; asserts exit 0 or 2 with no internal error.
Tally runAll(const std::vector<std::string>& inputs, const fs::path& file, const std::string& args,
             const std::string& what) {
  Tally t;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    writeBytes(file, inputs[i]);
    std::string err;
    const int rc = tras::test::runTrasLimited(args, err);
    const bool clean = (rc == 0 || rc == 2) && err.find("internal error") == std::string::npos &&
                       err.find("bad_alloc") == std::string::npos;
    EXPECT_TRUE(clean) << what << " mutation " << i << ": exit " << rc << ", stderr: " << err;
    if (!clean) {
      const fs::path keep =
          file.parent_path() / ("failed_" + std::to_string(i) + file.extension().string());
      writeBytes(keep, inputs[i]);
      ADD_FAILURE() << "kept as " << keep;
    }
    (rc == 0 ? t.accepted : t.refused) += 1;
  }
  return t;
}

}  // namespace

TEST(MemoryBound, MutatedGainFilesAreRefusedWithinTheAddressLimit) {
  const fs::path d = tempDir("gains");
  std::string err;
  ASSERT_EQ(tras::test::runTrasLimited("export " + kSrc +
                                           "/scenarios/controllers/dilqrc_paper.yaml --format "
                                           "json,mat --name g --out " +
                                           (d / "good").string(),
                                       err),
            0)
      << err;
  Rng r{18};
  const std::string mat = tras::util::readFile((d / "good" / "g.mat").string());
  // The first variables' tags, flags, dims and name elements (after the 128-byte header).
  const auto mat_inputs = mutations(mat, 128, 128 + 96, 24, r);
  fs::create_directories(d / "m");
  const Tally tm =
      runAll(mat_inputs, d / "m" / "g.mat", "verify " + (d / "m" / "g.mat").string(), "gain .mat");
  // Accepted: words the reader need not read (a full array's nzmax, name padding), the
  // variables then read back unchanged and the checksum passes.
  EXPECT_GE(tm.refused, static_cast<int>(mat_inputs.size()) * 4 / 5);

  // JSON, re-signed (the checksum is public, so forged content reaches every check): block
  // sizes and the sample time become absurd, a gain matrix gets 10^5 rows; then unsigned
  // damage: deep nesting, an unterminated 1 MB string, random bytes.
  const std::string json = tras::util::readFile((d / "good" / "g.json").string());
  std::vector<std::string> json_inputs;
  const auto forged = [&](const std::function<void(json::Value&)>& edit) {
    json::ParseResult p = json::parse(json);
    EXPECT_TRUE(p.ok) << p.error;
    edit(p.value);
    member(*member(p.value, "checksum"), "value")->string = tras::runtime::gainChecksum(p.value);
    json_inputs.push_back(json::canonical(p.value));
  };
  for (const char* key : {"nx", "nu", "ny"})
    for (double big : {1.9e9, 1e308, -1.0, 9007199254740993.0})
      forged([&](json::Value& doc) { member(member(doc, "blocks")->array[0], key)->number = big; });
  for (double ts : {1e-300, 1e300})
    forged([&](json::Value& doc) { member(*member(doc, "Ts"), "value")->number = ts; });
  forged([&](json::Value& doc) {
    auto& rows = member(*member(member(doc, "blocks")->array[0], "K"), "value")->array;
    rows.resize(100000, rows.front());
  });
  json_inputs.push_back(json + std::string(1 << 16, '['));                 // deep nesting
  json_inputs.push_back("[" + std::string(1 << 20, '[') + "]");            // 1 MB of nesting
  json_inputs.push_back("{\"a\": \"" + std::string(1 << 20, 'x') + "\"");  // unterminated string
  for (int i = 0; i < 16; ++i) {
    std::string b = json;
    for (int k = 0; k < 3; ++k) b[r.next() % b.size()] = static_cast<char>(r.next() & 0xff);
    json_inputs.push_back(b);
  }
  fs::create_directories(d / "j");
  const Tally tj = runAll(json_inputs, d / "j" / "g.json",
                          "verify " + (d / "j" / "g.json").string(), "gain .json");
  EXPECT_EQ(tj.accepted, 0);  // every change breaks the content, the checksum or the syntax
  std::printf(
      "  gain .mat: %zu mutations (%d refused, %d accepted); gain .json: %zu (%d refused)\n",
      mat_inputs.size(), tm.refused, tm.accepted, json_inputs.size(), tj.refused);
  fs::remove_all(d.parent_path());
}

TEST(MemoryBound, MutatedRigLogsAreRefusedOrReadWithinTheAddressLimit) {
  const fs::path d = tempDir("identify");
  {
    std::ofstream c(d / "mat.yaml");
    c << "format: tras-identify/1\nname: mat\nmodel: " << kSrc
      << "/scenarios/models/inteco.yaml\ndata:\n  estimation:\n    file: "
      << (d / "log.mat").string()
      << "\n    mapping:\n"
         "      u_h: {var: rt_inputs, signal: 1, column: 1}\n"
         "      u_v: {var: rt_inputs, signal: 1, column: 2}\n"
         "      alpha_h: {var: rt_angles, signal: 1}\n"
         "      alpha_v: {var: rt_angles, signal: 2}\n"
         "      w_h: {var: rt_speeds, signal: 1}\n"
         "      w_v: {var: rt_speeds, signal: 2}\n"
         "dynamic:\n  free: {k_fv: {min: 0, max: 1}}\n  outputs: {alpha_v: 1}\n"
         "  segment_s: 0.1\n  max_iterations: 2\n  covariance: false\n";
  }
  const std::string log =
      tras::util::readFile(kSrc + "/tests/identify/fixtures/rig_real_layout.mat");
  Rng r{758};
  const auto inputs = mutations(log, 128, 128 + 96, 20, r);
  const std::string args = "identify " + (d / "mat.yaml").string() +
                           " --quiet --no-report --force --out " + (d / "out").string();
  const Tally t = runAll(inputs, d / "log.mat", args, "rig log .mat");
  EXPECT_GE(t.refused, static_cast<int>(inputs.size()) / 2);
  std::printf("  rig log .mat: %zu mutations, %d refused, %d read and fitted\n", inputs.size(),
              t.refused, t.accepted);
  fs::remove_all(d.parent_path());
}
