// The HTML report: exact base64, plain-words weak directions, every section from a calibration directory, and
// a render in headless Chromium with all images decoded.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "raves/core/calibration_result.hpp"
#include "raves/io/calibration_io.hpp"
#include "raves/io/image_io.hpp"
#include "raves/report/base64.hpp"
#include "raves/report/html_report.hpp"
#include "raves/report/weak_directions.hpp"
#include "test_support.hpp"

namespace raves {
namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(base64Encode(""), "");
  EXPECT_EQ(base64Encode("f"), "Zg==");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Encode("foo"), "Zm9v");
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64Encode(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(WeakDirections, NamesTheWeakAxisAndItsSize) {
  Matrix6d cov = Matrix6d::Zero();
  cov.diagonal() << std::pow(0.05 * kDegToRad, 2), std::pow(0.05 * kDegToRad, 2), std::pow(0.1 * kDegToRad, 2),
      std::pow(0.005, 2), std::pow(0.005, 2), std::pow(0.06, 2);
  const auto d = weakestDirections(cov);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_FALSE(d[0].rotation);  // 6 cm along z is the weakest relative to its threshold
  EXPECT_TRUE(d[0].weak);
  EXPECT_NEAR(d[0].standard_deviation, 0.06, 1e-12);
  EXPECT_NEAR(std::abs(d[0].axis.z()), 1.0, 1e-12);
  EXPECT_NE(d[0].description.find("forward"), std::string::npos);
  EXPECT_NE(d[0].description.find("6.0 cm"), std::string::npos);
  EXPECT_TRUE(d[1].rotation);
  EXPECT_FALSE(d[1].weak);
  EXPECT_NEAR(d[1].standard_deviation, 0.1, 1e-9);
  EXPECT_NE(d[1].description.find("optical axis"), std::string::npos);
}

// A calibration directory as calibrate writes it, with an evaluation beside it.
std::filesystem::path writeCalibrationDir() {
  const auto dir = test::scratchDir();
  CalibrationResult r;
  r.ok = true;
  r.T_camera_lidar.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  r.T_camera_lidar.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  Matrix6d cov = Matrix6d::Zero();
  cov.diagonal() << 1e-6, 2e-6, 3e-6, 1e-4, 2e-4, 9e-4;  // 3 cm along z: weak
  r.covariance = cov;
  r.feature_counts = {{"depth_edge", 1200}, {"intensity_edge", 340}};
  r.stage_seconds = {{"load", 0.5}, {"search", 3.25}, {"refine", 1.5}};
  r.statistics = {{"alignment_score", 0.42}};
  r.warnings = {"translation along z is weakly observed"};
  writeCalibrationJson(dir / "calibration.json", r);
  for (const auto& [file, caption] : kReportImages) {
    ImageU8 image(64, 48, 3, 90);
    for (int x = 0; x < 64; ++x) image.at(x, 24, 1) = 255;
    writeImage(dir / file, image);
  }
  std::ofstream(dir / kEvaluationFileName) << R"({"rotation_error_deg": 0.125, "nre_px": 3.5})";
  std::ofstream(dir / kInputsFileName) << R"({"image": "scene/image.png", "clouds": ["scene/cloud.pcd"]})";
  return dir;
}

TEST(HtmlReport, HasEverySectionAndEmbedsTheImages) {
  const auto dir = writeCalibrationDir();
  const std::string html = calibrationReportHtml(dir);
  for (const char* needle : {"Status: ok", "scene/image.png", "T_lidar_camera", "quaternion (x, y, z, w)",
                             "roll, pitch, yaw", "<svg", "depth_edge", "1200", "search", "3.25", "rotation_error_deg",
                             "0.125", "Weakest directions", "class=\"warn\"", "forward", "alignment_score"})
    EXPECT_NE(html.find(needle), std::string::npos) << needle;
  const std::regex image("<img [^>]*src=\"data:image/png;base64,[A-Za-z0-9+/=]+\"");
  EXPECT_EQ(std::distance(std::sregex_iterator(html.begin(), html.end(), image), std::sregex_iterator()), 3);
  EXPECT_EQ(html.find("http"), html.find("http://www.w3.org/2000/svg"));  // nothing fetched from outside
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(HtmlReport, CommandLineWritesTheFile) {
  const auto dir = writeCalibrationDir();
  const auto out = dir / "report.html";
  const std::string cmd = test::cliPath().string() + " report --quiet --calibration " + dir.string() + " --out " +
                          out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(slurp(out), calibrationReportHtml(dir));
  const std::string missing = test::cliPath().string() + " report --calibration " + (dir / "nope").string() +
                              " --out " + out.string() + " 2>/dev/null";
  EXPECT_NE(std::system(missing.c_str()), 0);
}

TEST(HtmlReport, RendersInHeadlessChromiumWithEveryImageLoaded) {
  const std::filesystem::path chromium = "/usr/bin/chromium";
  if (!std::filesystem::exists(chromium)) GTEST_SKIP() << "/usr/bin/chromium is absent: skipped";
  const auto dir = writeCalibrationDir();
  // The report has no scripts; a copy gets one that writes what the browser made of it into the DOM.
  std::string html = calibrationReportHtml(dir);
  html.insert(html.rfind("</body>"),
              "<script>addEventListener('load',()=>{const i=[...document.images];"
              "document.body.insertAdjacentHTML('beforeend','<p id=\"probe\">images '+i.length+' loaded '+"
              "i.filter(x=>x.complete&&x.naturalWidth>0).length+' svgs '+document.querySelectorAll('svg').length+"
              "' width '+document.body.scrollWidth+'</p>')});</script>");
  const auto page = dir / "probe.html", dom = dir / "dom.html";
  std::ofstream(page) << html;
  const std::string cmd = chromium.string() + " --headless --no-sandbox --disable-gpu --user-data-dir=" +
                          (dir / "profile").string() + " --virtual-time-budget=5000 --dump-dom file://" +
                          page.string() + " > " + dom.string() + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string rendered = slurp(dom);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(rendered, m, std::regex("images (\\d+) loaded (\\d+) svgs (\\d+) width (\\d+)")))
      << rendered.substr(0, 500);
  EXPECT_EQ(m[1], "3");
  EXPECT_EQ(m[2], "3");
  EXPECT_EQ(m[3], "4");  // rotation, translation, features, timings
  EXPECT_GT(std::stoi(m[4]), 0);
}

}  // namespace
}  // namespace raves
