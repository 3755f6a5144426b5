// aiauv-sim: command-line entry point. Maps every error class to a documented exit code
// (docs/cli.md): usage 2, invalid input 3, output 4, failed run 1, internal error 70,
// interrupted 128 + signal (SIGHUP 129, SIGINT 130, SIGTERM 143).
#include <iostream>

#include <CLI/CLI.hpp>

#include "aiauv/io/hdf5_writer.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/version.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
  aiauv::disableHdf5ExitHandler();
  CLI::App app{
      "aiauv-sim: simulator and control testbed for underwater vehicle-manipulator systems"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(aiauv::versionString()) + " (" +
                                        aiauv::gitRevision() + ", " + aiauv::buildType() + ")");
  int exit_status = aiauv::exit_code::kOk;
  aiauv::cli::registerInspect(app, exit_status);
  aiauv::cli::registerRun(app, exit_status, argc, argv);
  aiauv::cli::registerValidate(app, exit_status);
  aiauv::cli::registerSummary(app, exit_status);
  aiauv::cli::registerCompare(app, exit_status);
  aiauv::cli::registerSweep(app, exit_status);
  aiauv::cli::registerView(app, exit_status);
  aiauv::cli::registerSchema(app, exit_status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? aiauv::exit_code::kOk : aiauv::exit_code::kUsage;
  } catch (const aiauv::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return aiauv::exit_code::kInvalidInput;
  } catch (const aiauv::OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return aiauv::exit_code::kOutputError;
  } catch (const std::exception& e) {
    // Every expected failure has its own class above: this is a bug.
    std::cerr << "error: internal error, please report: " << e.what() << "\n";
    return aiauv::exit_code::kInternalError;
  } catch (...) {
    std::cerr << "error: internal error, please report: unknown exception\n";
    return aiauv::exit_code::kInternalError;
  }
  return exit_status;
}
