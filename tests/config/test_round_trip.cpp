// Readers and writers side by side: every shipped design and controller file, written back from
// its values (config::designFileYaml, config::writeControllerFile), loads to the same values —
// exactly, since numbers are written with 17 significant digits.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "config/controller_file.hpp"
#include "config/design_file.hpp"
#include "engine/design_plant.hpp"

namespace fs = std::filesystem;
using namespace tras;

namespace {
const std::string kSrc = TRAS_SOURCE_DIR;

fs::path tmp() {
  static const fs::path d = [] {
    const fs::path p = fs::temp_directory_path() / ("tras_round_trip_" + std::to_string(getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

void expectSameObserver(const control::ObserverSpec& a, const control::ObserverSpec& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.factor, b.factor);
  EXPECT_EQ(a.poles, b.poles);
  EXPECT_EQ(a.Qn, b.Qn);
  EXPECT_EQ(a.Rn, b.Rn);
}

void expectSamePlant(const config::PlantSource& a, const config::PlantSource& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.printed, b.printed);
  EXPECT_EQ(fs::weakly_canonical(a.model_file.empty() ? "." : a.model_file),
            fs::weakly_canonical(b.model_file.empty() ? "." : b.model_file));
  EXPECT_EQ(a.trim, b.trim);
  EXPECT_EQ(a.speed, b.speed);
}

void expectSameDesign(const config::DesignFile& a, const config::DesignFile& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  ASSERT_EQ(a.planes.size(), b.planes.size());
  for (std::size_t p = 0; p < a.planes.size(); ++p) {
    const auto &x = a.planes[p], &y = b.planes[p];
    SCOPED_TRACE(x.key);
    EXPECT_EQ(x.key, y.key);
    expectSamePlant(x.plant, y.plant);
    EXPECT_EQ(x.spec.A, y.spec.A);
    EXPECT_EQ(x.spec.B, y.spec.B);
    EXPECT_EQ(x.spec.C, y.spec.C);
    EXPECT_EQ(x.spec.Q, y.spec.Q);
    EXPECT_EQ(x.spec.R, y.spec.R);
    EXPECT_EQ(x.spec.integral, y.spec.integral);
    EXPECT_EQ(x.spec.q_i, y.spec.q_i);
    EXPECT_EQ(x.spec.Ts, y.spec.Ts);
    expectSameObserver(x.spec.observer, y.spec.observer);
  }
  ASSERT_EQ(a.coupled.has_value(), b.coupled.has_value());
  if (!a.coupled) return;
  const auto &x = a.coupled->spec, &y = b.coupled->spec;
  expectSamePlant(a.coupled->plant, b.coupled->plant);
  EXPECT_EQ(x.Q, y.Q);
  EXPECT_EQ(x.R, y.R);
  EXPECT_EQ(x.integral, y.integral);
  EXPECT_EQ(x.q_i, y.q_i);
  EXPECT_EQ(x.Ts, y.Ts);
  expectSameObserver(x.observer, y.observer);
}
}  // namespace

TEST(RoundTrip, EveryShippedDesignFileWritesBackToTheSameValues) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/scenarios/designs")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const config::DesignFile a = config::loadDesignFile(e.path().string());
    const fs::path out = tmp() / e.path().filename();
    std::ofstream(out) << config::designFileYaml(a, "round trip");
    const config::DesignFile b = config::loadDesignFile(out.string());
    expectSameDesign(a, b);
    // The numerics on the two give the same design model and operating point.
    const config::DesignFile ra = engine::resolvedDesign(a), rb = engine::resolvedDesign(b);
    for (std::size_t p = 0; p < ra.planes.size(); ++p) {
      EXPECT_EQ(ra.planes[p].spec.A, rb.planes[p].spec.A);
      EXPECT_EQ(ra.planes[p].x0, rb.planes[p].x0);
      EXPECT_EQ(ra.planes[p].y0, rb.planes[p].y0);
    }
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(RoundTrip, EveryShippedControllerFileWritesBackToTheSameValues) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/scenarios/controllers")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const config::ControllerFile a = config::loadControllerFile(e.path().string());
    const fs::path dir = tmp() / e.path().stem();
    fs::create_directories(dir);
    config::writeControllerFile(a, (dir / "c.yaml").string(), "d.yaml");
    const config::ControllerFile b = config::loadControllerFile((dir / "c.yaml").string());
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.description, b.description);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.Ts, b.Ts);
    if (a.kind == config::ControllerFile::Kind::Dilqrc) {
      EXPECT_EQ(a.dilqrc.Kb_h, b.dilqrc.Kb_h);
      EXPECT_EQ(a.dilqrc.Kb_v, b.dilqrc.Kb_v);
      for (int j = 0; j < 2; ++j) {
        EXPECT_EQ(a.dilqrc.u_min[j], b.dilqrc.u_min[j]);
        EXPECT_EQ(a.dilqrc.u_max[j], b.dilqrc.u_max[j]);
      }
      expectSameDesign(a.dilqrc.design, b.dilqrc.design);
    } else {
      const auto &x = a.ccpidc, &y = b.ccpidc;
      const runtime::PidTerm* px[4] = {&x.h_to_uh, &x.v_to_uv, &x.h_to_uv, &x.v_to_uh};
      const runtime::PidTerm* py[4] = {&y.h_to_uh, &y.v_to_uv, &y.h_to_uv, &y.v_to_uh};
      for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(px[k]->kp, py[k]->kp);
        EXPECT_EQ(px[k]->ki, py[k]->ki);
        EXPECT_EQ(px[k]->kd, py[k]->kd);
        EXPECT_EQ(px[k]->tf, py[k]->tf);
      }
      EXPECT_EQ(x.kb, y.kb);
      EXPECT_EQ(x.u0, y.u0);
      EXPECT_EQ(x.u_min, y.u_min);
      EXPECT_EQ(x.u_max, y.u_max);
      EXPECT_EQ(x.derivative_on, y.derivative_on);
      EXPECT_EQ(x.anti_windup, y.anti_windup);
    }
    ++n;
  }
  EXPECT_GE(n, 4);
}

