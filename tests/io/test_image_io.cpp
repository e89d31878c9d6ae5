#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "io_test_helpers.hpp"
#include "raves/io/image_io.hpp"
#include "test_support.hpp"

using namespace raves;
using raves::test::expectInputError;

TEST(ImageIo, PngRoundTripGreyAndColour) {
  const auto dir = test::scratchDir();
  ImageU8 grey(7, 5, 1), colour(4, 3, 3);
  for (std::size_t i = 0; i < grey.data.size(); ++i) grey.data[i] = std::uint8_t(i * 7);
  for (std::size_t i = 0; i < colour.data.size(); ++i) colour.data[i] = std::uint8_t(255 - i);
  writeImage(dir / "g.png", grey);
  writeImage(dir / "c.png", colour);
  const ImageU8 g = readImage(dir / "g.png"), c = readImage(dir / "c.png");
  EXPECT_EQ(g.channels, 1);
  EXPECT_EQ(g.data, grey.data);
  EXPECT_EQ(c.channels, 3);
  EXPECT_EQ(c.width, 4);
  EXPECT_EQ(c.data, colour.data);
  writeImage(dir / "c.jpg", colour);
  EXPECT_EQ(readImage(dir / "c.jpg").channels, 3);
}

TEST(ImageIo, SixteenBitAndAlpha) {
  const auto dir = test::scratchDir();
  cv::Mat deep(10, 100, CV_16U);
  for (int i = 0; i < 1000; ++i) deep.at<std::uint16_t>(i / 100, i % 100) = std::uint16_t(i < 999 ? i * 4 : 65535);
  cv::imwrite((dir / "d.png").string(), deep);
  const ImageU8 d = readImage(dir / "d.png");
  EXPECT_EQ(d.channels, 1);
  EXPECT_EQ(d.at(0, 0), 0);
  EXPECT_EQ(d.at(99, 9), 255);         // the hot pixel saturates
  EXPECT_EQ(d.at(49, 4), 115);  // 449 * 4 scaled by 255 / (998 * 4), the 99.9th percentile
  cv::Mat bgra(2, 2, CV_8UC4, cv::Scalar(10, 20, 30, 40));
  cv::imwrite((dir / "a.png").string(), bgra);
  const ImageU8 a = readImage(dir / "a.png");
  EXPECT_EQ(a.channels, 3);
  EXPECT_EQ(a.at(1, 1, 2), 30);
}

TEST(ImageIo, Errors) {
  const auto dir = test::scratchDir();
  expectInputError([&] { readImage(dir / "none.png"); }, "no such file");
  expectInputError([&] { readImage(test::writeText(dir / "bad.png", "not an image")); }, "cannot decode");
  expectInputError([&] { writeImage(dir / "x.tga", ImageU8(2, 2)); }, "extension");
  expectInputError([&] { writeImage(dir / "no/such/dir/x.png", ImageU8(2, 2)); }, "cannot write");
}
