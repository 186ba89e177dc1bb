// graspsim-cli render, run as a separate process with no display: the PNG it writes is read back
// and its pixels checked against what the scene holds (the mug where the world puts it, red
// friction cones after a grasp, the purple worst-case wrench of a force-closure grasp).
#ifdef GRASPSIM_TEST_RENDERER
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_json.h"
#include "graspsim/render_offscreen/png_file.h"
#include "test_samples.h"

namespace graspsim {
namespace {

using render_offscreen::Image;
using testing::ExpectInputError;
using testing::RunCli;

std::string World(const char* name) { return (testing::SourceDir() / "worlds" / name).string(); }

int CountPixels(const Image& image, bool (*match)(int r, int g, int b)) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.pixel(x, y);
      count += match(p[0], p[1], p[2]);
    }
  return count;
}

bool Red(int r, int g, int b) { return r > 150 && g < 70 && b < 70; }
bool Purple(int r, int g, int b) { return r > 90 && r < 210 && b > 140 && g < 60; }
bool NotBackground(int r, int g, int b) { return r + g + b > 30; }

Image Render(const std::vector<std::string>& args, std::string* out = nullptr) {
  const auto dir = testing::MakeScratchDir();
  const std::string png = (dir / "out.png").string();
  std::vector<std::string> command = {"render"};
  command.insert(command.end(), args.begin(), args.end());
  command.insert(command.end(), {"-o", png});
  const auto run = RunCli(command);
  EXPECT_EQ(run.exit_code, 0) << testing::Describe(run);
  if (out) *out = run.out;
  return render_offscreen::ReadPng(png);
}

TEST(CliRender, TopViewOfTheMugShowsTheMugWhereItStands) {
  // Straight down from 500 mm above the mug's axis (the origin): the mug's rim circle sits in
  // the middle of the picture.
  std::string out;
  const Image image = Render(
      {World("barrett_mug.xml"), "--size", "400x300", "--camera", "(0 0 0 1)[0 0 500]"}, &out);
  ASSERT_EQ(image.width, 400);
  ASSERT_EQ(image.height, 300);
  EXPECT_NE(out.find("400x300, 10 bodies, 0 contacts"), std::string::npos) << out;
  int centre = 0;
  for (int y = 140; y < 160; ++y)
    for (int x = 190; x < 210; ++x) {
      const auto p = image.pixel(x, y);
      centre += NotBackground(p[0], p[1], p[2]);
    }
  EXPECT_EQ(centre, 400);
  EXPECT_EQ(CountPixels(image, Red), 0);  // no contacts, no cones
  const auto corner = image.pixel(2, 298);
  EXPECT_FALSE(NotBackground(corner[0], corner[1], corner[2]));
}

TEST(CliRender, AGraspDrawsConesAndARubberGraspItsWorstCaseWrench) {
  std::string out;
  const Image plastic = Render({World("barrett_mug.xml"), "--grasp", "--approach", "250",
                                "--camera", "(0 0 0 1)[0 -20 500]", "--projection", "force"},
                               &out);
  EXPECT_NE(out.find("5 contacts, not force closure"), std::string::npos) << out;
  EXPECT_GT(CountPixels(plastic, Red), 50);
  EXPECT_EQ(CountPixels(plastic, Purple), 0);
  const Image rubber = Render({World("barrett_mug.xml"), "--grasp", "--approach", "250",
                               "--material", "rubber", "--camera", "(0 0 0 1)[0 -20 500]"},
                              &out);
  EXPECT_NE(out.find("5 contacts, epsilon 0.29"), std::string::npos) << out;
  EXPECT_GT(CountPixels(rubber, Purple), 100);
  // Wider cones with rubber's µ ≈ 1 than with plastic's 0.2.
  EXPECT_GT(CountPixels(rubber, Red), 2 * CountPixels(plastic, Red));
}

TEST(CliRender, BadInputIsReportedAndNoFileIsWritten) {
  const auto dir = testing::MakeScratchDir();
  const std::string png = (dir / "out.png").string();
  ExpectInputError({"render", World("barrett_mug.xml"), "-o", png, "--size", "800"},
                   {"--size", "\"800\""});
  ExpectInputError({"render", World("barrett_mug.xml"), "-o", png, "--projection", "force"},
                   {"--projection", "needs --grasp"});
  ExpectInputError({"render", World("barrett_mug.xml"), "-o", png, "--camera", "(0 0 1)[0 0 0]"},
                   {"--camera"});
  ExpectInputError({"render", World("barrett_mug.xml"), "-o", png, "--view-all", "--camera",
                    "(0 0 0 1)[0 0 500]"},
                   {"--view-all"});
  ExpectInputError({"render", World("barrett_mug.xml"), "-o", (dir / "no/such/dir/x.png").string()},
                   {"no/such/dir"});
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace graspsim
#endif  // GRASPSIM_TEST_RENDERER
