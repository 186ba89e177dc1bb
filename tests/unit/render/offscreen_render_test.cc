// Rendered pixels of hand-made snapshots, with no display (ctest sets DISPLAY empty; SetUp unsets
// it too). Each test computes where its geometry projects from the camera and looks there.
#include <cstdlib>

#include <gtest/gtest.h>

#include "graspsim/common/error.h"
#include "graspsim/render_offscreen/offscreen_renderer.h"
#include "render_test_support.h"

namespace graspsim::render_test {
namespace {

using render_offscreen::OffscreenRenderer;
using render_offscreen::RenderToImage;

constexpr std::array<std::uint8_t, 3> kBlack = {0, 0, 0};

class OffscreenRenderTest : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("DISPLAY"); }

  static scene::SceneSnapshot TopView() {
    scene::SceneSnapshot snapshot;
    snapshot.camera = TopCamera();
    return snapshot;
  }
  static void AddBox(scene::SceneSnapshot* snapshot, const math::Vector3& size,
                     const math::Vector3& centre, scene::Colour colour) {
    snapshot->meshes.push_back({"box", scene::MeshKind::kGraspable,
                                Shared(geometry::MakeBoxMesh(size)), math::MakeTranslation(centre),
                                colour});
  }
};

TEST_F(OffscreenRenderTest, ImageHasTheRequestedSizeAndIsNotBlank) {
  scene::SceneSnapshot snapshot;  // no camera: view all
  AddBox(&snapshot, {0.1, 0.2, 0.3}, {0, 0, 0}, {0.8f, 0.8f, 0.8f, 1.0f});
  const Image image = RenderToImage(snapshot, kWidth, kHeight);
  KeepForInspection(image, "view_all_box");
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.rgb.size(), 3u * kWidth * kHeight);
  EXPECT_GT(CountNot(image, kBlack, 0, 0, kWidth, kHeight), kWidth * kHeight / 20);
}

TEST_F(OffscreenRenderTest, OpaqueBoxFillsItsProjectionAndBackgroundIsElsewhere) {
  scene::SceneSnapshot snapshot = TopView();
  snapshot.background = {0.2f, 0.4f, 0.6f, 1.0f};
  AddBox(&snapshot, {0.2, 0.2, 0.02}, {0, 0, 0}, {0.1f, 0.8f, 0.1f, 1.0f});
  const Image image = RenderToImage(snapshot, kWidth, kHeight);
  KeepForInspection(image, "opaque_box");
  const scene::CameraItem camera = *snapshot.camera;
  // The top face (z = 0.01) spans ±0.1 m; check a grid inside at 90 % and a ring outside at 110 %
  // (a pixel of rasterisation slack either way).
  for (double u : {-0.9, -0.45, 0.0, 0.45, 0.9}) {
    for (double v : {-0.9, -0.45, 0.0, 0.45, 0.9}) {
      // Green, whitened a little by the headlight's specular highlight on a face square to it.
      const auto c = At(image, Project(camera, {0.1 * u, 0.1 * v, 0.01}));
      EXPECT_GT(c[1], 150) << u << ", " << v;
      EXPECT_GT(c[1], c[0] + 100) << u << ", " << v;
      EXPECT_GT(c[1], c[2] + 100) << u << ", " << v;
    }
  }
  for (double u : {-1.1, 0.0, 1.1}) {
    for (double v : {-1.1, 1.1}) {
      EXPECT_TRUE(IsColour(At(image, Project(camera, {0.1 * u, 0.1 * v, 0})), 51, 102, 153))
          << u << ", " << v;
      EXPECT_TRUE(IsColour(At(image, Project(camera, {0.1 * v, 0.1 * u, 0})), 51, 102, 153))
          << v << ", " << u;
    }
  }
  EXPECT_TRUE(IsColour(image.pixel(0, 0), 51, 102, 153));
  EXPECT_TRUE(IsColour(image.pixel(kWidth - 1, kHeight - 1), 51, 102, 153));
}