// Explicit plants, observer poles and a Kalman filter with a full noise matrix survive too.
TEST(RoundTrip, ExplicitPlantPolesAndKalman) {
  const std::string text =
      "format: tras-design/1\nname: rt\n"
      "horizontal:\n  plant:\n    A: [[0, 37.27, 0], [0, -0.22, 0.195], [0, 0, -5.68]]\n"
      "    B: [[0], [0], [1]]\n    C: [[1, 0, 0]]\n  Q: [538.933, 0, 0]\n  R: 0.94\n"
      "  integral: {convention: explicit, q_i: 12.5}\n"
      "  observer: {poles: [-20, [-15, 4], [-15, -4]]}\n  Ts: 0.01\n"
      "vertical:\n  plant: {printed: eq12}\n  Q: [[2, 0.5, 0], [0.5, 1, 0], [0, 0, 1]]\n"
      "  R: 0.16\n  integral: {convention: paper}\n"
      "  observer: {kalman: {Qn: [[1, 0.1, 0], [0.1, 1, 0], [0, 0, 1]], Rn: [0.001]}}\n"
      "  Ts: 0.01\n";
  const config::DesignFile a = config::loadDesignString(text, (tmp() / "rt.yaml").string());
  std::ofstream(tmp() / "rt_out.yaml") << config::designFileYaml(a, "round trip");
  const config::DesignFile b = config::loadDesignFile((tmp() / "rt_out.yaml").string());
  expectSameDesign(a, b);
  EXPECT_EQ(b.planes[0].spec.observer.poles[1], std::complex<double>(-15, 4));
  EXPECT_EQ(b.planes[1].spec.observer.Qn(0, 1), 0.1);
}

// The model writer (what `tras identify` writes as model.yaml) beside its reader: every shipped
// inteco model file written back from its values loads to the same parameters, characteristics
// and limits.
TEST(RoundTrip, EveryShippedIntecoModelFileWritesBackToTheSameValues) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/scenarios/models")) {
    if (e.path().extension() != ".yaml") continue;
    const config::LoadedModel a = config::loadModelFile(e.path().string());
    if (std::string(a.kind()) != "inteco") continue;
    SCOPED_TRACE(e.path().string());
    const auto& p = std::get<model::IntecoModel<double>>(a.model).params();
    const config::LoadedModel b = config::loadModelString(
        config::modelFileYaml(p, "round trip: \"quoted\"\nand a second line"),
        (tmp() / e.path().filename()).string());
    EXPECT_EQ(b.description, "round trip: \"quoted\"\nand a second line");
    for (const auto& info : config::parameterInfo("inteco"))
      EXPECT_EQ(config::parameterValue(a.model, info.key),
                config::parameterValue(b.model, info.key))
          << info.key;
    const auto& q = std::get<model::IntecoModel<double>>(b.model).params();
    for (auto c : {&model::IntecoParams<double>::tail, &model::IntecoParams<double>::main}) {
      EXPECT_EQ((p.*c).kind(), (q.*c).kind());
      EXPECT_EQ((p.*c).controlData(), (q.*c).controlData());
      EXPECT_EQ((p.*c).thrustData(), (q.*c).thrustData());
      EXPECT_EQ((p.*c).speeds(), (q.*c).speeds());
    }
    EXPECT_EQ(p.limits.alpha_v_max, q.limits.alpha_v_max);
    EXPECT_EQ(p.limits.end_stop, q.limits.end_stop);
    ++n;
  }
  EXPECT_GE(n, 2);
}

// A written controller's design names its model files relative to the folder it is written to
// (a run folder moved together with the repository still loads); the copy moved elsewhere with
// the same relative layout loads to the same values.
TEST(RoundTrip, WrittenDesignNamesModelsRelativeToItsFolder) {
  const config::ControllerFile a =
      config::loadControllerFile(kSrc + "/scenarios/controllers/dilqrc_inteco_hover.yaml");
  const fs::path dir = tmp() / "rel" / "run";
  fs::create_directories(dir);
  config::writeControllerFile(a, (dir / "c.yaml").string(), "d.yaml");
  std::ifstream in(dir / "d.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("model: /"), std::string::npos) << text;
  EXPECT_NE(text.find("model: ../"), std::string::npos) << text;
  const config::ControllerFile b = config::loadControllerFile((dir / "c.yaml").string());
  expectSameDesign(a.dilqrc.design, b.dilqrc.design);
}
