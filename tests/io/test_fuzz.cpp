// Randomised robustness: mutated and truncated files must either read or throw InputError, never crash,
// hang, allocate without bound or throw anything else (the suite also runs under ASan + UBSan).
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "io_test_helpers.hpp"
#include "raves/io/calibration_io.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/extrinsic_io.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "test_support.hpp"

using namespace raves;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// One random corruption: truncation, byte flips, insertions, deleted spans, or a header number made extreme.
std::string mutate(std::string s, std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n ? n - 1 : 0)(rng); };
  const int kind = int(pick(5));
  if (s.empty()) return "x";
  if (kind == 0) return s.substr(0, pick(s.size()));
  if (kind == 1) {
    for (std::size_t k = 1 + pick(8); k > 0; --k) s[pick(s.size())] = char(pick(256));
  } else if (kind == 2) {
    s.insert(pick(s.size()), std::string(1 + pick(16), char(pick(256))));
  } else if (kind == 3) {
    const std::size_t at = pick(s.size());
    s.erase(at, 1 + pick(64));
  } else {
    // A number in the first 400 bytes (the header) replaced by a boundary value.
    static const char* extremes[] = {"0", "1", "-1", "4294967295", "4294967296", "1099511627776", "99999999999999999999",
                                     "nan", "1e308", "2147483647", "3"};
    const std::size_t limit = std::min<std::size_t>(s.size(), 400);
    for (int tries = 0; tries < 20; ++tries) {
      std::size_t at = pick(limit);
      if (!std::isdigit(static_cast<unsigned char>(s[at]))) continue;
      std::size_t end = at;
      while (at > 0 && std::isdigit(static_cast<unsigned char>(s[at - 1]))) --at;
      while (end < s.size() && std::isdigit(static_cast<unsigned char>(s[end]))) ++end;
      s.replace(at, end - at, extremes[pick(std::size(extremes))]);
      break;
    }
  }
  return s;
}

/// Runs `read` on each mutation of `original`; only InputError may escape it.
template <typename Read>
void fuzz(const std::filesystem::path& path, const std::string& original, int iterations, std::mt19937& rng, Read read) {
  for (int i = 0; i < iterations; ++i) {
    // A fresh name each time: rewriting one file in place makes ext4 flush it, which is slow.
    const auto file = path.parent_path() / (path.stem().string() + std::to_string(i) + path.extension().string());
    test::writeText(file, mutate(original, rng));
    try {
      read(file);
    } catch (const InputError&) {
    } catch (const std::exception& e) {
      FAIL() << file.filename() << ": unexpected " << typeid(e).name() << ": " << e.what();
    }
    std::filesystem::remove(file);
  }
}

}  // namespace

TEST(Fuzz, PointCloudReadersOnlyThrowInputError) {
  const auto dir = test::scratchDir();
  std::mt19937 rng(20240611);
  const PointCloud cloud = test::sampleCloud(40);
  writePcd(dir / "a.pcd", cloud, PcdEncoding::Ascii);
  writePcd(dir / "b.pcd", cloud, PcdEncoding::Binary);
  writePcd(dir / "c.pcd", cloud, PcdEncoding::BinaryCompressed);
  writePly(dir / "d.ply", cloud);
  test::writeText(dir / "e.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int idx\nelement vertex 2\n"
                                 "property float x\nproperty float y\nproperty float z\nproperty uchar intensity\n"
                                 "end_header\n3 0 1 2\n1 2 3 4\n5 6 7 8\n");
  const auto readCloud = [](const std::filesystem::path& p) {
    CloudReadReport report;
    const PointCloud c = readPointCloud(p, {}, &report);
    EXPECT_EQ(c.size() + report.dropped_non_finite, report.points_in_file);
  };
  for (const char* name : {"a.pcd", "b.pcd", "c.pcd", "d.ply", "e.ply"}) {
    const auto extension = std::filesystem::path(name).extension().string();
    fuzz(dir / (std::string("mutant") + extension), slurp(dir / name), 800, rng, readCloud);
  }
  const std::string kitti = slurp(dir / "b.pcd").substr(0, 16 * 40);
  fuzz(dir / "mutant.bin", kitti, 200, rng, readCloud);
}

TEST(Fuzz, CalibrationFileReadersOnlyThrowInputError) {
  const auto dir = test::scratchDir();
  std::mt19937 rng(7);
  CalibrationResult r;
  r.ok = true;
  r.covariance = Matrix6d::Identity();
  r.statistics = {{"score", 1.0}};
  writeCalibrationJson(dir / "c.json", r);
  writeCalibrationYaml(dir / "c.yaml", r);
  writeCameraInfoYaml(dir / "cam.yaml", PinholeCamera(640, 480, 500, 500, 320, 240, {0.1, 0.01, 0, 0, 0}));
  const std::string kitti = "P2: 700 0 600 45 0 700 180 -0.3 0 0 1 0.005\nR0_rect: 1 0 0 0 1 0 0 0 1\n"
                            "Tr_velo_to_cam: 0 -1 0 0 0 0 -1 0 1 0 0 0\n";
  const std::string opencv = "%YAML:1.0\n---\nimage_width: 64\nimage_height: 48\ncamera_matrix: !!opencv-matrix\n"
                             "   rows: 3\n   cols: 3\n   dt: d\n   data: [ 50., 0., 32., 0., 50., 24., 0., 0., 1. ]\n";
  const auto all = [](const std::filesystem::path& p) {
    try {
      readExtrinsic(p);
    } catch (const InputError&) {
    }
    try {
      readCalibration(p);
    } catch (const InputError&) {
    }
    readCamera(p, ImageSize{640, 480});
  };
  for (const auto& text : {slurp(dir / "c.json"), slurp(dir / "c.yaml"), slurp(dir / "cam.yaml"), kitti, opencv})
    fuzz(dir / "mutant.txt", text, 150, rng, all);
}
