// tras: the TRAS tuning workbench command line. Exit codes: 0 success, 2 bad input
// (a malformed file, option or an infeasible request), 3 an output could not be written (disk
// full, no permission), 4 a simulated run failed (cli/commands.hpp), 1 internal error.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/format.hpp"
#include "cluster/session.hpp"
#include "util/error.hpp"

int main(int argc, char** argv) {
  // Under mpirun/srun: rank 0 runs the command below and spreads its batches over the ranks;
  // the other ranks only serve batches (cluster/session.hpp).
  tras::cluster::Session cluster(argc, argv);
  if (cluster.worker()) return cluster.serve();
  CLI::App app{
      "tras - tuning workbench for the INTECO Two Rotor Aero-dynamical System (TRAS).\n"
      "tune (PSO/NLopt campaigns, the default one reproduces the paper), compare tuners,\n"
      "simulate, analyze designs, identify models from rig data, export and verify gain files,\n"
      "report runs; see README.md for the workflow.\n"
      "Exit codes: 0 success, 2 bad input, 3 an output could not be written, 4 a simulated run\n"
      "failed (end stop, non-finite state, rotor overspeed; its files are written), 1 internal\n"
      "error, 130 interrupted."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tras-workbench 0.1.0");
  std::function<int()> run;
  tras::cli::addModelCommand(app, run);
  tras::cli::addLinearizeCommand(app, run);
  tras::cli::addSimulateCommand(app, run);
  tras::cli::addAnalyzeCommand(app, run);
  tras::cli::addTuneCommand(app, run);
  tras::cli::addCompareCommand(app, run);
  tras::cli::addIdentifyCommand(app, run);
  tras::cli::addExciteCommand(app, run);
  tras::cli::addExportCommand(app, run);
  tras::cli::addVerifyCommand(app, run);
  tras::cli::addReportCommand(app, run);
  tras::cli::addRigCommand(app, run);
  tras::cli::addPlantCommand(app, run);
  // A mistyped subcommand: CLI11 would only say that one is required.
  if (argc >= 2 && argv[1][0] != '-') {
    const std::string word = argv[1];
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      known = known || sub->check_name(word);
    if (!known) {
      std::cerr << "error: '" << word << "' is not a tras subcommand"
                << tras::cli::nearestSubcommand(app, word) << " (tras --help lists them)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    return run ? run() : 2;
  } catch (const tras::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const tras::WriteError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  } catch (const tras::cluster::RankLost& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 130;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
}
