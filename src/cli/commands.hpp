#pragma once
// The `tras` subcommands; each registers its options on the app and runs when selected.
#include <CLI/CLI.hpp>
#include <functional>

namespace tras::cli {

/// Exit codes: 0 success, 1 internal error, 2 bad input, 3 an output could not be written
/// (tras::WriteError), 4 a simulated run failed (end stop, non-finite state, rotor overspeed; its
/// files are written), 130 interrupted.
inline constexpr int kExitRunFailed = 4;

/// Adds a subcommand; `run` is set to its action (returns the exit code).
void addModelCommand(CLI::App& app, std::function<int()>& run);
void addLinearizeCommand(CLI::App& app, std::function<int()>& run);
void addSimulateCommand(CLI::App& app, std::function<int()>& run);
void addAnalyzeCommand(CLI::App& app, std::function<int()>& run);
void addTuneCommand(CLI::App& app, std::function<int()>& run);
void addCompareCommand(CLI::App& app, std::function<int()>& run);
void addIdentifyCommand(CLI::App& app, std::function<int()>& run);
void addExciteCommand(CLI::App& app, std::function<int()>& run);
void addExportCommand(CLI::App& app, std::function<int()>& run);
void addVerifyCommand(CLI::App& app, std::function<int()>& run);
void addReportCommand(CLI::App& app, std::function<int()>& run);
void addRigCommand(CLI::App& app, std::function<int()>& run);
void addPlantCommand(CLI::App& app, std::function<int()>& run);

}  // namespace tras::cli