TEST_F(OffscreenRenderTest, FrictionConeIsRedWhereItProjectsWithItsApexAtTheContact) {
  scene::SceneSnapshot snapshot = TopView();
  scene::ConeItem cone;
  cone.apex_W = math::Vector3(0, 0, 0);
  cone.axis_W = math::Vector3(1, 0, 0);  // opens along +x, seen from the side
  cone.height = 0.2;
  cone.half_angle = 0.4;
  snapshot.cones.push_back(cone);
  const Image image = RenderToImage(snapshot, kWidth, kHeight);
  KeepForInspection(image, "cone");
  const scene::CameraItem camera = *snapshot.camera;
  const double r = 0.2 * std::tan(0.4);
  // Inside the triangle apex (0, 0) – base (0.2, ±r): red.
  for (const math::Vector3& p :
       {math::Vector3(0.05, 0, 0), math::Vector3(0.15, 0, 0), math::Vector3(0.18, 0.6 * r, 0),
        math::Vector3(0.18, -0.6 * r, 0)}) {
    const auto c = At(image, Project(camera, p));
    EXPECT_GT(c[0], 100) << p.transpose();
    EXPECT_LT(c[1], 40) << p.transpose();
    EXPECT_LT(c[2], 40) << p.transpose();
  }
  // Behind the apex, beside the apex and past the base: background. A cone flipped or shifted
  // by half its height would cover some of these.
  for (const math::Vector3& p : {math::Vector3(-0.03, 0, 0), math::Vector3(-0.15, 0, 0),
                                 math::Vector3(0.03, 0.05, 0), math::Vector3(0.24, 0, 0)}) {
    EXPECT_EQ(At(image, Project(camera, p)), kBlack) << p.transpose();
  }
}

TEST_F(OffscreenRenderTest, SemiTransparentBodyBlendsWithWhatIsBehind) {
  scene::SceneSnapshot snapshot = TopView();
  AddBox(&snapshot, {0.3, 0.3, 0.02}, {0, 0, -0.05}, {0.0f, 0.0f, 1.0f, 1.0f});
  AddBox(&snapshot, {0.1, 0.1, 0.02}, {0, 0, 0.05}, {1.0f, 0.0f, 0.0f, 0.5f});
  const Image image = RenderToImage(snapshot, kWidth, kHeight);
  KeepForInspection(image, "transparent");
  const scene::CameraItem camera = *snapshot.camera;
  const auto blue = At(image, Project(camera, {0.12, 0.12, -0.04}));
  const auto both = At(image, Project(camera, {0, 0, 0.06}));
  EXPECT_GT(blue[2], 150);
  EXPECT_GT(blue[2], blue[0] + 150);
  // Half red over blue: clearly some of each, neither at full strength.
  EXPECT_GT(both[0], 60);
  EXPECT_GT(both[2], 40);
  EXPECT_LT(both[2], blue[2] - 30);
}

TEST_F(OffscreenRenderTest, PurpleArrowsGivePurplePixelsAlongThem) {
  scene::SceneSnapshot snapshot = TopView();
  const scene::Colour purple{0.6f, 0.1f, 0.8f, 1.0f};
  scene::ArrowItem force;
  force.tail_W = math::Vector3(-0.15, 0.08, 0);
  force.direction_W = math::Vector3(1, 0, 0);
  force.length = 0.3;
  force.shaft_radius = 0.008;
  force.colour = purple;
  scene::ArrowItem torque = force;
  torque.torque = true;
  torque.tail_W.y() = -0.08;
  snapshot.arrows = {force, torque};
  const Image image = RenderToImage(snapshot, kWidth, kHeight);
  KeepForInspection(image, "arrows");
  const scene::CameraItem camera = *snapshot.camera;
  for (const math::Vector3& p :
       {math::Vector3(-0.1, 0.08, 0.008), math::Vector3(0.05, 0.08, 0.008),
        math::Vector3(-0.1, -0.08, 0.008), math::Vector3(0.05, -0.08, 0.008)}) {
    const auto c = At(image, Project(camera, p));
    EXPECT_GT(c[0], 80) << p.transpose();
    EXPECT_GT(c[2], 110) << p.transpose();
    EXPECT_GT(c[0], c[1] + 40) << p.transpose();
    EXPECT_GT(c[2], c[0]) << p.transpose();
  }
  // The torque arrow's double head is wider than the shaft over twice the length of the force's.
  auto wide_at = [&](double x, double y) {
    return At(image, Project(camera, {x, y + 0.014, 0})) != kBlack;
  };
  const double tip = 0.15, head = std::min(0.3 / 3, 8 * 0.008);
  EXPECT_TRUE(wide_at(tip - 0.9 * head, 0.08));
  EXPECT_FALSE(wide_at(tip - 1.5 * head, 0.08));
  EXPECT_TRUE(wide_at(tip - 1.5 * head, -0.08));
}

