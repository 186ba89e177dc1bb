// graspsim-cli figures, run as a separate process without a display: every figure of the paper
// is written with its manifest, and its pixels show what the manifest says (the object and the
// palms where the recorded camera projects them, red friction cones when there are contacts,
// purple worst-case arrows when they were drawn), and the grasps are graded as `grasp` grades
// them.
#ifdef GRASPSIM_TEST_RENDERER

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "cli_json.h"
#include "graspsim/render_offscreen/offscreen_renderer.h"
#include "graspsim/render_offscreen/png_file.h"
#include "test_samples.h"

#ifndef GRASPSIM_CLI_PATH
#error "GRASPSIM_CLI_PATH must name the graspsim-cli binary (set in tests/CMakeLists.txt)"
#endif

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using render_offscreen::Image;
using Rgb = std::array<std::uint8_t, 3>;

const Rgb kBackground{0, 0, 0};  // the snapshot's default, which no world changes

struct Pixel {
  double x = 0, y = 0;  ///< y = 0 the top row; may lie outside the image
  bool in_front = false;
};

// Where a world point lands in a width × height image seen through the manifest's camera, as
// Coin draws a perspective camera with its defaults (render_coin/camera.cc sets only position,
// orientation, focal distance and height angle): viewport mapping ADJUST_CAMERA, so the height
// angle spans the image's height when it is wider than tall, and its width otherwise (Coin then
// scales the view volume by 1 / aspect).
Pixel Project(const json& camera, const json& point, int width, int height) {
  const auto& q = camera["quaternion"];
  const Eigen::Quaterniond R_WC(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                q[3].get<double>());
  const auto& c = camera["position"];
  const Eigen::Vector3d p_W(point[0].get<double>(), point[1].get<double>(), point[2].get<double>());
  const Eigen::Vector3d eye(c[0].get<double>(), c[1].get<double>(), c[2].get<double>());
  const Eigen::Vector3d p_C = R_WC.normalized().conjugate() * (p_W - eye);
  const double aspect = static_cast<double>(width) / height;
  const double t = std::tan(0.5 * camera["height_angle"].get<double>());
  const double half_height = aspect >= 1 ? t : t / aspect;
  const double half_width = half_height * aspect;
  const double x_ndc = (p_C.x() / -p_C.z()) / half_width;
  const double y_ndc = (p_C.y() / -p_C.z()) / half_height;
  return Pixel{0.5 * (x_ndc + 1) * width, 0.5 * (1 - y_ndc) * height, p_C.z() < 0};
}

int CountWhere(const Image& image, bool (*test)(const Rgb&)) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) count += test(image.pixel(x, y));
  return count;
}

// The cones are pure red (1, 0, 0), shaded.
bool IsConeRed(const Rgb& c) { return c[0] > 150 && c[1] < 70 && c[2] < 70; }
// The worst-case arrows are (0.6, 0, 0.8), shaded; the hulls' lavender has far more green.
bool IsArrowPurple(const Rgb& c) { return c[0] >= 90 && c[0] <= 200 && c[2] > 140 && c[1] < 60; }

bool UnderInset(const std::vector<render_offscreen::PixelRect>& insets, double x, double y) {
  for (const auto& r : insets)
    if (x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height) return true;
  return false;
}

// Not blank: a rendered, shaded scene has many colours, and a good part of the picture is not
// the empty background (a hand on the mug fills 15-30 % of it, a room all of it).
void ExpectNotBlank(const Image& image) {
  std::set<std::uint32_t> colours;
  int background = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.pixel(x, y);
      colours.insert(c[0] << 16 | c[1] << 8 | c[2]);
      background += c == kBackground;
    }
  EXPECT_GT(colours.size(), 500u);
  EXPECT_LT(background, image.width * image.height * 85 / 100) << "background pixels";
}

// Each landmark in view and not under an inset covers pixels around its projection; returns how
// many were looked at.
int CheckLandmarks(const json& figure, const Image& image) {
  const auto insets =
      render_offscreen::InsetViewports(image.width, image.height, figure["insets"].get<int>());
  int seen = 0;
  for (const json& landmark : figure["landmarks"]) {
    SCOPED_TRACE(landmark["name"].get<std::string>());
    const Pixel p = Project(figure["camera"], landmark["position"], image.width, image.height);
    constexpr int kHalf = 3;
    const bool inside = p.in_front && p.x >= kHalf && p.y >= kHalf && p.x < image.width - kHalf &&
                        p.y < image.height - kHalf;
    // The object is what a grasp figure is about: it must be in view, clear of the insets.
    if (landmark["kind"] == "object" && figure["grasp"] == true) {
      EXPECT_TRUE(inside) << "object at pixel (" << p.x << ", " << p.y << ")";
      EXPECT_FALSE(UnderInset(insets, p.x, p.y)) << "object under an inset";
    }
    if (!inside || UnderInset(insets, p.x, p.y)) continue;
    ++seen;
    int covered = 0;
    const int cx = static_cast<int>(p.x), cy = static_cast<int>(p.y);
    for (int y = cy - kHalf; y <= cy + kHalf; ++y)
      for (int x = cx - kHalf; x <= cx + kHalf; ++x) covered += image.pixel(x, y) != kBackground;
    EXPECT_GT(covered, 0) << "nothing drawn around pixel (" << cx << ", " << cy << ")";
  }
  return seen;
}

