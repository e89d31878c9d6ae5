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
