#pragma once
// Each subcommand lives in its own file and registers itself on the application.
#include <CLI/CLI.hpp>

namespace raves::cli {

void addInfoCommand(CLI::App& app);
void addProjectCommand(CLI::App& app);
void addSimulateCommand(CLI::App& app);
void addCalibrateCommand(CLI::App& app);
void addEvaluateCommand(CLI::App& app);
void addReportCommand(CLI::App& app);
void addExtractCommand(CLI::App& app);
void addMapCommand(CLI::App& app);

}  // namespace raves::cli
