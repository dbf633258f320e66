#pragma once
// Closed-loop runs as the simulate and tune sections show them: loading, the metrics table,
// the comparison with the paper's Tables 4-7, response and control figures.
#include <optional>
#include <string>
#include <vector>

#include "report/context.hpp"
#include "report/table.hpp"
#include "results/closed_loop_run.hpp"

namespace tras::report {

struct ClosedRun {
  std::string label;
  fs::path dir;
  std::optional<Table> traces;
  std::optional<results::ClosedLoopRecord> record;  ///< metrics.json
};

/// Reads a closed-loop run directory; what is missing becomes a note.
ClosedRun loadClosed(Ctx& c, const fs::path& dir, const std::string& label);
/// "dilqrc" | "ccpidc" | "" (unknown).
std::string controllerKind(const ClosedRun& r);
/// Why plane p of a run is no result (failed, saturated most of the run, not tracking; see
/// results/verdict.hpp); "" for a result.
std::string notAResult(const ClosedRun& r, int p);
void metricsTable(Ctx& c, const std::vector<ClosedRun>& runs, const std::string& caption);
void paperComparison(Ctx& c, const std::vector<ClosedRun>& runs, const std::string& stem);
bool anyTraces(const std::vector<ClosedRun>& runs);
void responseFigure(Ctx& c, const std::vector<ClosedRun>& runs, const std::string& stem,
                    const std::string& what);
void controlFigure(Ctx& c, const std::vector<ClosedRun>& runs, const std::string& stem,
                   const std::string& what);

}  // namespace tras::report
