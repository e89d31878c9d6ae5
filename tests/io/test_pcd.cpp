#include <gtest/gtest.h>

#include <cstring>

#include "io_test_helpers.hpp"
#include "raves/io/point_cloud_io.hpp"
#include "test_support.hpp"

using namespace raves;
using raves::test::expectInputError;
using raves::test::writeText;

namespace {
const std::string kHeaderStart = "# .PCD v0.7\nVERSION 0.7\n";
}

TEST(Pcd, AsciiExactValuesWithAliasesAndArrayFieldsSkipped) {
  const auto dir = test::scratchDir();
  // A COUNT 3 field before x must be skipped as three values; "reflectivity" and "line" are aliases.
  const auto path = writeText(dir / "a.pcd", kHeaderStart +
                                                 "FIELDS normal x y z reflectivity line\nSIZE 4 4 4 8 1 2\n"
                                                 "TYPE F F F F U U\nCOUNT 3 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                                                 "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                                                 "9 9 9 1.5 -2.25 3 200 7\n\n9 9 9 4 5 6 0 15\n");
  CloudReadReport report;
  const PointCloud c = readPointCloud(path, {}, &report);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0], Eigen::Vector3f(1.5f, -2.25f, 3.f));
  EXPECT_EQ(c.points[1], Eigen::Vector3f(4.f, 5.f, 6.f));
  EXPECT_EQ(c.intensity, (std::vector<float>{200.f, 0.f}));
  EXPECT_EQ(c.ring, (std::vector<std::uint16_t>{7, 15}));
  EXPECT_FALSE(c.hasTime());
  EXPECT_EQ(report.format, "pcd ascii");
  EXPECT_EQ(report.fields, (std::vector<std::string>{"normal", "x", "y", "z", "reflectivity", "line"}));
  EXPECT_EQ(report.points_in_file, 2u);
}

TEST(Pcd, BinaryMixedTypesAndIntegerNanosecondTime) {
  const auto dir = test::scratchDir();
  std::string data;
  auto put = [&](auto v) { data.append(reinterpret_cast<const char*>(&v), sizeof v); };
  // x F8, y I2, z I1, pad U4 x2 (skipped), intensity U2, offset_time U4 (nanoseconds), laser_id U1
  for (int i = 0; i < 3; ++i) {
    put(double(i) + 0.5);
    put(std::int16_t(-300 * i));
    put(std::int8_t(-5 + i));
    put(std::uint32_t(0xdeadbeef));
    put(std::uint32_t(0xdeadbeef));
    put(std::uint16_t(1000 + i));
    put(std::uint32_t(50'000'000u * i));
    put(std::uint8_t(31 - i));
  }
  const auto path = writeText(dir / "b.pcd", kHeaderStart +
                                                 "FIELDS x y z _ intensity offset_time laser_id\nSIZE 8 2 1 4 2 4 1\n"
                                                 "TYPE F I I U U U U\nCOUNT 1 1 1 2 1 1 1\nWIDTH 3\nHEIGHT 1\n"
                                                 "POINTS 3\nDATA binary\n" + data);
  const PointCloud c = readPointCloud(path);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.points[2], Eigen::Vector3f(2.5f, -600.f, -3.f));
  EXPECT_EQ(c.intensity[1], 1001.f);
  EXPECT_EQ(c.ring, (std::vector<std::uint16_t>{31, 30, 29}));
  EXPECT_EQ(c.time, (std::vector<double>{0.0, 0.05, 0.1}));
}

TEST(Pcd, AbsoluteSecondsBecomeRelative) {
  const auto dir = test::scratchDir();
  const auto path = writeText(dir / "t.pcd", kHeaderStart +
                                                 "FIELDS x y z timestamp\nSIZE 4 4 4 8\nTYPE F F F F\n"
                                                 "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n0 0 1 1700000000.25\n0 0 1 1700000000.5\n");
  EXPECT_EQ(readPointCloud(path).time, (std::vector<double>{0.0, 0.25}));
}

