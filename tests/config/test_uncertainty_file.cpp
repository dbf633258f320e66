// Uncertainty files (tras-uncertainty/1): written and read back to the same values, refused with
// file:key:line when malformed, and applied to a nominal model as a sample.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "config/model_file.hpp"
#include "config/uncertainty_file.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;
using namespace tras;

namespace {

const std::string kSrc = TRAS_SOURCE_DIR;

fs::path tmp() {
  static const fs::path d = [] {
    const fs::path p = fs::temp_directory_path() / ("tras_uncertainty_" + std::to_string(getpid()));
    fs::remove_all(p);
    fs::create_directories(p / "run");
    return p;
  }();
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

/// A nominal model file in run/ (the shipped inteco model written back inline).
const config::LoadedModel& nominal() {
  static const config::LoadedModel m = [] {
    const auto base = config::loadModelFile(kSrc + "/scenarios/models/inteco.yaml");
    const auto& p = std::get<model::IntecoModel<double>>(base.model).params();
    write(tmp() / "run" / "model.yaml", config::modelFileYaml(p, "nominal"));
    return config::loadModelFile((tmp() / "run" / "model.yaml").string());
  }();
  return m;
}

config::UncertaintyFile example() {
  config::UncertaintyFile u;
  u.model = "model.yaml";
  u.method = "block-bootstrap (3 re-fits, 10 s blocks)";
  u.description = "a test \"file\"";
  u.parameters = {"J_v", "D_h", "main.speed_offset"};
  u.nominal = {config::parameterValue(nominal().model, "J_v"),
               config::parameterValue(nominal().model, "D_h"), 0.0};
  u.covariance.resize(3, 3);
  u.covariance << 4e-6, 1e-7, 0.01, 1e-7, 9e-6, -0.02, 0.01, -0.02, 400.0;
  u.samples = {{0.031, 0.024, 12.5}, {0.029, 0.0235, -8.0}, {0.0301, 0.0238, 1.0 / 3.0}};
  return u;
}

std::string goodText() {
  return config::uncertaintyFileYaml(example());
}

void expectRefused(const std::string& text, const std::string& fragment) {
  const std::string file = (tmp() / "run" / "bad.yaml").string();
  try {
    config::loadUncertaintyString(text, file);
    FAIL() << "accepted; expected an error containing: " << fragment;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST(UncertaintyFile, RoundTripExact) {
  nominal();
  const config::UncertaintyFile u = example();
  const fs::path f = tmp() / "run" / "uncertainty.yaml";
  write(f, config::uncertaintyFileYaml(u));
  const config::UncertaintyFile r = config::loadUncertaintyFile(f.string());
  EXPECT_EQ(r.model, u.model);
  EXPECT_EQ(fs::weakly_canonical(r.model_path), fs::weakly_canonical(tmp() / "run" / "model.yaml"));
  EXPECT_EQ(r.method, u.method);
  EXPECT_EQ(r.description, u.description);
  EXPECT_EQ(r.parameters, u.parameters);
  EXPECT_EQ(r.nominal, u.nominal);
  EXPECT_EQ(r.covariance, u.covariance);
  EXPECT_EQ(r.samples, u.samples);
  // Written again, the same bytes.
  EXPECT_EQ(config::uncertaintyFileYaml(r), config::uncertaintyFileYaml(u));
}

TEST(UncertaintyFile, SamplesAreOptional) {
  nominal();
  config::UncertaintyFile u = example();
  u.samples.clear();
  const auto r = config::loadUncertaintyString(config::uncertaintyFileYaml(u),
                                               (tmp() / "run" / "u.yaml").string());
  EXPECT_TRUE(r.samples.empty());
  EXPECT_EQ(r.covariance, u.covariance);
}

TEST(UncertaintyFile, BadInputsNameKeyAndLine) {
  nominal();
  const std::string g = goodText();
  expectRefused(replaced(g, "tras-uncertainty/1", "tras-uncertainty/2"),
                "format: expected 'tras-uncertainty/1'");
  expectRefused(replaced(g, "\"model.yaml\"", "\"missing.yaml\""),
                "model: expected an existing model file");
  expectRefused(replaced(g, "\"D_h\"", "\"D_x\""),
                "parameters[1]: expected a parameter of the inteco");
  expectRefused(replaced(g, "\"D_h\"", "\"J_v\""), "parameters[1]: expected each parameter once");
  expectRefused(replaced(g, "nominal: [", "nominal: [1, "), "nominal: expected 3 values");
  expectRefused(replaced(g, "nominal: [", "nominal: [0.5, 0.1, 0] #"),
                "nominal[0]: expected the nominal model's value of J_v");
  expectRefused(replaced(g, "-0.02, 400]", "-0.02, -400]"),
                "covariance[2][2]: expected a variance >= 0");
  expectRefused(replaced(g, "-0.02, 400]", "-0.03, 400]"),
                "covariance[2][1]: expected a symmetric");
  // |corr(J_v, offset)| > 1: symmetric, positive diagonal, not PSD.
  expectRefused(replaced(replaced(g, "0.01]", "0.5]"), "[0.01, -0.02", "[0.5, -0.02"),
                "covariance: expected a positive semi-definite matrix");
  expectRefused(replaced(g, "  - [0.031, 0.024, 12.5]", "  - [0.031, 12.5]"),
                "samples[0]: expected 3 values");
  expectRefused(replaced(g, "method: ", "methd: "), "methd: unknown key");
  expectRefused(replaced(g, "  - [0.031, 0.024, 12.5]", "  - [0.031, .nan, 12.5]"),
                "samples[0][1]: expected a finite number");
  // Errors carry the line.
  expectRefused(replaced(g, "\"D_h\"", "\"D_x\""), "(line ");
}

TEST(UncertaintyFile, SampledModelSetsKeysAndMapsTheSpeedAxis) {
  const config::UncertaintyFile u = example();
  const config::AnyModel m = config::sampledModel(nominal().model, u, {0.04, 0.02, 50.0});
  EXPECT_EQ(config::parameterValue(m, "J_v"), 0.04);
  EXPECT_EQ(config::parameterValue(m, "D_h"), 0.02);
  const auto& p0 = std::get<model::IntecoModel<double>>(nominal().model).params();
  const auto& p1 = std::get<model::IntecoModel<double>>(m).params();
  // The steady-state control at w + 50 rpm on the mapped axis is the nominal one at w.
  for (double w : {-3000.0, 0.0, 1234.5, 4000.0}) {
    EXPECT_NEAR(p1.main.control(w + 50.0), p0.main.control(w), 1e-12);
    EXPECT_NEAR(p1.main.thrust(w + 50.0), p0.main.thrust(w), 1e-12);
    EXPECT_EQ(p1.tail.control(w), p0.tail.control(w));
  }
  EXPECT_THROW(config::sampledModel(nominal().model, u, {0.04, 0.02}), InputError);
}

TEST(UncertaintyFile, PolynomialSpeedMapIsExact) {
  // c(w) = 2 w^2 - w + 3 clamped to [-10, 20]; mapped w' = 1.5 w + 4.
  const auto c = model::Characteristic<double>::polynomial({2, -1, 3}, {1, 0}, -10, 20);
  const auto d = c.mappedSpeed(1.5, 4.0);
  EXPECT_DOUBLE_EQ(d.speedMin(), -11.0);
  EXPECT_DOUBLE_EQ(d.speedMax(), 34.0);
  for (double w : {-12.0, -3.0, 0.0, 7.25, 19.0, 25.0}) {
    EXPECT_NEAR(d.control(1.5 * w + 4.0), c.control(w), 1e-11 * (1 + std::abs(c.control(w))));
    EXPECT_NEAR(d.thrust(1.5 * w + 4.0), c.thrust(w), 1e-12 * (1 + std::abs(c.thrust(w))));
  }
}
