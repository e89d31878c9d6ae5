#pragma once
// One self-contained HTML page for one calibration output directory: calibration.json, the images calibrate
// writes beside it (overlay_initial.png, overlay_refined.png, contribution_heatmap.png, embedded as base64),
// inputs.json when present, and an evaluation JSON (raves-calib evaluate --json) when present. No scripts and
// no external resources, so the file can be mailed or archived alone.
#include <filesystem>
#include <optional>
#include <string>

namespace raves {

/// Names of the files the report reads from the calibration directory.
inline constexpr const char* kReportImages[][2] = {{"overlay_initial.png", "Before: the first estimate"},
                                                   {"overlay_refined.png", "After: the refined extrinsic"},
                                                   {"contribution_heatmap.png", "Feature contribution heat map"}};
inline constexpr const char* kEvaluationFileName = "evaluation.json";
inline constexpr const char* kInputsFileName = "inputs.json";

/// `evaluation`: an evaluation JSON; absent: DIR/evaluation.json when it exists. Throws InputError when
/// calibration.json is missing or unreadable, or a given evaluation file is not JSON. Missing images are
/// reported in the page, not as errors.
std::string calibrationReportHtml(const std::filesystem::path& calibration_dir,
                                  const std::optional<std::filesystem::path>& evaluation = std::nullopt);

}  // namespace raves
