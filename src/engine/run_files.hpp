#pragma once
// What a run directory holds, written in one place: closed-loop run files (as `tras simulate`
// writes them) and design analyses (as `tras analyze` writes them); JSON helpers.
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/controller_file.hpp"
#include "config/design_file.hpp"
#include "config/scenario.hpp"
#include "control/analysis.hpp"
#include "control/closed_loop.hpp"
#include "engine/evaluate.hpp"

namespace tras::engine {

/// `v` as a JSON number, or null if it is not finite (JSON has no Inf/NaN).
nlohmann::json num(double v);
/// A matrix as a JSON array of rows.
nlohmann::json matrixJson(const Eigen::MatrixXd& M);
/// Every metric of a plane, named as in metrics.csv.
nlohmann::json metricsJson(const metrics::PlaneMetrics& m);

/// Writes dir/{traces.csv, metrics.json, metrics.csv, inputs/} of a closed-loop evaluation
/// (needs a record_full evaluation); wall_s is recorded in metrics.json.
void writeClosedLoopRun(const std::filesystem::path& dir, const config::Scenario& s,
                        const config::ControllerFile& cf, const Evaluation& ev, double wall_s);

/// Text forms of a plane design's integral convention and observer choice.
std::string integralConvention(const control::PlaneDesignSpec& s);
std::string observerText(const control::ObserverSpec& o);
nlohmann::json marginsJson(const control::Margins& m);
nlohmann::json dampJson(const std::vector<control::DampInfo>& d);

/// The paper's section 7 estimates (MATLAB linear analysis of their loops) of a plane.
struct PaperSection7 {
  double bw, gm_db, pm_deg;
};
PaperSection7 paperSection7(model::Plane p);

/// w, |L| dB, arg L deg, |T| dB, arg T deg on 0.01 .. 100 rad/s (the paper's range).
void writeFrequencyResponse(const std::filesystem::path& path, const control::PlaneDesign& d);

/// Designs every plane of `df`, writes dir/<plane>_freqresp.csv and returns the analysis as
/// JSON (what `tras analyze --json` prints; dir/analysis.json when write_json).
nlohmann::json analyzeDesign(const config::DesignFile& df, const std::filesystem::path& dir,
                             bool write_json = false);

}  // namespace tras::engine
