#include "engine/explain.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/campaign_candidate.hpp"
#include "engine/controller.hpp"
#include "engine/evaluate.hpp"
#include "results/json_util.hpp"
#include "util/format.hpp"

namespace tras::engine {
namespace {
namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// "Table 4" of "Table 4 - step (...)".
std::string shortTitle(const std::string& title) {
  const auto k = title.find(" - ");
  return k == std::string::npos ? title : title.substr(0, k);
}

double maxAbsDelta(const std::vector<results::RidgeRow>& rows, const std::string& plane,
                   const std::string& prefix) {
  double m = kNaN;
  for (const auto& r : rows)
    if (r.plane == plane && r.variation.rfind(prefix, 0) == 0)
      m = std::isnan(m) ? std::abs(r.delta) : std::max(m, std::abs(r.delta));
  return m;
}
}  // namespace

std::vector<results::RatioRow> ratioRows(const results::AssessmentTables& t) {
  std::vector<results::RatioRow> out;
  for (const auto& m : t.tables) {
    if (m.experiment.empty()) continue;
    for (const auto& r : m.rows) {
      if (r.controller != t.label) continue;
      results::RatioRow x{shortTitle(m.title) + " (" + m.scenario + ")", r.plane, m.keys, {}};
      bool any = false;
      for (std::size_t i = 0; i < m.keys.size(); ++i) {
        const double p = i < r.paper.size() ? r.paper[i] : kNaN;
        const double o = i < r.ours.size() ? r.ours[i] : kNaN;
        // A ratio to a zero (or absent) paper value says nothing.
        x.ratio.push_back(std::isfinite(p) && p != 0 && std::isfinite(o) ? o / p : kNaN);
        any = any || std::isfinite(x.ratio.back());
      }
      if (any) out.push_back(std::move(x));
    }
  }
  return out;
}

std::vector<results::RidgeRow> ridgeRows(const config::CampaignFile& c,
                                         const ControllerSpec& tuned) {
  std::vector<results::RidgeRow> out;
  if (tuned.kind != ControllerSpec::Kind::Dilqrc || tuned.planes.empty()) return out;
  config::CampaignFile nominal = c;
  nominal.uncertainty.models = 0;  // a robust campaign: its nominal models
  const CampaignContext ctx = prepareContext(nominal);
  for (std::size_t p = 0; p < tuned.planes.size(); ++p) {
    const Phase phase = c.mode == config::CampaignMode::Joint
                            ? Phase::Joint
                            : (p == 0 ? Phase::Horizontal : Phase::Vertical);
    const std::string& key = tuned.planes[p].key;
    auto cost = [&](const ControllerSpec& s) { return scoreCandidate(s, ctx, phase).cost; };
    const control::PlaneDesignSpec& d0 = tuned.planes[p].design;
    const double base = cost(tuned);
    out.push_back({key, "as tuned", d0.Q(0, 0), d0.R, base, 0.0});
    auto vary = [&](const std::string& what, auto&& change) {
      ControllerSpec s = tuned;
      change(s.planes[p].design);
      const control::PlaneDesignSpec& d = s.planes[p].design;
      const double v = cost(s);
      out.push_back({key, what, d.Q(0, 0), d.R, v, v - base});
    };
    for (double k : {0.1, 10.0})
      vary(util::format("Q11 and R x %g (ratio kept)", k),
           [k](control::PlaneDesignSpec& d) { d.Q *= k, d.R *= k, d.q_i *= k; });
    for (double k : {0.5, 2.0})
      vary(util::format("Q11/R x %g (Q11 scaled)", k), [k](control::PlaneDesignSpec& d) {
        d.Q(0, 0) *= k;
        if (d.integral == control::IntegralWeight::Explicit) d.q_i *= k;
      });
    if (d0.Q.rows() > 1)
      vary("other weights Q22..Qnn = 1 % of Q11", [](control::PlaneDesignSpec& d) {
        for (int i = 1; i < d.Q.rows(); ++i) d.Q(i, i) = 0.01 * d.Q(0, 0);
      });
  }
  return out;
}

std::vector<results::QuantisationRow> quantisationRows(
    const std::vector<config::AssessScenario>& scenarios, const config::ControllerFile& tuned) {
  std::vector<results::QuantisationRow> out;
  const BuiltController bc = buildController(tuned);
  for (const auto& a : scenarios) {
    const config::Scenario& s = a.scenario;
    if (!(s.closed.encoder_counts_per_turn > 0)) continue;
    config::Scenario plain = s;
    plain.closed.encoder_counts_per_turn = 0;
    const Evaluation q = evaluate(s, bc.controller, /*record_full=*/false);
    const Evaluation u = evaluate(plain, bc.controller, /*record_full=*/false);
    const std::string stem = fs::path(a.file).stem().string();
    for (int p = 0; p < 2; ++p) {
      const double tq = p == 0 ? q.horizontal.tv : q.vertical.tv;
      const double tu = p == 0 ? u.horizontal.tv : u.vertical.tv;
      out.push_back({stem, p == 0 ? "horizontal" : "vertical", s.closed.encoder_counts_per_turn, tq,
                     tu, q.failed || u.failed || !(tq > 0) ? kNaN : 1.0 - tu / tq});
    }
  }
  return out;
}

std::vector<results::MarginGapRow> marginRows(const nlohmann::json& analysis) {
  using results::number;
  std::vector<results::MarginGapRow> out;
  if (!analysis.contains("planes")) return out;
  for (const auto& [key, p] : analysis["planes"].items()) {
    const nlohmann::json& m = p["margins"];
    const nlohmann::json none = nlohmann::json::object();
    const nlohmann::json& sm =
        p.contains("sampled") && p["sampled"].contains("margins") ? p["sampled"]["margins"] : none;
    const double gm = number(m, "gain_margin_db"), pm = number(m, "phase_margin_deg");
    const double pgm = number(p["paper"], "gain_margin_db"),
                 ppm = number(p["paper"], "phase_margin_deg");
    out.push_back({key, gm, number(sm, "gain_margin_db"), pgm, gm - pgm, pm,
                   number(sm, "phase_margin_deg"), ppm, pm - ppm});
  }
  return out;
}

std::vector<std::string> findings(const results::Explanations& e, const std::string& label) {
  std::vector<std::string> f;
  if (!e.ratios.empty()) {
    std::vector<double> all;
    std::string far_cell;
    double far = 0, far_ratio = kNaN;
    for (const auto& r : e.ratios)
      for (std::size_t i = 0; i < r.ratio.size(); ++i)
        if (std::isfinite(r.ratio[i]) && r.ratio[i] > 0) {
          all.push_back(r.ratio[i]);
          const double d = std::abs(std::log(r.ratio[i]));
          if (d > far)
            far = d, far_ratio = r.ratio[i], far_cell = r.table + " " + r.plane + " " + r.keys[i];
        }
    if (!all.empty()) {
      std::sort(all.begin(), all.end());
      const std::size_t n = all.size();
      const double med = n % 2 ? all[n / 2] : 0.5 * (all[n / 2 - 1] + all[n / 2]);
      f.push_back(util::format(
          "%s's cells are %.2f to %.2f x the paper's (median %.2f over %zu cells; farthest: %s "
          "at %.2f x). The paper's Tables 4-7 are hardware measurements on a real TRAS, ours a "
          "simulation of the scenario's model.",
          label.c_str(), all.front(), all.back(), med, n, far_cell.c_str(), far_ratio));
    }
  }
  if (!e.ridge.empty()) {
    std::string kept, ratio, other;
    for (const auto& r : e.ridge) {
      if (r.variation != "as tuned") continue;
      const std::string sep = kept.empty() ? "" : ", ";
      kept += sep + util::format("%.3g (%s)", maxAbsDelta(e.ridge, r.plane, "Q11 and R"),
                                 r.plane.c_str());
      ratio +=
          sep + util::format("%.3g (%s)", maxAbsDelta(e.ridge, r.plane, "Q11/R"), r.plane.c_str());
      other +=
          sep + util::format("%.3g (%s)", maxAbsDelta(e.ridge, r.plane, "other"), r.plane.c_str());
    }
    f.push_back(
        "Along the Q11/R ridge only the ratio matters: scaling Q11 and R together by 0.1 or 10 "
        "changes the campaign's cost by at most " +
        kept +
        " (the gains depend on Q11/R alone), so Table 3's absolute Q11 and R are arbitrary and "
        "Q11/R is what to compare; changing the ratio by 0.5 or 2 changes it by up to " +
        ratio +
        ". The other weights (zero in Table 3, not searched) set to 1 % of Q11 change it "
        "by " +
        other + ".");
  }
  if (!e.quantisation.empty()) {
    std::string parts;
    for (const auto& r : e.quantisation)
      if (std::isfinite(r.share))
        parts += (parts.empty() ? "" : "; ") + util::format("%s %s %.0f %% (TV %.4g -> %.4g)",
                                                            r.scenario.c_str(), r.plane.c_str(),
                                                            100 * r.share, r.tv, r.tv_unquantised);
    if (!parts.empty())
      f.push_back(util::format("Encoder quantisation (%.0f counts/turn) is this share of %s's "
                               "TV, measured by re-running it without quantisation: ",
                               e.quantisation.front().counts_per_turn, label.c_str()) +
                  parts + ".");
  }
  if (!e.margins.empty()) {
    std::string parts;
    for (const auto& r : e.margins)
      parts += (parts.empty() ? "" : "; ") +
               util::format(
                   "%s PM %.1f deg continuous / %.1f sampled vs %.0f (%+.1f), GM %.2f "
                   "dB / %.2f vs %.0f (%+.2f)",
                   r.plane.c_str(), r.pm_continuous, r.pm_sampled, r.paper_pm, r.pm_gap,
                   r.gm_continuous, r.gm_sampled, r.paper_gm, r.gm_gap);
    f.push_back(
        "The section 7 margins are not reproduced (loop broken at the plant input; the "
        "paper does not state its loop-opening point): " +
        parts + ".");
  }
  return f;
}

}  // namespace tras::engine