TEST(Pcd, RoundTripAllEncodings) {
  const auto dir = test::scratchDir();
  const PointCloud cloud = test::sampleCloud(1000);
  for (auto [encoding, name] : {std::pair{PcdEncoding::Ascii, "pcd ascii"}, {PcdEncoding::Binary, "pcd binary"},
                                {PcdEncoding::BinaryCompressed, "pcd binary_compressed"}}) {
    const auto path = dir / (std::string(name).substr(4) + ".pcd");
    writePcd(path, cloud, encoding);
    CloudReadReport report;
    test::expectSameCloud(cloud, readPointCloud(path, {}, &report));
    EXPECT_EQ(report.format, name);
    EXPECT_EQ(report.fields, (std::vector<std::string>{"x", "y", "z", "intensity", "ring", "time"}));
  }
  // Positions only, and an empty cloud.
  PointCloud bare;
  bare.points = {{1, 2, 3}};
  writePcd(dir / "bare.pcd", bare, PcdEncoding::BinaryCompressed);
  test::expectSameCloud(bare, readPointCloud(dir / "bare.pcd"));
  writePcd(dir / "empty.pcd", PointCloud{}, PcdEncoding::BinaryCompressed);
  EXPECT_TRUE(readPointCloud(dir / "empty.pcd").empty());
}

TEST(Pcd, NonFinitePointsAreDroppedAndCounted) {
  const auto dir = test::scratchDir();
  const auto path = writeText(dir / "n.pcd", kHeaderStart +
                                                 "FIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nWIDTH 4\nHEIGHT 1\n"
                                                 "POINTS 4\nDATA ascii\n1 2 3 4\nnan 0 0 1\n0 inf 0 1\n5 6 7 nan\n");
  CloudReadReport report;
  const PointCloud c = readPointCloud(path, {}, &report);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(report.points_in_file, 4u);
  EXPECT_EQ(report.dropped_non_finite, 3u);
}

TEST(Pcd, BadInputsAreInputErrors) {
  const auto dir = test::scratchDir();
  const std::string fields = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
  auto pcd = [&](const std::string& name, const std::string& text) { return writeText(dir / name, text); };
  expectInputError([&] { readPointCloud(dir / "missing.pcd"); }, "no such file");
  expectInputError([&] { readPointCloud(pcd("h.pcd", kHeaderStart + fields + "WIDTH 5\nHEIGHT 1\nPOINTS 5\nDATA ascii\n1 2 3\n")); },
                   "truncated");
  expectInputError([&] { readPointCloud(pcd("b.pcd", kHeaderStart + fields + "WIDTH 5\nHEIGHT 1\nDATA binary\n123456789012")); },
                   "truncated");
  expectInputError([&] { readPointCloud(pcd("huge.pcd", kHeaderStart + fields +
                                                              "WIDTH 4000000000000\nHEIGHT 1000\nDATA binary\n")); },
                   "implausibly large");
  expectInputError([&] { readPointCloud(pcd("lie.pcd", kHeaderStart + fields + "WIDTH 3\nHEIGHT 1\nPOINTS 9\nDATA binary\n")); },
                   "differs");
  expectInputError([&] { readPointCloud(pcd("t.pcd", kHeaderStart + "FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 2 3\n")); },
                   "unsupported TYPE");
  expectInputError([&] { readPointCloud(pcd("noxyz.pcd", kHeaderStart + "FIELDS a b\nSIZE 4 4\nTYPE F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 2\n")); },
                   "no x, y and z");
  expectInputError([&] { readPointCloud(pcd("col.pcd", kHeaderStart + fields + "WIDTH 1\nHEIGHT 1\nDATA ascii\n1 2\n")); },
                   "has 2 values, expected 3");
  expectInputError([&] { readPointCloud(pcd("word.pcd", kHeaderStart + fields + "WIDTH 1\nHEIGHT 1\nDATA ascii\n1 two 3\n")); },
                   "not a number");
  expectInputError([&] { readPointCloud(pcd("nodata.pcd", kHeaderStart + fields + "WIDTH 1\n")); }, "DATA");
  expectInputError([&] { readPointCloud(pcd("enc.pcd", kHeaderStart + fields + "WIDTH 1\nHEIGHT 1\nDATA zip\n")); }, "DATA 'zip'");
  expectInputError([&] { readPointCloud(pcd("junk.pcd", "\x89PNG\r\n\x1a\n garbage")); }, "not a PCD file");
  // binary_compressed whose size header claims 1 GB from 10 bytes.
  std::string sizes(8, '\0');
  const std::uint32_t claimed[2] = {2, 1u << 30};
  std::memcpy(sizes.data(), claimed, 8);
  expectInputError([&] { readPointCloud(pcd("bomb.pcd", kHeaderStart + "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 89478485\n"
                                                            "HEIGHT 1\nDATA binary_compressed\n" + sizes + "ab")); },
                   "binary_compressed");
  expectInputError([&] { readPointCloud(pcd("x.xyz", "1 2 3\n")); }, "unknown point cloud extension");
}
