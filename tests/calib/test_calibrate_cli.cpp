#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "test_support.hpp"

using namespace raves;

TEST(CalibrateCli, AnUnknownMatcherIsAOneLineErrorBeforeAnyInputIsRead) {
  const auto dir = test::scratchDir();
  std::ofstream(dir / "empty.png").put('x');  // exists, as the option requires, but is no image
  const std::string inputs = "calibrate --cloud " + (dir / "absent.pcd").string() + " --image " +
                             (dir / "empty.png").string() + " --camera " + (dir / "absent.yaml").string() + " --out " +
                             (dir / "out").string();
  const auto run = test::runCli(inputs + " --matcher surf");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(run.output, "raves-calib: error: --matcher: unknown matcher 'surf': use akaze (default), sift, orb, xfeat "
                        "(with --xfeat-model) or none\n");
  const auto xfeat = test::runCli(inputs + " --matcher xfeat");
  EXPECT_NE(xfeat.exit_code, 0);
  EXPECT_TRUE(test::contains(xfeat.output, "xfeat needs --xfeat-model")) << xfeat.output;
  EXPECT_EQ(std::count(xfeat.output.begin(), xfeat.output.end(), '\n'), 1) << xfeat.output;
}

TEST(CalibrateCli, AGuessTrustOutOfRangeIsAOneLineErrorBeforeAnyInputIsRead) {
  const auto dir = test::scratchDir();
  std::ofstream(dir / "empty.png").put('x');
  const std::string inputs = "calibrate --cloud " + (dir / "absent.pcd").string() + " --image " +
                             (dir / "empty.png").string() + " --camera " + (dir / "absent.yaml").string() + " --out " +
                             (dir / "out").string() + " --initial " + (dir / "absent.json").string();
  for (const char* trust : {"0,0.2", "200,0.2", "3,-1"}) {
    const auto run = test::runCli(inputs + " --initial-trust " + trust);
    EXPECT_NE(run.exit_code, 0) << trust;
    EXPECT_EQ(run.output, "raves-calib: error: --initial-trust: expected DEG,M with 0 < DEG <= 180 and M > 0\n")
        << trust;
  }
  const auto without_guess = test::runCli("calibrate --cloud a.pcd --image " + (dir / "empty.png").string() +
                                          " --camera c.yaml --out o --initial-trust 3,0.2");
  EXPECT_NE(without_guess.exit_code, 0);
  EXPECT_TRUE(test::contains(without_guess.output, "--initial-trust requires --initial")) << without_guess.output;
}
