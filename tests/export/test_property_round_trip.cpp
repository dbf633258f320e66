// Property tests of the gain-file formats (issue 18) over many valid gain sets: perturbations of
// the shipped controllers (Q, R, observer factor, Kb, saturation, description text; 12 per
// DILQRC controller, 6 for the CCPIDC, fixed seed). Each set is written as JSON, .m, .h and .mat
// and read back: the runtime loader's blocks and the canonical document equal the in-memory ones
// bit for bit (JSON), and so do the variables of the .m, .h and .mat (the text formats print the
// shortest round-trip form of every double, so no tolerance is needed: 0 ULP); verify passes on
// all four. Truncations are refused: of the JSON every cut point for the first (shipped) set of
// each controller and 61 deterministic cut points (a fixed-seed sample plus the last 8 bytes)
// for the others; of the .mat the 61 deterministic cut points of every set (every cut point of
// the shipped paper .mat: test_mat_reader.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "config/controller_file.hpp"
#include "export/formats.hpp"
#include "runtime/gain_file.hpp"
#include "runtime/json.hpp"
#include "tests/export/export_test_util.hpp"
#include "util/error.hpp"

namespace {

namespace fs = std::filesystem;
using tras::exporter::GainSet;
using tras::exporter::Variable;

/// A 64-bit LCG (fixed seed per test: the samples are the same on every machine).
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return s >> 11;
  }
  double uniform(double a, double b) { return a + (b - a) * (next() / 9007199254740992.0); }
  double logUniform(double a, double b) {
    return std::pow(10.0, uniform(std::log10(a), std::log10(b)));
  }
};

/// A description with the characters the text formats must quote or keep in comments.
std::string oddText(Rng& r) {
  static const char* parts[] = {
      "plain",       "quote ' and \"", "back\\slash", "percent % 100",    "*/ end of comment",
      "line\nbreak", "tab\there",      "µ unicode °", "semicolon; x = 1", "// slashes"};
  std::string s;
  for (int i = 0; i < 3; ++i) s += std::string(parts[r.next() % 10]) + " ";
  return s;
}

/// A perturbed copy of the shipped controller `name`; always a valid, stable design.
tras::config::ControllerFile perturbed(const std::string& name, Rng& r, bool identity) {
  auto c = tras::config::loadControllerFile(tras::test::controllerPath(name));
  if (identity) return c;
  c.description = oddText(r);
  if (c.kind == tras::config::ControllerFile::Kind::Ccpidc) {
    for (auto* t : {&c.ccpidc.h_to_uh, &c.ccpidc.v_to_uv, &c.ccpidc.v_to_uh}) {
      t->kp *= r.uniform(0.8, 1.2);
      t->ki *= r.uniform(0.8, 1.2);
      t->kd *= r.uniform(0.8, 1.2);
    }
    return c;
  }
  auto& d = c.dilqrc;
  d.Kb_h = r.uniform(0.2, 5), d.Kb_v = r.uniform(0.2, 5);
  if (d.design.coupled) {
    d.Kb_v = d.Kb_h;  // the coupled block has one Kb
    auto& s = d.design.coupled->spec;
    for (int i = 0; i < s.Q.rows(); ++i) s.Q(i, i) *= r.logUniform(0.1, 10);
    for (int i = 0; i < s.R.rows(); ++i) s.R(i, i) *= r.logUniform(0.1, 10);
  } else {
    for (auto& p : d.design.planes) {
      for (int i = 0; i < p.spec.Q.rows(); ++i) p.spec.Q(i, i) *= r.logUniform(0.1, 10);
      p.spec.R *= r.logUniform(0.1, 10);
      if (p.spec.observer.kind == tras::control::ObserverSpec::Kind::Factor)
        p.spec.observer.factor *= r.uniform(0.8, 1.25);
    }
  }
  for (int j = 0; j < 2; ++j) d.u_min[j] = r.uniform(-1, -0.6), d.u_max[j] = r.uniform(0.6, 1);
  return c;
}

GainSet gainSet(const tras::config::ControllerFile& c) {
  tras::exporter::ExportOptions o;
  o.force = true;  // margins may miss the thresholds; the loop stays stable (checked below)
  o.created_utc = "2026-01-01T00:00:00Z";
  if (c.kind == tras::config::ControllerFile::Kind::Ccpidc)
    o.ccpidc_model = std::string(TRAS_SOURCE_DIR) + "/scenarios/models/inteco.yaml";
  return tras::exporter::fromControllerFile(c, o);
}

