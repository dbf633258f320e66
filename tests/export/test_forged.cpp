// Forged gain files are refused by recomputation: the loader judges every DILQRC block by the
// closed loop of the block's own design model (Ad, Bd, Cd, stored in the file) with its
// controller, integrator and observer, never by the stored analysis or verdict. A file with K
// negated and the checksum recomputed is refused whether its analysis is stale or removed;
// every exported file of the shipped controllers loads, its recomputed radius equal to the
// engine's analysis; `tras verify` (exporter::verify) refuses the forged file too.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>

#include "control/eig.hpp"
#include "export/formats.hpp"
#include "runtime/gain_file.hpp"
#include "runtime_c/tras_runtime.h"
#include "tests/export/export_test_util.hpp"

namespace {

namespace json = tras::runtime::json;
using tras::runtime::parseGainFile;

json::Value* member(json::Value& v, const std::string& key) {
  for (auto& m : v.object)
    if (m.first == key) return &m.second;
  return nullptr;
}

/// The exported file, changed by `edit`, re-signed (the checksum is public), as text.
std::string forged(const std::string& text, const std::function<void(json::Value&)>& edit) {
  json::ParseResult p = json::parse(text);
  EXPECT_TRUE(p.ok) << p.error;
  edit(p.value);
  member(*member(p.value, "checksum"), "value")->string = tras::runtime::gainChecksum(p.value);
  return json::canonical(p.value);
}

json::Value& block(json::Value& doc, std::size_t i) {
  return member(doc, "blocks")->array[i];
}
void negateK(json::Value& doc, std::size_t b) {
  for (auto& row : member(*member(block(doc, b), "K"), "value")->array)
    for (auto& x : row.array) x.number = -x.number;
}

const char* kDilqrc[] = {"dilqrc_paper", "dilqrc_paper_qi_explicit", "dilqrc_inteco_hover",
                         "dilqrc_coupled"};

TEST(ForgedGainFile, EveryExportedFileLoadsAndTheRecomputedRadiusIsTheEngines) {
  for (const char* name : kDilqrc) {
    SCOPED_TRACE(name);
    const auto gs = tras::test::gainSetOf(name, /*force=*/true);
    const auto r = parseGainFile(tras::exporter::toJson(gs));
    ASSERT_TRUE(r.status.ok) << r.status.message();
    ASSERT_EQ(r.file.blocks.size(), gs.analysis.size());
    for (std::size_t b = 0; b < r.file.blocks.size(); ++b) {
      const auto& blk = r.file.blocks[b];
      EXPECT_EQ(blk.Ad, gs.gains.blocks[b].Ad);  // bitwise through the file
      EXPECT_EQ(blk.Cd.size(), static_cast<std::size_t>(blk.ny * blk.nx));
      // The name of the loop the engine analysed is the block's.
      const auto& a = gs.analysis[b].name == blk.name ? gs.analysis[b] : gs.analysis[1 - b];
      const double rho = tras::runtime::closedLoopSpectralRadius(blk);
      // Eigen on the same matrix (the C routine's tras_dilqrc_closed_loop).
      tras_dilqrc_gains g;
      std::memset(&g, 0, sizeof g);
      g.nx = blk.nx, g.nu = blk.nu, g.ny = blk.ny, g.Ts = blk.Ts;
      const auto nx = static_cast<std::size_t>(blk.nx), nu = static_cast<std::size_t>(blk.nu),
                 ny = static_cast<std::size_t>(blk.ny);
      for (std::size_t i = 0; i < nx; ++i) {
        for (std::size_t j = 0; j < nx; ++j)
          g.Ad[i][j] = blk.Ad[i * nx + j], g.F[i][j] = blk.F[i * nx + j];
        for (std::size_t j = 0; j < nu; ++j)
          g.Bd[i][j] = blk.Bd[i * nu + j], g.Gu[i][j] = blk.Gu[i * nu + j];
        for (std::size_t j = 0; j < ny; ++j) g.Gy[i][j] = blk.Gy[i * ny + j];
      }
      for (std::size_t i = 0; i < ny; ++i)
        for (std::size_t j = 0; j < nx; ++j) g.Cd[i][j] = blk.Cd[i * nx + j];
      for (std::size_t i = 0; i < nu; ++i) {
        for (std::size_t j = 0; j < nx; ++j) g.K[i][j] = blk.K[i * nx + j];
        for (std::size_t j = 0; j < nu; ++j) g.Ke[i][j] = blk.Ke[i * nu + j];
        g.tracked[i] = blk.tracked[i];
      }
      double m[TRAS_EIG_MAX * TRAS_EIG_MAX];
      int n = 0;
      tras_dilqrc_closed_loop(&g, m, &n);
      const Eigen::MatrixXd M =
          Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(m, n,
                                                                                             n);
      const double rho_eigen = tras::control::eig(M).cwiseAbs().maxCoeff();
      // Reference: Eigen in long double on the same matrix (64-bit mantissa).
      using MatL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
      const MatL ML = M.cast<long double>();
      const double rho_long = static_cast<double>(
          Eigen::EigenSolver<MatL>(ML, false).eigenvalues().cwiseAbs().maxCoeff());
      std::printf(
          "[ forged ] %-26s %-10s rho: C %.15f, long double %.15f, Eigen double %.15f, "
          "engine analysis %.15f\n",
          name, blk.name.c_str(), rho, rho_long, rho_eigen, a.spectral_radius);
      EXPECT_NEAR(rho, rho_long, 1e-12);
      // The engine's stored analysis is Eigen in double without balancing: on the badly scaled
      // inteco and coupled loops (rotor states in rpm) it is off by ~1e-9 from the long-double
      // reference, the balanced C routine by ~1e-13 (measured; printed above).
      EXPECT_NEAR(rho, a.spectral_radius, 1e-8);
      EXPECT_LT(rho, 1.0);
    }
  }
}

TEST(ForgedGainFile, NegatedKResignedIsRefusedWithStaleOrRemovedAnalysis) {
  for (const char* name : kDilqrc) {
    SCOPED_TRACE(name);
    const std::string text = tras::exporter::toJson(tras::test::gainSetOf(name, true));
    const std::string block_name = std::string(name) == "dilqrc_coupled" ? "coupled" : "horizontal";
    // Stale: K negated, the stored analysis still the stable one, checksum recomputed.
    const std::string stale = forged(text, [](json::Value& d) { negateK(d, 0); });
    auto r = parseGainFile(stale);
    ASSERT_FALSE(r.status.ok);
    EXPECT_EQ(r.status.field, "blocks[0] (" + block_name + ")");
    EXPECT_NE(r.status.reason.find("recomputed from this file"), std::string::npos)
        << r.status.message();
    EXPECT_NE(r.status.reason.find("is unstable: spectral radius"), std::string::npos)
        << r.status.message();
    // Removed: no stored loops at all.
    const std::string removed = forged(text, [](json::Value& d) {
      negateK(d, 0);
      member(*member(d, "analysis"), "loops")->array.clear();
    });
    r = parseGainFile(removed);
    ASSERT_FALSE(r.status.ok);
    EXPECT_EQ(r.status.field, "blocks[0] (" + block_name + ")") << r.status.message();
    // A forged verdict does not help either: passed, forced, a threshold above 1.
    const std::string verdict = forged(text, [](json::Value& d) {
      negateK(d, 0);
      json::Value& s = *member(d, "safety");
      member(s, "forced")->boolean = true;
      member(s, "max_spectral_radius")->number = 1e6;
    });
    r = parseGainFile(verdict);
    ASSERT_FALSE(r.status.ok);
    EXPECT_NE(r.status.reason.find(">= 1"), std::string::npos) << r.status.message();
    // The untouched file without its analysis still loads: judged from its content.
    const std::string no_analysis = forged(
        text, [](json::Value& d) { member(*member(d, "analysis"), "loops")->array.clear(); });
    EXPECT_TRUE(parseGainFile(no_analysis).status.ok);
    // `tras verify` is the loader: it refuses the forged file and says why.
    const auto dir = tras::test::tempDir("gains_forged");
    tras::test::writeFile(dir / "forged.json", stale);
    const auto v = tras::exporter::verify((dir / "forged.json").string());
    EXPECT_FALSE(v.ok);
    EXPECT_NE(v.error.find("unstable"), std::string::npos) << v.error;
    std::filesystem::remove_all(dir);
  }
}

TEST(ForgedGainFile, DesignModelIsRequiredAndChecked) {
  const std::string text = tras::exporter::toJson(tras::test::gainSetOf("dilqrc_paper"));
  // Without Ad (an older or stripped file): refused, naming the field.
  const std::string no_ad = forged(text, [](json::Value& d) {
    auto& o = block(d, 1).object;
    for (std::size_t i = 0; i < o.size(); ++i)
      if (o[i].first == "Ad") o.erase(o.begin() + static_cast<long>(i));
  });
  auto r = parseGainFile(no_ad);
  ASSERT_FALSE(r.status.ok);
  EXPECT_EQ(r.status.field, "blocks[1].Ad");
  EXPECT_EQ(r.status.reason, "missing");
  // Cd of the wrong shape.
  const std::string bad_cd = forged(text, [](json::Value& d) {
    member(*member(block(d, 0), "Cd"), "value")->array[0].array.pop_back();
  });
  r = parseGainFile(bad_cd);
  ASSERT_FALSE(r.status.ok);
  EXPECT_EQ(r.status.field, "blocks[0].Cd.value[0]");
  // A design model made unstable enough (Ad scaled) that the same gains no longer hold it.
  const std::string scaled = forged(text, [](json::Value& d) {
    for (auto& row : member(*member(block(d, 1), "Ad"), "value")->array)
      for (auto& x : row.array) x.number *= 3;
  });
  r = parseGainFile(scaled);
  ASSERT_FALSE(r.status.ok);
  EXPECT_EQ(r.status.field, "blocks[1] (vertical)");
}

TEST(ForgedGainFile, TheFilesOwnThresholdHoldsUnlessForced) {
  const auto gs = tras::test::gainSetOf("dilqrc_paper");
  const std::string text = tras::exporter::toJson(gs);
  const double rho = std::max(gs.analysis[0].spectral_radius, gs.analysis[1].spectral_radius);
  const std::string tight = forged(text, [&](json::Value& d) {
    member(*member(d, "safety"), "max_spectral_radius")->number = rho - 1e-6;
  });
  auto r = parseGainFile(tight);
  ASSERT_FALSE(r.status.ok);
  EXPECT_NE(r.status.reason.find("not below safety.max_spectral_radius"), std::string::npos)
      << r.status.message();
  const std::string forced = forged(tight, [&](json::Value& d) {
    json::Value& s = *member(d, "safety");
    member(s, "forced")->boolean = true;
  });
  EXPECT_TRUE(parseGainFile(forced).status.ok);
  const std::string missing = forged(text, [&](json::Value& d) {
    auto& o = member(d, "safety")->object;
    for (std::size_t i = 0; i < o.size(); ++i)
      if (o[i].first == "max_spectral_radius") o.erase(o.begin() + static_cast<long>(i));
  });
  r = parseGainFile(missing);
  ASSERT_FALSE(r.status.ok);
  EXPECT_EQ(r.status.field, "safety.max_spectral_radius");
}

// A derived file (.h, .m) generated consistently from forged gains (its variables_sha256
// matches) and without the JSON next to it is still refused: verify recomputes the closed loop
// from the design model the file carries.
TEST(ForgedGainFile, VerifyRecomputesDerivedFilesToo) {
  auto gs = tras::test::gainSetOf("dilqrc_paper");
  const auto dir = tras::test::tempDir("gains_forged_derived");
  tras::test::writeFile(dir / "ok.h", tras::exporter::toCHeader(gs));
  EXPECT_TRUE(tras::exporter::verify((dir / "ok.h").string()).ok);
  for (double& k : gs.gains.blocks[1].K) k = -k;
  tras::test::writeFile(dir / "forged.h", tras::exporter::toCHeader(gs));
  tras::test::writeFile(dir / "forged.m", tras::exporter::toMScript(gs));
  for (const char* f : {"forged.h", "forged.m"}) {
    const auto v = tras::exporter::verify((dir / f).string());
    EXPECT_FALSE(v.ok) << f;
    EXPECT_NE(v.error.find("vertical: the closed loop recomputed"), std::string::npos) << v.error;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
