// Design files: the shipped files load and design; every kind of defect is refused with an
// InputError naming the file, the key (the plane) and what was expected.
#include <gtest/gtest.h>

#include <string>

#include "config/design_file.hpp"
#include "engine/design_plant.hpp"
#include "util/error.hpp"

using namespace tras;

namespace {

const std::string kDesigns = TRAS_SOURCE_DIR "/scenarios/designs/";

// A valid one-plane design with an explicit plant; `plant`, `rest` replace parts of it.
std::string design(const std::string& plant, const std::string& rest = "") {
  return "format: tras-design/1\nname: t\nhorizontal:\n  plant:\n" + plant +
         (rest.empty() ? "  Q: [10, 0, 0]\n  R: 0.5\n  integral: {convention: paper}\n"
                         "  observer: {factor: 5}\n  Ts: 0.01\n"
                       : rest);
}

const std::string kPlant =
    "    A: [[0, 37.27, 0], [0, -0.22, 0.195], [0, 0, -5.68]]\n"
    "    B: [[0], [0], [1]]\n"
    "    C: [[1, 0, 0]]\n";

/// Expects an InputError whose message contains every fragment.
void expectRefused(const std::string& text, std::initializer_list<const char*> fragments,
                   bool design_too = false) {
  try {
    const config::DesignFile d = config::loadDesignString(text, "t.yaml");
    if (design_too) engine::designPlanes(d);
    FAIL() << "accepted:\n" << text;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t.yaml"), std::string::npos) << m;
    for (const char* f : fragments) EXPECT_NE(m.find(f), std::string::npos) << f << " in: " << m;
  }
}

TEST(DesignFile, ShippedFilesLoadAndDesign) {
  for (const char* f : {"paper_table3.yaml", "inteco_hover.yaml"}) {
    const config::DesignFile d = config::loadDesignFile(kDesigns + f);
    EXPECT_EQ(d.planes.size(), 2u) << f;
    const auto designs = engine::designPlanes(d);
    for (const auto& p : designs) EXPECT_TRUE(control::analyzePlane(p).stable) << f;
  }
  const config::DesignFile p = config::loadDesignFile(kDesigns + "paper_table3.yaml");
  EXPECT_EQ(p.name, "paper_table3");
  EXPECT_DOUBLE_EQ(p.planes[0].spec.Q(0, 0), 538.933);
  EXPECT_DOUBLE_EQ(p.planes[1].spec.R, 0.16);
  EXPECT_DOUBLE_EQ(p.planes[1].spec.observer.factor, 0.25);
}

TEST(DesignFile, ValidExplicitPlant) {
  const config::DesignFile d = config::loadDesignString(design(kPlant), "t.yaml");
  ASSERT_EQ(d.planes.size(), 1u);
  EXPECT_EQ(d.planes[0].spec.A.rows(), 3);
  EXPECT_NO_THROW(engine::designPlanes(d));
}

TEST(DesignFile, NonFiniteMatrixEntry) {
  expectRefused(design("    A: [[0, .nan, 0], [0, -0.22, 0.195], [0, 0, -5.68]]\n"
                       "    B: [[0], [0], [1]]\n    C: [[1, 0, 0]]\n"),
                {"horizontal.plant.A", "finite"});
}

TEST(DesignFile, NonSquareA) {
  expectRefused(design("    A: [[0, 37.27, 0], [0, -0.22, 0.195]]\n"
                       "    B: [[0], [0]]\n    C: [[1, 0, 0]]\n"),
                {"horizontal.plant.A", "square"});
}

TEST(DesignFile, BRowsDifferFromARows) {
  expectRefused(design("    A: [[0, 37.27, 0], [0, -0.22, 0.195], [0, 0, -5.68]]\n"
                       "    B: [[0], [1]]\n    C: [[1, 0, 0]]\n"),
                {"horizontal.plant.B", "3 x 1"});
}

TEST(DesignFile, RNotPositiveDefinite) {
  expectRefused(design(kPlant,
                       "  Q: [10, 0, 0]\n  R: -0.5\n  integral: {convention: paper}\n"
                       "  observer: {factor: 5}\n  Ts: 0.01\n"),
                {"horizontal.R", "positive definite"});
}

TEST(DesignFile, PolesNotInConjugatePairs) {
  expectRefused(design(kPlant,
                       "  Q: [10, 0, 0]\n  R: 0.5\n  integral: {convention: paper}\n"
                       "  observer: {poles: [[-2, 1], [-2, -1.5], -3]}\n  Ts: 0.01\n"),
                {"horizontal.observer.poles", "conjugate"});
}

TEST(DesignFile, UnstabilisablePlant) {
  // The rotor (input) no longer drives the momentum; an unstable momentum mode stays unreachable.
  expectRefused(design("    A: [[0, 37.27, 0], [0, 0.5, 0], [0, 0, -5.68]]\n"
                       "    B: [[0], [0], [1]]\n    C: [[1, 0, 0]]\n"),
                {"horizontal", "design failed", "horizontal plane", "stabilis"}, true);
}

TEST(DesignFile, UndetectablePlant) {
  // An unstable mode (eigenvalue 2) driven by the input but invisible in the measured angle.
  expectRefused(design("    A: [[0, 1, 0], [0, -1, 0], [0, 0, 2]]\n"
                       "    B: [[0], [1], [1]]\n    C: [[1, 0, 0]]\n",
                       "  Q: [10, 0, 1]\n  R: 0.5\n  integral: {convention: paper}\n"
                       "  observer: {factor: 5}\n  Ts: 0.01\n"),
                {"horizontal", "design failed", "horizontal plane", "not observable"}, true);
}

TEST(DesignFile, UnknownKey) {
  expectRefused(design(kPlant,
                       "  Q: [10, 0, 0]\n  R: 0.5\n  integral: {convention: paper}\n"
                       "  observer: {factor: 5}\n  Ts: 0.01\n  Tss: 0.02\n"),
                {"Tss"});
}

TEST(DesignFile, MissingKey) {
  expectRefused(design(kPlant,
                       "  Q: [10, 0, 0]\n  integral: {convention: paper}\n"
                       "  observer: {factor: 5}\n  Ts: 0.01\n"),
                {"horizontal.R", "missing"});
}

TEST(DesignFile, OtherRefusals) {
  expectRefused("format: tras-design/2\nhorizontal: {}\n", {"format"});
  expectRefused(design(kPlant,
                       "  Q: [10, 0]\n  R: 0.5\n  integral: {convention: paper}\n"
                       "  observer: {factor: 5}\n  Ts: 0.01\n"),
                {"horizontal.Q", "3 x 3"});
  expectRefused(design(kPlant,
                       "  Q: [10, 0, 0]\n  R: 0.5\n  integral: {convention: explicit}\n"
                       "  observer: {factor: 5}\n  Ts: 0.01\n"),
                {"horizontal.integral.q_i", "missing"});
  expectRefused(design("    printed: eq13\n"), {"horizontal.plant.printed"});
}

}  // namespace