void expectSameBlocks(const tras::runtime::GainFile& a, const tras::runtime::GainFile& b,
                      const std::string& what) {
  ASSERT_EQ(a.blocks.size(), b.blocks.size()) << what;
  EXPECT_EQ(a.Ts, b.Ts) << what;
  EXPECT_EQ(a.controller, b.controller) << what;
  EXPECT_EQ(a.structure, b.structure) << what;
  EXPECT_EQ(a.description, b.description) << what;
  for (std::size_t i = 0; i < a.blocks.size(); ++i) {
    const auto &x = a.blocks[i], &y = b.blocks[i];
    EXPECT_EQ(x.name, y.name) << what;
    EXPECT_EQ(x.K, y.K) << what << " " << x.name;
    EXPECT_EQ(x.Ke, y.Ke) << what << " " << x.name;
    EXPECT_EQ(x.F, y.F) << what << " " << x.name;
    EXPECT_EQ(x.Gu, y.Gu) << what << " " << x.name;
    EXPECT_EQ(x.Gy, y.Gy) << what << " " << x.name;
    EXPECT_EQ(x.u0, y.u0) << what << " " << x.name;
    EXPECT_EQ(x.y0, y.y0) << what << " " << x.name;
    EXPECT_EQ(x.x0, y.x0) << what << " " << x.name;
    EXPECT_EQ(x.u_min, y.u_min) << what << " " << x.name;
    EXPECT_EQ(x.u_max, y.u_max) << what << " " << x.name;
    EXPECT_EQ(x.tracked, y.tracked) << what << " " << x.name;
    EXPECT_EQ(x.Kb, y.Kb) << what << " " << x.name;
    EXPECT_EQ(x.Ad, y.Ad) << what << " " << x.name;
    EXPECT_EQ(x.Bd, y.Bd) << what << " " << x.name;
    EXPECT_EQ(x.Cd, y.Cd) << what << " " << x.name;
  }
  const auto &p = a.ccpidc, &q = b.ccpidc;
  for (auto [s, t] : {std::pair{&p.h_to_uh, &q.h_to_uh},
                      {&p.v_to_uv, &q.v_to_uv},
                      {&p.h_to_uv, &q.h_to_uv},
                      {&p.v_to_uh, &q.v_to_uh}}) {
    EXPECT_EQ(s->kp, t->kp) << what;
    EXPECT_EQ(s->ki, t->ki) << what;
    EXPECT_EQ(s->kd, t->kd) << what;
    EXPECT_EQ(s->tf, t->tf) << what;
  }
}

void expectSameVariables(const std::vector<Variable>& a, const std::vector<Variable>& b,
                         const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name) << what;
    EXPECT_EQ(a[i].rows, b[i].rows) << what << " " << a[i].name;
    EXPECT_EQ(a[i].cols, b[i].cols) << what << " " << a[i].name;
    EXPECT_EQ(a[i].is_text, b[i].is_text) << what << " " << a[i].name;
    EXPECT_EQ(a[i].text, b[i].text) << what << " " << a[i].name;
    ASSERT_EQ(a[i].values.size(), b[i].values.size()) << what << " " << a[i].name;
    for (std::size_t k = 0; k < a[i].values.size(); ++k)  // bit for bit (also -0 and +0)
      EXPECT_EQ(std::signbit(a[i].values[k]), std::signbit(b[i].values[k]))
          << what << " " << a[i].name << "[" << k << "]";
    EXPECT_EQ(a[i].values, b[i].values) << what << " " << a[i].name;
  }
}

/// Cut points of a file of n bytes: all (full) or 53 from the generator plus the last 8.
std::vector<std::size_t> cutPoints(std::size_t n, bool full, Rng& r) {
  std::vector<std::size_t> v;
  if (full) {
    for (std::size_t k = 0; k < n; ++k) v.push_back(k);
    return v;
  }
  for (int i = 0; i < 53; ++i) v.push_back(r.next() % n);
  for (std::size_t k = n > 8 ? n - 8 : 0; k < n; ++k) v.push_back(k);
  return v;
}

struct Counts {
  int sets = 0, json_cuts = 0, mat_cuts = 0, redrawn = 0;
};

