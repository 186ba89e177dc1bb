// Contact regions against analytic truth: boxes face-on, edge-on and vertex-on, the paper's
// Fig. 7 configuration, fine spheres, friction from materials and the contact frame.
#include "graspsim/collision/contacts.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "collision/internal_collision_geometry.h"
#include "collision/internal_contact_reduction.h"
#include "collision/internal_contacts.h"
#include "graspsim/geometry/primitive_meshes.h"

namespace graspsim::collision {
namespace {

using math::RigidTransform;
using math::Vector3;

constexpr double kGap = 5e-5;        // 0.05 mm
constexpr double kThreshold = 1e-4;  // 0.1 mm
constexpr double kPointTolerance = 1e-9;

std::shared_ptr<const geometry::TriangleMesh> BoxMesh(double x, double y, double z) {
  return std::make_shared<const geometry::TriangleMesh>(geometry::MakeBoxMesh(Vector3(x, y, z)));
}

RigidTransform Pose(const Eigen::Matrix3d& R, const Vector3& p) {
  RigidTransform X = RigidTransform::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// The floor every test body lies on: 60 × 50 × 20 mm centred at the origin, top face at z = 10 mm.
const CollisionGeometry& Floor() {
  static const CollisionGeometry floor(BoxMesh(0.06, 0.05, 0.02));
  return floor;
}
constexpr double kFloorTop = 0.01;

// True if some contact has p_WA at `on_a` (and p_WB at `on_b`).
bool HasContactAt(const std::vector<ContactGeometry>& region, const Vector3& on_a,
                  const Vector3& on_b) {
  for (const auto& c : region)
    if ((c.p_WA - on_a).norm() < kPointTolerance && (c.p_WB - on_b).norm() < kPointTolerance)
      return true;
  return false;
}

double AngleBetween(const Vector3& u, const Vector3& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

TEST(ContactRegion, BoxFaceOnBoxGivesTheFourOverlapCorners) {
  // A 40 × 40 × 20 mm box centred over (20, 15) mm: its footprint [0, 40] × [−5, 35] overlaps
  // the floor's [−30, 30] × [−25, 25] in [0, 30] × [−5, 25], neither face.
  const CollisionGeometry box(BoxMesh(0.04, 0.04, 0.02));
  const RigidTransform X_WBox =
      math::MakeTranslation(Vector3(0.02, 0.015, kFloorTop + kGap + 0.01));
  const RigidTransform X_WFloor = RigidTransform::Identity();
  const auto region = CalcContactRegion(box, X_WBox, Floor(), X_WFloor, kThreshold);
  ASSERT_EQ(region.size(), 4u);
  for (const double x : {0.0, 0.03})
    for (const double y : {-0.005, 0.025})
      EXPECT_TRUE(HasContactAt(region, Vector3(x, y, kFloorTop + kGap), Vector3(x, y, kFloorTop)))
          << x << " " << y;
  for (const auto& c : region) {
    EXPECT_NEAR(c.distance, kGap, 1e-12);
    EXPECT_LT((c.nhat_A_W - Vector3::UnitZ()).norm(), 1e-12);  // the floor pushes the box up
  }
  // Seen from the floor: the same corners, normals down into the floor.
  const auto mirrored = CalcContactRegion(Floor(), X_WFloor, box, X_WBox, kThreshold);
  ASSERT_EQ(mirrored.size(), 4u);
  for (const auto& c : mirrored) {
    EXPECT_LT((c.nhat_A_W + Vector3::UnitZ()).norm(), 1e-12);
    EXPECT_TRUE(HasContactAt(region, c.p_WB, c.p_WA));
  }
  // The whole scene moved and turned: the same region, moved and turned.
  const RigidTransform X_WScene =
      Pose(Eigen::AngleAxisd(0.7, Vector3(1, -2, 0.5).normalized()).toRotationMatrix(),
           Vector3(0.3, -0.2, 0.1));
  const auto moved =
      CalcContactRegion(box, X_WScene * X_WBox, Floor(), X_WScene * X_WFloor, kThreshold);
  ASSERT_EQ(moved.size(), 4u);
  for (const auto& c : region) {
    EXPECT_TRUE(HasContactAt(moved, X_WScene * c.p_WA, X_WScene * c.p_WB));
  }
  for (const auto& c : moved)
    EXPECT_LT((c.nhat_A_W - X_WScene.linear() * Vector3::UnitZ()).norm(), 1e-9);
}

// A 40 × 20 × 20 mm box turned 45° about x: its lowest edge runs along x at y = 0.
RigidTransform EdgeDownPose(double centre_x) {
  return Pose(Eigen::AngleAxisd(M_PI / 4, Vector3::UnitX()).toRotationMatrix(),
              Vector3(centre_x, 0, kFloorTop + kGap + 0.01 * std::sqrt(2.0)));
}

TEST(ContactRegion, BoxEdgeOnFaceGivesTheEdgeEndPoints) {
  const CollisionGeometry bar(BoxMesh(0.04, 0.02, 0.02));
  const auto region =
      CalcContactRegion(bar, EdgeDownPose(0), Floor(), RigidTransform::Identity(), kThreshold);
  ASSERT_EQ(region.size(), 2u);
  for (const double x : {-0.02, 0.02})
    EXPECT_TRUE(HasContactAt(region, Vector3(x, 0, kFloorTop + kGap), Vector3(x, 0, kFloorTop)));
  for (const auto& c : region) {
    EXPECT_NEAR(c.distance, kGap, 1e-12);
    EXPECT_LT((c.nhat_A_W - Vector3::UnitZ()).norm(), 1e-12);
  }
  // Edge over [0, 40] mm, floor rim at 30 mm: the ends of the overlap.
  const auto overhanging =
      CalcContactRegion(bar, EdgeDownPose(0.02), Floor(), RigidTransform::Identity(), kThreshold);
  ASSERT_EQ(overhanging.size(), 2u);
  for (const double x : {0.0, 0.03})
    EXPECT_TRUE(
        HasContactAt(overhanging, Vector3(x, 0, kFloorTop + kGap), Vector3(x, 0, kFloorTop)));
}

// A 20 mm cube turned so that its corner (+1, +1, +1) points straight down, turned about z so
// that the edge from that corner toward (−1, +1, +1) heads along +x.
Eigen::Matrix3d CornerDownRotation() {
  const Eigen::Matrix3d R0 =
      Eigen::Quaterniond::FromTwoVectors(Vector3(1, 1, 1), -Vector3::UnitZ()).toRotationMatrix();
  const Vector3 edge = R0 * Vector3(-1, 0, 0);
  return Eigen::AngleAxisd(-std::atan2(edge.y(), edge.x()), Vector3::UnitZ()).toRotationMatrix() *
         R0;
}
const Vector3 kCorner_B(0.01, 0.01, 0.01);

// The cube placed with its lowest corner at p_WCorner.
RigidTransform CornerAt(const Vector3& p_WCorner) {
  const Eigen::Matrix3d R = CornerDownRotation();
  return Pose(R, p_WCorner - R * kCorner_B);
}

TEST(ContactRegion, CubeCornerOnFaceGivesOnePoint) {
  const CollisionGeometry cube(BoxMesh(0.02, 0.02, 0.02));
  // Inside a floor triangle, then on the diagonal its two top triangles share.
  for (const Vector3& xy : {Vector3(0.003, -0.004, 0), Vector3(0.006, 0.005, 0)}) {
    const Vector3 p_WCorner = xy + Vector3(0, 0, kFloorTop + kGap);
    const RigidTransform X_WCube = CornerAt(p_WCorner);
    ASSERT_LT((X_WCube * kCorner_B - p_WCorner).norm(), 1e-15);
    const auto region =
        CalcContactRegion(cube, X_WCube, Floor(), RigidTransform::Identity(), kThreshold);
    ASSERT_EQ(region.size(), 1u) << xy.transpose();
    EXPECT_LT((region[0].p_WA - p_WCorner).norm(), kPointTolerance);
    EXPECT_LT((region[0].p_WB - Vector3(xy.x(), xy.y(), kFloorTop)).norm(), kPointTolerance);
    EXPECT_LT((region[0].nhat_A_W - Vector3::UnitZ()).norm(), 1e-12);
    EXPECT_NEAR(region[0].distance, kGap, 1e-12);
  }
}

// The paper's Fig. 7. The cube's corner hangs 0.05 mm over the floor's top face, 0.02 mm inside
// its rim (the edge x = 30 mm, y along it), with a cube edge heading out over the rim. The floor's
// side triangle and a cube triangle at the corner, taken alone, are nearest between the corner and
// the rim point below-outside it (5.39 mm·1e-2 apart, within the threshold, separation tilted
// 21.8° from vertical). That pair is spurious: the floor's top face, which shares the rim, lies
// directly under the corner at 0.05 mm, nearer — the rim point is not where the floor is nearest
// the corner, and the tilted direction is not one the floor can push the cube in.
TEST(ContactRegion, Fig7DropsTheEdgeContactHiddenBehindAFace) {
  const CollisionGeometry cube(BoxMesh(0.02, 0.02, 0.02));
  const double rim_x = 0.03, inset = 2e-5;
  const Vector3 p_WCorner(rim_x - inset, 0, kFloorTop + kGap);
  const RigidTransform X_WCube = CornerAt(p_WCorner);
  const RigidTransform X_WFloor = RigidTransform::Identity();
  const Vector3 p_WRim(rim_x, 0, kFloorTop);

  std::vector<internal::RawContact> raw;
  ASSERT_TRUE(internal::CalcRawContacts(cube, X_WCube, Floor(), X_WFloor, kThreshold, &raw));
  int spurious = 0;
  for (const auto& c : raw) {
    if ((X_WCube * c.p_ACb - p_WRim).norm() > kPointTolerance) continue;
    ++spurious;
    EXPECT_LT((X_WCube * c.p_ACa - p_WCorner).norm(), kPointTolerance);
    EXPECT_NEAR(c.distance, std::hypot(inset, kGap), 1e-12);
    EXPECT_NEAR(AngleBetween(X_WCube.linear() * c.nhat_A_A, Vector3::UnitZ()),
                std::atan2(inset, kGap), 1e-9);
    EXPECT_EQ(c.feature_b.kind, internal::MeshFeature::Kind::kEdge);
    EXPECT_FALSE(internal::IsLocalDistanceMinimum(c, cube, Floor(), X_WCube.inverse()));
  }
  EXPECT_GE(spurious, 1) << "the configuration no longer produces the spurious raw contact";
  // Without the Fig. 7 test the spurious contact would make its own normal group.
  EXPECT_EQ(internal::ReduceToPerimeter(internal::RemoveDuplicateContacts(raw)).size(), 2u);

  const auto region = CalcContactRegion(cube, X_WCube, Floor(), X_WFloor, kThreshold);
  ASSERT_EQ(region.size(), 1u);
  EXPECT_LT((region[0].p_WA - p_WCorner).norm(), kPointTolerance);
  EXPECT_LT((region[0].p_WB - Vector3(p_WCorner.x(), 0, kFloorTop)).norm(), kPointTolerance);
  EXPECT_LT((region[0].nhat_A_W - Vector3::UnitZ()).norm(), 1e-12);
}

// A UV sphere of radius 20 mm with 96 × 48 facets (9024 triangles); neighbouring vertices are
// 3.75° apart, so its faces are within r (1 − cos 3.75°) < 0.05 mm of the true sphere.
constexpr double kSphereRadius = 0.02;
constexpr int kSlices = 96, kStacks = 48;
const double kFacetAngle = 2 * M_PI / kSlices;

const CollisionGeometry& FineSphere() {
  static const CollisionGeometry sphere(std::make_shared<const geometry::TriangleMesh>(
      geometry::MakeSphereMesh(kSphereRadius, kSlices, kStacks)));
  return sphere;
}

// Moves A along the line of nearest points until the meshes are `gap` apart.
RigidTransform PlaceAtGap(const CollisionGeometry& a, RigidTransform X_WA,
                          const CollisionGeometry& b, const RigidTransform& X_WB, double gap) {
  for (int iteration = 0; iteration < 3; ++iteration) {
    const auto d = CalcDistance(a, X_WA, b, X_WB);
    X_WA.translation() += (d.p_WB - d.p_WA).normalized() * (d.distance - gap);
  }
  return X_WA;
}

void ExpectOnSphereAndRadial(const Vector3& p_W, const Vector3& nhat_into_sphere_W,
                             const Vector3& centre_W) {
  const double radius = (p_W - centre_W).norm();
  EXPECT_LE(radius, kSphereRadius + 1e-12);
  EXPECT_GE(radius, kSphereRadius * std::cos(kFacetAngle));
  EXPECT_LT(AngleBetween(nhat_into_sphere_W, centre_W - p_W), kFacetAngle);
}

TEST(ContactRegion, FineSphereContactsLieOnItsSurfaceWithRadialNormals) {
  ASSERT_GE(FineSphere().mesh().triangles.size(), 2000u);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(angle(random), Vector3(1, 2, 3 + trial).normalized()).toRotationMatrix();
    // On the floor.
    const RigidTransform X_WFloor = RigidTransform::Identity();
    const RigidTransform X_WSphere =
        PlaceAtGap(FineSphere(), Pose(R, Vector3(0.001, 0.002, kFloorTop + kSphereRadius + 1e-3)),
                   Floor(), X_WFloor, kGap);
    const auto on_floor = CalcContactRegion(FineSphere(), X_WSphere, Floor(), X_WFloor, kThreshold);
    // A convex mesh on a plane has one local minimum of distance: its lowest vertex.
    ASSERT_EQ(on_floor.size(), 1u);
    for (const auto& c : on_floor) {
      ExpectOnSphereAndRadial(c.p_WA, c.nhat_A_W, X_WSphere.translation());
      EXPECT_NEAR(c.p_WB.z(), kFloorTop, 1e-12);
      EXPECT_LT(c.distance, kThreshold);
    }
    // On another sphere, turned differently, along a slanted line of centres.
    const RigidTransform X_WOther = Pose(R.transpose(), Vector3(0.1, 0.2, 0.3));
    const RigidTransform X_WNear = PlaceAtGap(
        FineSphere(),
        Pose(R, X_WOther.translation() + Vector3(1, -2, 2).normalized() * (2 * kSphereRadius)),
        FineSphere(), X_WOther, kGap);
    const auto touching =
        CalcContactRegion(FineSphere(), X_WNear, FineSphere(), X_WOther, kThreshold);
    ASSERT_EQ(touching.size(), 1u);  // two separated convex meshes: one nearest pair
    for (const auto& c : touching) {
      ExpectOnSphereAndRadial(c.p_WA, c.nhat_A_W, X_WNear.translation());
      ExpectOnSphereAndRadial(c.p_WB, -c.nhat_A_W, X_WOther.translation());
    }
  }
}

TEST(ContactRegion, InterpenetratingOrDistantMeshesHaveNoRegion) {
  const CollisionGeometry box(BoxMesh(0.04, 0.04, 0.02));
  const RigidTransform X_WFloor = RigidTransform::Identity();
  // Sunk 1 mm into the floor: triangles intersect.
  EXPECT_TRUE(CalcContactRegion(box, math::MakeTranslation(Vector3(0.02, 0.015, 0.019)), Floor(),
                                X_WFloor, kThreshold)
                  .empty());
  // Touching exactly counts as interpenetration (distance 0), as in GraspIt!.
  EXPECT_TRUE(CalcContactRegion(box, math::MakeTranslation(Vector3(0.02, 0.015, 0.02)), Floor(),
                                X_WFloor, kThreshold)
                  .empty());
  // 0.2 mm apart: beyond the threshold.
  EXPECT_TRUE(CalcContactRegion(box, math::MakeTranslation(Vector3(0.02, 0.015, 0.0202)), Floor(),
                                X_WFloor, kThreshold)
                  .empty());
  // The control: 0.05 mm apart touches.
  EXPECT_FALSE(CalcContactRegion(box, math::MakeTranslation(Vector3(0.02, 0.015, 0.02005)), Floor(),
                                 X_WFloor, kThreshold)
                   .empty());
}

TEST(ContactReduction, HullKeepsCornersAndDropsInteriorAndEdgePoints) {
  // A unit square's corners, its centre, an edge midpoint and a repeated corner.
  const std::vector<Eigen::Vector2d> points = {{0, 0},   {1, 0}, {0.5, 0.5}, {1, 1},
                                               {0.5, 0}, {0, 1}, {1, 1}};
  auto hull = internal::CalcConvexHull2d(points, 1e-9);
  std::sort(hull.begin(), hull.end());
  EXPECT_EQ(hull, (std::vector<int>{0, 1, 3, 5}));
  // Colinear: the two ends.
  hull = internal::CalcConvexHull2d({{0, 0}, {2, 2}, {1, 1}, {-1, -1}}, 1e-9);
  std::sort(hull.begin(), hull.end());
  EXPECT_EQ(hull, (std::vector<int>{1, 3}));
  EXPECT_EQ(internal::CalcConvexHull2d({{3, 4}}, 1e-9), std::vector<int>{0});
}

// Two bodies of a world: a rubber box on a glass floor.
struct RubberOnGlass {
  multibody::WorldModel world = [] {
    multibody::WorldModel w;
    auto body = [](const std::string& name, const std::string& material,
                   std::shared_ptr<const geometry::TriangleMesh> mesh) {
      auto model = std::make_shared<multibody::BodyModel>();
      model->name = name;
      model->material = material;
      model->mesh = std::move(mesh);
      return model;
    };
    w.bodies.push_back(
        {body("floor", "glass", BoxMesh(0.06, 0.05, 0.02)), multibody::BodyRole::kObstacle, ""});
    w.bodies.push_back(
        {body("block", "rubber", BoxMesh(0.04, 0.04, 0.02)), multibody::BodyRole::kGraspable, ""});
    return w;
  }();
  CollisionModel model{world};
};

void ExpectFrameAndCone(const Contact& c, const RigidTransform& X_WOwner, double mu) {
  const Eigen::Matrix3d R = c.X_WC.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1, 1e-12);
  EXPECT_LT((R.col(2) - c.nhat_W).norm(), 1e-15);
  EXPECT_LT((c.X_WC.translation() - c.p_W).norm(), 1e-15);
  // §5.3: x = normalize(n × X_owner), or n × Z_owner when n is along X_owner.
  const Vector3 n = c.nhat_W, X_axis = X_WOwner.linear().col(0);
  const Vector3 reference =
      std::abs(n.dot(X_axis)) > 1 - 1e-9 ? Vector3(X_WOwner.linear().col(2)) : X_axis;
  EXPECT_LT((R.col(0) - n.cross(reference).normalized()).norm(), 1e-12);
  ASSERT_EQ(c.friction_edges_W.size(), 8u);
  for (int k = 0; k < 8; ++k) {
    const double theta = 2 * M_PI * k / 8;
    EXPECT_LT((c.friction_edges_W[k] -
               (n + mu * (std::cos(theta) * R.col(0) + std::sin(theta) * R.col(1))))
                  .norm(),
              1e-12);
  }
}

TEST(FindContacts, FrictionFromMaterialsFrameAndConeAndMates) {
  const RubberOnGlass scene;
  const int floor = 0, block = 1;
  ASSERT_EQ(scene.model.body_count(), 2);
  // The block turned 30° about z, resting 0.05 mm over the floor; its x axis lies in the floor.
  const std::vector<RigidTransform> X_WBody = {
      RigidTransform::Identity(),
      Pose(Eigen::AngleAxisd(M_PI / 6, Vector3::UnitZ()).toRotationMatrix(),
           Vector3(0.01, 0.005, kFloorTop + kGap + 0.01))};
  const auto contacts =
      FindContacts(scene.model, block, floor, X_WBody, scene.world.materials, ContactOptions{});
  ASSERT_GE(contacts.size(), 3u);
  for (const auto& c : contacts) {
    EXPECT_EQ(c.body, block);
    EXPECT_EQ(c.other, floor);
    EXPECT_DOUBLE_EQ(c.mu_static, 1.0);  // rubber–glass
    EXPECT_DOUBLE_EQ(c.mu_kinetic, 0.9);
    EXPECT_LT((c.nhat_W - Vector3::UnitZ()).norm(), 1e-12);
    EXPECT_NEAR(c.distance, kGap, 1e-12);
    ExpectFrameAndCone(c, X_WBody[block], 1.0);
    const Contact mate = MateOf(c, X_WBody[floor]);
    EXPECT_EQ(mate.body, floor);
    EXPECT_EQ(mate.other, block);
    EXPECT_LT((mate.nhat_W + c.nhat_W).norm(), 1e-15);
    EXPECT_LT((mate.p_W - c.p_other_W).norm(), 1e-15);
    EXPECT_LT((mate.p_other_W - c.p_W).norm(), 1e-15);
    EXPECT_DOUBLE_EQ(mate.mu_static, 1.0);
    ExpectFrameAndCone(mate, X_WBody[floor], 1.0);
  }
  // The block turned so that its x axis points down: n ∥ X, so x = n × Z.
  const std::vector<RigidTransform> X_WTurned = {
      RigidTransform::Identity(),
      Pose(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitY()).toRotationMatrix(),
           Vector3(0.01, 0.005, kFloorTop + kGap + 0.02))};
  ASSERT_LT((X_WTurned[block].linear().col(0) + Vector3::UnitZ()).norm(), 1e-12);
  const auto turned = FindContacts(scene.model, block, floor, X_WTurned, scene.world.materials);
  ASSERT_FALSE(turned.empty());
  for (const auto& c : turned) {
    ExpectFrameAndCone(c, X_WTurned[block], 1.0);
    EXPECT_LT((c.X_WC.linear().col(0) -
               Vector3::UnitZ().cross(X_WTurned[block].linear().col(2)).normalized())
                  .norm(),
              1e-12);
  }
}

}  // namespace
}  // namespace graspsim::collision