TEST_F(OffscreenRenderTest, TextOverlayDrawsInTheTopLeft) {
  scene::SceneSnapshot snapshot = TopView();
  snapshot.text = {"eps = 0.0912", "v = 0.0134"};
  const Image image = RenderToImage(snapshot, kWidth, kHeight);
  KeepForInspection(image, "text");
  EXPECT_GT(CountNot(image, kBlack, 0, 0, kWidth / 2, kHeight / 4), 50);
  // Both lines whole: nothing drawn on the top row (a line pushed off the top would be cut there).
  EXPECT_EQ(CountNot(image, kBlack, 0, 0, kWidth, 1), 0);
  EXPECT_EQ(CountNot(image, kBlack, kWidth / 2, 0, kWidth, kHeight), 0);
  EXPECT_EQ(CountNot(image, kBlack, 0, kHeight / 2, kWidth, kHeight), 0);
}

TEST_F(OffscreenRenderTest, HullAppearsInItsInsetViewport) {
  scene::SceneSnapshot snapshot = TopView();
  scene::HullItem hull;
  hull.title = "forces";
  hull.axes = {"fx", "fy", "fz"};
  const geometry::TriangleMesh octahedron = geometry::MakeSphereMesh(2.0, 4, 2);
  hull.vertices = octahedron.vertices;
  hull.triangles = octahedron.triangles;
  hull.colour = {0.2f, 0.3f, 1.0f, 1.0f};
  snapshot.hulls = {hull, hull};
  const Image image = RenderToImage(snapshot, kWidth, kHeight);
  KeepForInspection(image, "hull_insets");

  const auto insets = render_offscreen::InsetViewports(kWidth, kHeight, 2);
  ASSERT_EQ(insets.size(), 2u);
  for (const auto& rect : insets) {
    EXPECT_GE(rect.x, kWidth / 2);
    EXPECT_LE(rect.x + rect.width, kWidth);
    EXPECT_LE(rect.y + rect.height, kHeight);
    EXPECT_TRUE(IsColour(image.pixel(rect.x, rect.y + rect.height / 2), 160, 160, 160, 0));
    // The hull (bluish) fills a good part of its view.
    int hull_pixels = 0;
    for (int y = rect.y + 1; y < rect.y + rect.height - 1; ++y) {
      for (int x = rect.x + 1; x < rect.x + rect.width - 1; ++x) {
        const auto c = image.pixel(x, y);
        hull_pixels += c[2] > 100 && c[2] > c[0] + 40 && c[2] > c[1] + 30;
      }
    }
    EXPECT_GT(hull_pixels, rect.width * rect.height / 10);
  }
  // The rest of the image is the (empty) main view.
  EXPECT_EQ(CountNot(image, kBlack, 0, 0, insets[0].x - 1, kHeight), 0);
}

TEST_F(OffscreenRenderTest, LargeIndexedMeshAppearsSoGlExtensionsReachOsmesa) {
  // Coin draws a mesh this size from a vertex buffer; with GLVND's no-op glBindBuffer (no shim)
  // it silently vanishes.
  geometry::TriangleMesh sphere = geometry::MakeSphereMesh(0.1, 142, 72);
  ASSERT_GE(sphere.triangles.size(), 20000u);
  scene::SceneSnapshot snapshot = TopView();
  snapshot.meshes.push_back({"sphere",
                             scene::MeshKind::kGraspable,
                             Shared(std::move(sphere)),
                             math::RigidTransform::Identity(),
                             {0.9f, 0.6f, 0.1f, 1.0f}});
  OffscreenRenderer renderer(kWidth, kHeight);
  for (int frame = 0; frame < 2; ++frame) {  // and again with the context reused
    const Image image = renderer.Render(snapshot);
    if (frame == 0) KeepForInspection(image, "sphere_20k");
    const auto centre = At(image, Project(*snapshot.camera, {0, 0, 0.1}));
    EXPECT_GT(centre[0], 150);
    EXPECT_GT(centre[1], 90);
    EXPECT_GT(centre[0], centre[2] + 80);
    // The silhouette is the circle where the view rays touch the sphere: radius r·d/√(d² − r²)
    // in the plane z = 0 seen from d = 1 m, i.e. a disc of about π·(0.1005)² m² projected.
    const double t = std::tan(M_PI / 8);
    const double pixels_per_m = kHeight / (2 * t);
    const double expected = M_PI * std::pow(0.1 / std::sqrt(1 - 0.01) * pixels_per_m, 2);
    const int covered = CountNot(image, kBlack, 0, 0, kWidth, kHeight);
    EXPECT_NEAR(covered, expected, 0.05 * expected) << "frame " << frame;
  }
}

TEST_F(OffscreenRenderTest, SizesOutsideTheLimitsAreInputErrors) {
  EXPECT_THROW(OffscreenRenderer(0, 10), InputError);
  EXPECT_THROW(OffscreenRenderer(10, -1), InputError);
  EXPECT_THROW(OffscreenRenderer(20000, 10), InputError);
}

}  // namespace
}  // namespace graspsim::render_test
