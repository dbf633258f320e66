#pragma once
// A design analysis (tras analyze --out, a tune run's analysis/): <plane>_freqresp.csv and
// analysis.json (what `tras analyze --json` prints), with the paper's section 7 values beside.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "control/analysis.hpp"
#include "control/closed_loop.hpp"
#include "model/types.hpp"

namespace tras::results {

/// The paper's section 7 estimates (MATLAB linear analysis of their loops) of a plane.
struct PaperSection7 {
  double bw, gm_db, pm_deg;
};
PaperSection7 paperSection7(model::Plane p);

/// Text forms of a plane design's integral convention and observer choice.
std::string integralConvention(const control::PlaneDesignSpec& s);
std::string observerText(const control::ObserverSpec& o);
nlohmann::json marginsJson(const control::Margins& m);
nlohmann::json dampJson(const std::vector<control::DampInfo>& d);

/// w, |L| dB, arg L deg, |T| dB, arg T deg on 0.01 .. 100 rad/s (kFreqRespColumns).
void writeFrequencyResponse(const std::filesystem::path& path, const control::PlaneDesign& d);

/// One designed plane to analyse.
struct DesignedPlane {
  std::string key, plant_source;  ///< "horizontal" | "vertical", where the plant came from
  model::Plane plane;
  const control::PlaneDesign* design;
};

/// Writes dir/<key>_freqresp.csv per plane and returns the analysis JSON (dir/analysis.json
/// too when write_json).
nlohmann::json writeAnalysis(const std::filesystem::path& dir, const std::string& name,
                             const std::string& design_file,
                             const std::vector<DesignedPlane>& planes, bool write_json);

/// True for a plant as the paper printed it (Eqs. 11/12): only its designs have the paper's
/// section 7 values to compare with.
bool isPaperPlant(const std::string& plant_source);

/// What a report shows of a plane's analysis; margins without a crossing are +Inf. gm/pm: the
/// continuous loop broken at the plant input; sampled_*: the discrete loop the rig runs (NaN
/// in files without it).
struct PlaneAnalysisRecord {
  double bandwidth, gm_db, gm_w, pm_deg, pm_w;
  PaperSection7 paper;
  std::string plant;  ///< where the design plant came from ("printed ...", a model file, ...)
  double sampled_gm_db, sampled_gm_w, sampled_pm_deg, sampled_pm_w;
};
struct AnalysisRecord {
  std::string design_file, name;
  std::vector<std::pair<std::string, PlaneAnalysisRecord>> planes;  ///< by plane key
};
/// dir/analysis.json; nullopt if absent, InputError if malformed.
std::optional<AnalysisRecord> readAnalysis(const std::filesystem::path& dir);

}  // namespace tras::results
