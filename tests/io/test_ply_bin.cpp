#include <gtest/gtest.h>

#include "io_test_helpers.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "test_support.hpp"

using namespace raves;
using raves::test::expectInputError;
using raves::test::writeText;

TEST(Ply, AsciiAnyPropertyOrderOtherElementsSkipped) {
  const auto dir = test::scratchDir();
  const auto path = writeText(dir / "a.ply",
                              "ply\nformat ascii 1.0\ncomment made by hand\nelement camera 1\nproperty float f\n"
                              "property list uchar int ids\nelement vertex 2\nproperty uchar intensity\n"
                              "property double z\nproperty float y\nproperty float x\nproperty uchar red\n"
                              "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                              "3.5 2 10 11\n7 1.25 2 3 255\n8 -1 -2 -3 0\n3 0 1 2\n");
  CloudReadReport report;
  const PointCloud c = readPointCloud(path, {}, &report);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0], Eigen::Vector3f(3, 2, 1.25f));
  EXPECT_EQ(c.points[1], Eigen::Vector3f(-3, -2, -1));
  EXPECT_EQ(c.intensity, (std::vector<float>{7, 8}));
  EXPECT_EQ(report.format, "ply ascii");
  EXPECT_EQ(report.fields, (std::vector<std::string>{"intensity", "z", "y", "x", "red"}));
}

TEST(Ply, BinaryRoundTripWithColour) {
  const auto dir = test::scratchDir();
  const PointCloud cloud = test::sampleCloud(500);
  std::vector<std::array<std::uint8_t, 3>> rgb(cloud.size(), {1, 2, 3});
  writePly(dir / "c.ply", cloud, &rgb);
  CloudReadReport report;
  const PointCloud back = readPointCloud(dir / "c.ply", {}, &report);
  test::expectSameCloud(cloud, back, false);
  EXPECT_EQ(report.format, "ply binary_little_endian");
  EXPECT_EQ(report.fields, (std::vector<std::string>{"x", "y", "z", "intensity", "red", "green", "blue"}));
  PointCloud bare;
  bare.points = {{1, 2, 3}, {4, 5, 6}};
  writePly(dir / "bare.ply", bare);
  test::expectSameCloud(bare, readPointCloud(dir / "bare.ply"));
}

TEST(Ply, BadInputsAreInputErrors) {
  const auto dir = test::scratchDir();
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n";
  expectInputError([&] { readPointCloud(writeText(dir / "t.ply", head + "12345678")); }, "truncated");
  expectInputError([&] { readPointCloud(writeText(dir / "be.ply", "ply\nformat binary_big_endian 1.0\nend_header\n")); },
                   "binary_big_endian");
  expectInputError([&] { readPointCloud(writeText(dir / "n.ply", "PLY\n")); }, "not a PLY");
  expectInputError([&] { readPointCloud(writeText(dir / "ty.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\nend_header\n1\n")); },
                   "unknown type");
  expectInputError([&] { readPointCloud(writeText(dir / "nv.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n")); },
                   "no vertex");
  expectInputError([&] { readPointCloud(writeText(dir / "eh.ply", "ply\nformat ascii 1.0\nelement vertex 1\n")); },
                   "end_header");
}

TEST(Bin, KittiAndFieldListsAndNuscenesNaming) {
  const auto dir = test::scratchDir();
  const std::vector<float> v = {1, 2, 3, 0.5f, 9, 4, 5, 6, 0.25f, 8};
  writeText(dir / "k.bin", std::string(reinterpret_cast<const char*>(v.data()), 8 * sizeof(float)));
  CloudReadReport report;
  PointCloud c = readPointCloud(dir / "k.bin", {}, &report);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[1], Eigen::Vector3f(9, 4, 5));
  EXPECT_EQ(c.intensity, (std::vector<float>{0.5f, 6}));
  EXPECT_EQ(report.format, "kitti bin");

  const std::string five(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
  c = readPointCloud(writeText(dir / "sweep.pcd.bin", five), {}, &report);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.ring, (std::vector<std::uint16_t>{9, 8}));
  EXPECT_EQ(report.format, "nuscenes bin");

  c = readPointCloud(writeText(dir / "raw.bin", five), {parseBinFields("x, y,z,_,time")}, &report);
  EXPECT_EQ(c.points[1], Eigen::Vector3f(4, 5, 6));
  EXPECT_FALSE(c.hasIntensity());
  EXPECT_EQ(c.time, (std::vector<double>{9, 8}));
  EXPECT_EQ(report.fields, (std::vector<std::string>{"x", "y", "z", "_", "time"}));

  expectInputError([&] { readPointCloud(dir / "raw.bin", {parseBinFields("x,y,z")}); }, "not a multiple");
  expectInputError([&] { readPointCloud(dir / "raw.bin"); }, "not a multiple");  // 40 bytes, 16-byte records
  expectInputError([] { parseBinFields("x,y,z,colour"); }, "unknown field 'colour'");
  expectInputError([] { parseBinFields("x,y,intensity"); }, "lacks x, y or z");
  expectInputError([] { parseBinFields("x,y,z,x"); }, "twice");
}
