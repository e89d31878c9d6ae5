#include <spdlog/spdlog.h>

#include <fstream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "raves/core/error.hpp"
#include "raves/report/html_report.hpp"

namespace raves::cli {

namespace {

struct ReportArgs {
  std::string calibration, out, evaluation;
};

void run(const ReportArgs& args) {
  std::optional<std::filesystem::path> evaluation;
  if (!args.evaluation.empty()) evaluation = args.evaluation;
  const std::string html = calibrationReportHtml(args.calibration, evaluation);
  std::ofstream out(args.out, std::ios::binary);
  if (!(out << html)) throw InputError(args.out, "cannot write");
  spdlog::info("report written to {} ({} kB)", args.out, html.size() / 1024);
}

}  // namespace

void addReportCommand(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "One self-contained HTML page for a calibration output directory");
  cmd->add_option("--calibration", args->calibration, "The directory calibrate wrote (calibration.json, overlays)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args->out, "The HTML file to write")->required();
  cmd->add_option("--evaluation", args->evaluation,
                  "An evaluation JSON (evaluate --json); default: evaluation.json in the directory, if present");
  cmd->callback([args] { run(*args); });
}

}  // namespace raves::cli
