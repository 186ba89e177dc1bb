// The Coin scene graph alone (no GL): what nodes a snapshot becomes and where the camera goes.
#include <Inventor/SoDB.h>
#include <Inventor/SoPath.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoCone.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoText2.h>
#include <gtest/gtest.h>

#include "graspsim/render_coin/coin_scene.h"
#include "render_coin/internal_text_overlay.h"
#include "render_test_support.h"

namespace graspsim::render_coin {
namespace {

int CountOf(SoNode* root, SoType type) {
  SoSearchAction search;
  search.setType(type);
  search.setInterest(SoSearchAction::ALL);
  search.setSearchingAll(TRUE);
  search.apply(root);
  return search.getPaths().getLength();
}

class RenderCoinTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { SoDB::init(); }
};

// Coin's bitmap font draws Latin-1: the overlay's UTF-8 must arrive as such, or "ε" shows as
// "Îµ"-like garbage.
TEST(TextOverlayText, Utf8BecomesLatin1WithGreekSpelledOut) {
  EXPECT_EQ(ToLatin1("v = 0.25"), "v = 0.25");
  EXPECT_EQ(ToLatin1("\u03b5 = 0.4082"), "epsilon = 0.4082");
  EXPECT_EQ(ToLatin1("\u00b5 0.2, 45\u00b0"), "\xb5 0.2, 45\xb0");
  EXPECT_EQ(ToLatin1("\u2192 \U0001F600"), "? ?");
  EXPECT_EQ(ToLatin1(std::string("a\xff\xc3")), "a??");
}

TEST_F(RenderCoinTest, SnapshotItemsBecomeTheirShapes) {
  scene::SceneSnapshot snapshot;
  snapshot.meshes.push_back({"box",
                             scene::MeshKind::kGraspable,
                             render_test::Shared(geometry::MakeBoxMesh({0.1, 0.1, 0.1})),
                             math::RigidTransform::Identity(),
                             {}});
  snapshot.cones.push_back({});
  scene::ArrowItem force, torque;
  torque.torque = true;
  snapshot.arrows = {force, torque};
  snapshot.text = {"line one", "line two"};

  SoSeparator* root = BuildCoinScene(snapshot);
  EXPECT_EQ(root->getRefCount(), 1);
  EXPECT_EQ(CountOf(root, SoIndexedFaceSet::getClassTypeId()), 1);
  // A friction cone, and one head for the force arrow and two for the torque.
  EXPECT_EQ(CountOf(root, SoCone::getClassTypeId()), 1 + 1 + 2);
  EXPECT_EQ(CountOf(root, SoCylinder::getClassTypeId()), 2);
  EXPECT_EQ(CountOf(root, SoText2::getClassTypeId()), 1);
  root->unref();
}

TEST_F(RenderCoinTest, ConesAndArrowsWithoutADirectionAreLeftOut) {
  scene::SceneSnapshot snapshot;
  scene::ConeItem flat;
  flat.axis_W = math::Vector3::Zero();
  scene::ArrowItem empty;
  empty.length = 0;
  snapshot.cones = {flat};
  snapshot.arrows = {empty};
  SoSeparator* root = BuildCoinScene(snapshot);
  EXPECT_EQ(CountOf(root, SoCone::getClassTypeId()), 0);
  EXPECT_EQ(CountOf(root, SoCylinder::getClassTypeId()), 0);
  root->unref();
}

TEST_F(RenderCoinTest, CameraComesFromTheSnapshotWithClippingPlanesAroundTheScene) {
  scene::SceneSnapshot snapshot;
  snapshot.meshes.push_back({"box",
                             scene::MeshKind::kGraspable,
                             render_test::Shared(geometry::MakeBoxMesh({0.2, 0.2, 0.2})),
                             math::RigidTransform::Identity(),
                             {}});
  snapshot.camera = render_test::TopCamera();
  SoSeparator* root = BuildCoinScene(snapshot);
  ASSERT_TRUE(root->getChild(0)->isOfType(SoPerspectiveCamera::getClassTypeId()));
  auto* camera = static_cast<SoPerspectiveCamera*>(root->getChild(0));
  EXPECT_FLOAT_EQ(camera->position.getValue()[2], 1.0f);
  EXPECT_FLOAT_EQ(camera->heightAngle.getValue(), static_cast<float>(M_PI / 4));
  // The box spans depths 0.9 to 1.1 m from the eye (more at its corners' diagonal, none less).
  EXPECT_LT(camera->nearDistance.getValue(), 0.9f);
  EXPECT_GT(camera->nearDistance.getValue(), 0.5f);
  EXPECT_GT(camera->farDistance.getValue(), 1.1f);
  EXPECT_LT(camera->farDistance.getValue(), 1.5f);
  root->unref();
}

TEST_F(RenderCoinTest, WithoutACameraTheViewFramesEverything) {
  scene::SceneSnapshot snapshot;
  math::RigidTransform X_WB = math::MakeTranslation(math::Vector3(5, 0, 0));
  snapshot.meshes.push_back({"far box",
                             scene::MeshKind::kObstacle,
                             render_test::Shared(geometry::MakeBoxMesh({1, 1, 1})),
                             X_WB,
                             {}});
  SoSeparator* root = BuildCoinScene(snapshot);
  auto* camera = static_cast<SoPerspectiveCamera*>(root->getChild(0));
  // Looks down −z at the box from in front of it.
  EXPECT_NEAR(camera->position.getValue()[0], 5.0f, 1e-4f);
  EXPECT_GT(camera->position.getValue()[2], 1.0f);
  root->unref();
}

TEST_F(RenderCoinTest, HullSceneHasTheHullAxesLabelsAndTitle) {
  scene::HullItem hull;
  hull.title = "force space";
  hull.axes = {"fx", "fy", "fz"};
  const geometry::TriangleMesh box = geometry::MakeBoxMesh({1, 2, 3});
  hull.vertices = box.vertices;
  hull.triangles = box.triangles;
  SoSeparator* root = BuildHullScene(hull);
  EXPECT_EQ(root->getRefCount(), 1);
  EXPECT_EQ(CountOf(root, SoIndexedFaceSet::getClassTypeId()), 1);
  EXPECT_EQ(CountOf(root, SoText2::getClassTypeId()), 3 + 1);
  root->unref();
}

}  // namespace
}  // namespace graspsim::render_coin
