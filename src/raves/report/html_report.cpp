#include "raves/report/html_report.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "raves/core/error.hpp"
#include "raves/io/calibration_io.hpp"
#include "raves/report/base64.hpp"
#include "raves/report/svg_bar_chart.hpp"
#include "raves/report/weak_directions.hpp"

namespace raves {

namespace {

constexpr const char* kStyle = R"(
body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1100px;color:#222}
h1{margin-bottom:0.2em} h2{border-bottom:1px solid #ccc;padding-bottom:0.2em;margin-top:1.6em}
table{border-collapse:collapse;margin:0.5em 0} td,th{border:1px solid #ddd;padding:3px 8px;text-align:left}
td.n{text-align:right;font-family:monospace} pre{background:#f6f6f6;padding:0.6em;display:inline-block}
.ok{color:#2e7d32} .bad{color:#c62828} .warn{background:#fff3cd;border-left:4px solid #f0ad4e;padding:0.4em 0.8em}
figure{display:inline-block;margin:0.5em;vertical-align:top;max-width:48%} img{max-width:100%;border:1px solid #ccc}
.chart text{font-size:13px;font-family:system-ui,sans-serif}
)";

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string number(double v, const char* format = "%.6g") {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string matrixTable(const Eigen::Matrix4d& m) {
  std::string s = "<pre>";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) s += number(m(r, c), "% 12.7f") + " ";
    s += "\n";
  }
  return s + "</pre>";
}

std::string row(const std::string& name, const std::string& value) {
  return "<tr><th>" + htmlEscape(name) + "</th><td class=\"n\">" + htmlEscape(value) + "</td></tr>";
}

std::string vec(const Eigen::VectorXd& v, const char* format = "%.6f") {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i], format);
  return s + "]";
}

std::string transformSection(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd aa(T.rotation());
  std::string s = "<h2>Transform</h2><p>T_camera_lidar maps LiDAR points into the camera frame "
                  "(p_camera = R p_lidar + t; camera x right, y down, z forward).</p>";
  s += "<table><tr><th>T_camera_lidar (4x4)</th><th>T_lidar_camera (inverse)</th></tr><tr><td>" +
       matrixTable(T.matrix()) + "</td><td>" + matrixTable(T.inverse().matrix()) + "</td></tr></table><table>";
  s += row("translation t (m)", vec(T.translation()));
  s += row("quaternion (x, y, z, w)", vec(quaternionXYZW(T.rotation())));
  s += row("quaternion (w, x, y, z)", vec(quaternionWXYZ(T.rotation())));
  s += row("roll, pitch, yaw (deg; R = Rz Ry Rx)", vec(rollPitchYaw(T.rotation()) * kRadToDeg, "%.4f"));
  s += row("axis-angle: axis", vec(aa.axis()));
  s += row("axis-angle: angle (deg)", number(aa.angle() * kRadToDeg, "%.4f"));
  s += row("rotation vector (rad)", vec(aa.axis() * aa.angle()));
  s += row("translation of the camera in the LiDAR frame (m)", vec(T.inverse().translation()));
  return s + "</table>";
}

std::string uncertaintySection(const CalibrationResult& r) {
  std::string s = "<h2>Uncertainty</h2>";
  const auto sd = r.standardDeviations();
  if (!sd || !r.covariance) return s + "<p>No covariance was estimated.</p>";
  s += "<p>One standard deviation per camera axis, from the final weighted Hessian.</p><h3>Rotation</h3>";
  std::vector<Bar> rot, trans;
  const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    rot.push_back({std::string("about ") + axes[k], (*sd)[k], (*sd)[k] > kWeakRotationDeg});
    trans.push_back({std::string("along ") + axes[k], 100 * (*sd)[3 + k], (*sd)[3 + k] > kWeakTranslationM});
  }
  s += svgBarChart(rot, "deg", kWeakRotationDeg) + "<h3>Translation</h3>" +
       svgBarChart(trans, "cm", 100 * kWeakTranslationM);
  s += "<h3>Weakest directions</h3>";
  for (const auto& d : weakestDirections(*r.covariance))
    s += std::string(d.weak ? "<p class=\"warn\">" : "<p>") + htmlEscape(d.description) + "</p>";
  return s;
}

std::string countsSection(const CalibrationResult& r) {
  std::string s = "<h2>Features</h2>";
  if (r.feature_counts.empty()) return s + "<p>No feature counts recorded.</p>";
  std::vector<Bar> bars;
  for (const auto& [kind, count] : r.feature_counts) bars.push_back({kind, double(count), false});
  return s + svgBarChart(bars, "");
}

std::string timingSection(const CalibrationResult& r) {
  std::string s = "<h2>Timings</h2>";
  if (r.stage_seconds.empty()) return s + "<p>No timings recorded.</p>";
  std::vector<Bar> bars;
  double total = 0;
  for (const auto& [stage, seconds] : r.stage_seconds) {
    bars.push_back({stage, seconds, false});
    total += seconds;
  }
  return s + svgBarChart(bars, "s") + "<p>Total " + number(total, "%.2f") + " s.</p>";
}

std::string imagesSection(const std::filesystem::path& dir) {
  std::string s = "<h2>Overlays and contributions</h2>";
  for (const auto& [file, caption] : kReportImages) {
    const auto path = dir / file;
    if (!std::filesystem::is_regular_file(path)) {
      s += "<p>" + htmlEscape(std::string(file)) + " is missing.</p>";
      continue;
    }
    s += "<figure><img alt=\"" + htmlEscape(caption) + "\" src=\"data:image/png;base64," +
         base64Encode(readText(path)) + "\"><figcaption>" + htmlEscape(caption) + "</figcaption></figure>";
  }
  return s;
}

std::string jsonValue(const nlohmann::json& v) {
  if (v.is_number_float()) return number(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string jsonTable(const nlohmann::json& j) {
  std::string s = "<table>";
  for (const auto& [key, value] : j.items()) s += row(key, jsonValue(value));
  return s + "</table>";
}

std::string inputsSection(const std::filesystem::path& dir) {
  std::string s = "<h2>Inputs</h2>";
  const auto path = dir / kInputsFileName;
  if (!std::filesystem::is_regular_file(path)) return s + "<p>Not recorded (no inputs.json).</p>";
  const auto j = nlohmann::json::parse(readText(path), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return s + "<p>inputs.json is not a JSON object.</p>";
  return s + jsonTable(j);
}

std::string evaluationSection(const std::filesystem::path& dir, const std::optional<std::filesystem::path>& given) {
  const auto path = given.value_or(dir / kEvaluationFileName);
  if (!given && !std::filesystem::is_regular_file(path)) return "";
  if (!std::filesystem::is_regular_file(path)) throw InputError(path.string(), "no such file");
  const auto j = nlohmann::json::parse(readText(path), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path.string(), "not a JSON object");
  return "<h2>Evaluation</h2><p>From " + htmlEscape(path.filename().string()) + ".</p>" + jsonTable(j);
}

}  // namespace

std::string calibrationReportHtml(const std::filesystem::path& dir, const std::optional<std::filesystem::path>& evaluation) {
  const CalibrationResult r = readCalibration(dir / "calibration.json");
  std::string s = "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>raves-calib report</title>"
                  "<style>" + std::string(kStyle) + "</style></head><body><h1>Calibration report</h1>";
  s += r.ok ? "<p class=\"ok\"><b>Status: ok</b></p>"
            : "<p class=\"bad\"><b>Status: failed</b>: " + htmlEscape(r.failure_reason) + "</p>";
  for (const auto& w : r.warnings) s += "<p class=\"warn\">" + htmlEscape(w) + "</p>";
  s += inputsSection(dir) + transformSection(r.T_camera_lidar) + uncertaintySection(r) + countsSection(r) +
       imagesSection(dir) + timingSection(r);
  if (!r.statistics.empty()) {
    s += "<h2>Statistics</h2><table>";
    for (const auto& [name, value] : r.statistics) s += row(name, number(value));
    s += "</table>";
  }
  s += evaluationSection(dir, evaluation);
  return s + "</body></html>\n";
}

}  // namespace raves
