#pragma once
// Why the assessment's numbers differ from the paper's, measured (results::Explanations, a
// separate section of tables.json / tables.md): ours / paper per cell of the tuned controller,
// the campaign's cost with the tuned weights varied along and off the Q11/R ridge, the share of
// the total variation due to encoder quantisation (the tuned controller re-run without it), and
// how far the section 7 margins are from the paper's.
#include <string>
#include <vector>

#include "config/campaign_file.hpp"
#include "config/controller_file.hpp"
#include "engine/controller_spec.hpp"
#include "results/json_util.hpp"  // the analysis JSON: the run files' vocabulary
#include "results/tables.hpp"

namespace tras::engine {

/// ours / paper for every row of the controller `label` in the tables with paper values.
std::vector<results::RatioRow> ratioRows(const results::AssessmentTables& t);

/// The campaign's cost (nominal models) of `tuned` per DILQRC plane: as tuned, Q11 and R (and
/// an explicit q_i) scaled together by 0.1 and 10, the ratio Q11/R by 0.5 and 2, and the other
/// diagonal weights set to 1 % of Q11. Empty for a CCPIDC or a coupled design.
std::vector<results::RidgeRow> ridgeRows(const config::CampaignFile& c,
                                         const ControllerSpec& tuned);

/// TV of `tuned` on each scenario with angle quantisation, with it and without it.
std::vector<results::QuantisationRow> quantisationRows(
    const std::vector<config::AssessScenario>& scenarios, const config::ControllerFile& tuned);

/// The margins of analyzeDesign's JSON (continuous and sampled) against the paper's values.
std::vector<results::MarginGapRow> marginRows(const nlohmann::json& analysis);

/// One sentence per measured reason, from the rows above.
std::vector<std::string> findings(const results::Explanations& e, const std::string& label);

}  // namespace tras::engine
