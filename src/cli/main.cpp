#include <spdlog/spdlog.h>

#include <cstdlib>
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"raves-calib: targetless LiDAR-camera extrinsic calibration from one point cloud and one image"};
  app.require_subcommand(1);
  // --quiet and --verbose are accepted after the subcommand too (unknown options fall through to the app).
  app.fallthrough();
  bool quiet = false, verbose = false;
  app.add_flag("-q,--quiet", quiet, "Print only errors")->configurable(false);
  app.add_flag("-v,--verbose", verbose, "Print debugging detail")->configurable(false);
  app.parse_complete_callback([&] {
    spdlog::set_pattern("%v");
    spdlog::set_level(quiet ? spdlog::level::err : verbose ? spdlog::level::debug : spdlog::level::info);
  });
  raves::cli::addInfoCommand(app);
  raves::cli::addProjectCommand(app);
  raves::cli::addSimulateCommand(app);
  raves::cli::addCalibrateCommand(app);
  raves::cli::addEvaluateCommand(app);
  raves::cli::addReportCommand(app);
  raves::cli::addExtractCommand(app);
  raves::cli::addMapCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "raves-calib: error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