void checkSet(const GainSet& gs, const fs::path& dir, bool full_cuts, Rng& r, Counts& n,
              const std::string& what) {
  const double Ts = gs.gains.Ts;
  const std::string json = tras::exporter::toJson(gs);
  tras::test::writeFile(dir / "g.json", json);
  tras::test::writeFile(dir / "g.m", tras::exporter::toMScript(gs));
  tras::test::writeFile(dir / "g.h", tras::exporter::toCHeader(gs));
  tras::exporter::writeMat(gs, (dir / "g.mat").string());

  // JSON: the loader's content equals the set's, and the document reads back to the same
  // canonical form (checksum included).
  const auto loaded = tras::runtime::parseGainFile(json, {.expected_Ts = Ts});
  ASSERT_TRUE(loaded.status.ok) << what << ": " << loaded.status.message();
  expectSameBlocks(gs.gains, loaded.file, what + " json");
  EXPECT_EQ(tras::runtime::json::canonical(loaded.file.document),
            tras::runtime::json::canonical(tras::exporter::toDocument(gs)))
      << what;
  const std::string cs = loaded.file.checksum;

  // .m, .h, .mat: the variables read back equal the in-memory ones.
  expectSameVariables(tras::exporter::readVariables((dir / "g.m").string()),
                      tras::exporter::fileVariables(gs, cs), what + " m");
  expectSameVariables(tras::exporter::readVariables((dir / "g.mat").string()),
                      tras::exporter::fileVariables(gs, cs), what + " mat");
  expectSameVariables(tras::exporter::readVariables((dir / "g.h").string()),
                      tras::exporter::variables(gs.gains, cs), what + " h");
  for (const char* ext : {"json", "m", "h", "mat"}) {
    const auto v = tras::exporter::verify((dir / (std::string("g.") + ext)).string(), Ts);
    EXPECT_TRUE(v.ok) << what << " " << ext << ": " << v.error;
  }

  // Truncations of the JSON: refused, except a cut that only drops trailing white space (the
  // same document).
  const std::size_t last = json.find_last_not_of(" \n\r\t");
  for (std::size_t k : cutPoints(json.size(), full_cuts, r)) {
    const auto t = tras::runtime::parseGainFile(std::string_view(json).substr(0, k));
    if (k > last) {
      EXPECT_TRUE(t.status.ok) << what << " cut " << k << ": " << t.status.message();
    } else {
      EXPECT_FALSE(t.status.ok) << what << ": the JSON cut at byte " << k << " was accepted";
      ++n.json_cuts;
    }
  }
  // Truncations of the .mat (alone in its folder: no JSON next to it to compare with).
  const std::string mat = tras::test::readFile(dir / "g.mat");
  const fs::path cut = dir / "cut" / "g.mat";
  fs::create_directories(cut.parent_path());
  for (std::size_t k : cutPoints(mat.size(), false, r)) {
    tras::test::writeFile(cut, mat.substr(0, k));
    const auto v = tras::exporter::verify(cut.string(), Ts);
    EXPECT_FALSE(v.ok) << what << ": the .mat cut at byte " << k << " was accepted";
    ++n.mat_cuts;
  }
  ++n.sets;
}

TEST(GainFileProperty, EveryValidSetRoundTripsAndEveryTruncationIsRefused) {
  const fs::path dir = tras::test::tempDir("gains_property");
  Rng r{20261215};
  Counts n;
  const struct {
    const char* name;
    int samples;
  } controllers[] = {{"dilqrc_paper", 12},
                     {"dilqrc_paper_qi_explicit", 12},
                     {"dilqrc_inteco_hover", 12},
                     {"dilqrc_coupled", 12},
                     {"ccpidc_manual", 6}};
  for (const auto& c : controllers)
    for (int i = 0; i < c.samples; ++i) {
      const std::string what = std::string(c.name) + " #" + std::to_string(i);
      // A draw the builder refuses (an unstable sampled design: the coupled LQI with some
      // weights) is drawn again; the refusals are counted.
      GainSet gs;
      for (int attempt = 0;; ++attempt) {
        ASSERT_LT(attempt, 20) << what;
        try {
          gs = gainSet(perturbed(c.name, r, i == 0));
          break;
        } catch (const tras::InputError& e) {
          ASSERT_NE(i, 0) << what << ": the shipped controller is refused: " << e.what();
          ++n.redrawn;
        }
      }
      checkSet(gs, dir, i == 0, r, n, what);
      if (testing::Test::HasFatalFailure()) return;
    }
  EXPECT_EQ(n.sets, 54);
  std::printf(
      "  %d gain sets round-tripped in 4 formats (%d draws refused by the builder, redrawn); %d "
      "JSON and %d .mat truncations refused\n",
      n.sets, n.redrawn, n.json_cuts, n.mat_cuts);
  fs::remove_all(dir);
}

}  // namespace