struct GraspedQuality {
  bool force_closure = false;
  double epsilon = 0;
};

GraspedQuality GraspCommandQuality(const std::vector<std::string>& extra) {
  std::vector<std::string> args{"grasp", (testing::SourceDir() / "worlds/barrett_mug.xml").string(),
                                "--approach", "250", "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const json report = testing::RunCliJson(args);
  if (!report.contains("quality") || !report["quality"].is_object()) {
    ADD_FAILURE() << "no quality in " << report.dump();
    return {};
  }
  return {report["quality"]["force_closure"].get<bool>(),
          report["quality"]["epsilon"].get<double>()};
}

const json* FindFigure(const json& manifest, const std::string& file) {
  for (const json& figure : manifest["figures"])
    if (figure["file"] == file) return &figure;
  ADD_FAILURE() << "no " << file << " in the manifest";
  return nullptr;
}

TEST(FiguresCommand, EveryFigureShowsWhatItsManifestSays) {
  const fs::path folder = testing::MakeScratchDir() / "figures";  // made by the command
  const testing::RunResult run = testing::RunCli(
      {"figures", "-o", folder.string(), "--worlds", (testing::SourceDir() / "worlds").string()});
  ASSERT_EQ(run.exit_code, 0) << testing::Describe(run);
  EXPECT_EQ(run.err, "");

  std::ifstream manifest_file(folder / "figures.json");
  ASSERT_TRUE(manifest_file) << "no figures.json";
  const json manifest = json::parse(manifest_file);
  std::vector<std::string> files;
  for (const json& figure : manifest["figures"]) files.push_back(figure["file"]);
  EXPECT_EQ(files,
            (std::vector<std::string>{"fig02_robot_library.png", "fig03_obelix_livingroom.png",
                                      "fig09_barrett_mug_top.png", "fig10_barrett_mug_side.png",
                                      "fig11_barrett_mug_rubber.png", "fig12_dlr_mug.png",
                                      "fig13_gripper_mug.png"}));

  for (const json& figure : manifest["figures"]) {
    const std::string file = figure["file"];
    SCOPED_TRACE(file);
    const Image image = render_offscreen::ReadPng(folder / file);
    EXPECT_EQ(image.width, 800);
    EXPECT_EQ(image.height, 600);
    ASSERT_EQ(image.width, figure["width"].get<int>());
    ASSERT_EQ(image.height, figure["height"].get<int>());
    ExpectNotBlank(image);
    EXPECT_GT(CheckLandmarks(figure, image), 0) << "no landmark in view";
    const int red = CountWhere(image, IsConeRed), purple = CountWhere(image, IsArrowPurple);
    if (figure["contacts"].get<int>() > 0) {
      // The robot library's few cones (robots standing on the floor) are seen from afar.
      EXPECT_GT(red, 10) << "cone-red pixels";
    }
    if (figure["indicators"] == true) {
      EXPECT_GT(purple, 30) << "arrow-purple pixels";
    } else if (figure["grasp"] == true) {
      // Without force closure there is no worst-case wrench, and nothing else is purple.
      EXPECT_LT(purple, 5) << "arrow-purple pixels";
    }
    if (figure["grasp"] == true) {
      EXPECT_GT(figure["contacts"].get<int>(), 0);
      EXPECT_EQ(figure["grasp_error"], "");
      EXPECT_TRUE(figure["quality"].is_object());
    }
  }

  // Plastic on the glass mug does not hold; rubber does, graded as `grasp` grades it.
  const GraspedQuality plastic = GraspCommandQuality({});
  EXPECT_FALSE(plastic.force_closure);
  for (const char* file : {"fig09_barrett_mug_top.png", "fig10_barrett_mug_side.png"}) {
    if (const json* figure = FindFigure(manifest, file)) {
      EXPECT_EQ((*figure)["quality"]["force_closure"], false) << file;
      EXPECT_EQ((*figure)["indicators"], false) << file;
    }
  }
  if (const json* rubber = FindFigure(manifest, "fig11_barrett_mug_rubber.png")) {
    const GraspedQuality graded = GraspCommandQuality({"--material", "rubber"});
    EXPECT_TRUE(graded.force_closure);
    EXPECT_EQ((*rubber)["quality"]["force_closure"], true);
    EXPECT_EQ((*rubber)["indicators"], true);
    EXPECT_NEAR((*rubber)["quality"]["epsilon"].get<double>(), graded.epsilon, 1e-6);
  }
}

TEST(FiguresCommand, BadInputIsReportedBeforeAnyFigure) {
  const fs::path folder = testing::MakeScratchDir() / "figures";
  testing::ExpectInputError({"figures", "-o", folder.string(), "--size", "800"}, {"--size"});
  testing::ExpectInputError({"figures", "-o", folder.string(), "--size", "0x600"}, {"--size"});
  testing::ExpectInputError({"figures", "-o", folder.string(), "--worlds", folder.string()},
                            {"robot_library.xml"});
  EXPECT_FALSE(fs::exists(folder)) << "bad input made the output folder";
}

}  // namespace
}  // namespace graspsim

#endif  // GRASPSIM_TEST_RENDERER
