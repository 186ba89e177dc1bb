// The scene snapshot against truths of its own: worlds built in code with known contacts,
// GraspIt!'s friction table, the mug's own triangles after a real auto-grasp, the camera in the
// world file, and a wrench space whose ε, volume and slices are known in closed form.
#include "graspsim/scene/scene_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include "graspsim/common/error.h"
#include "graspsim/grasp/object_grasp.h"
#include "graspsim/io/graspit_files.h"
#include "graspsim/motion/motion.h"
#include "test_samples.h"
#include "test_worlds.h"

namespace graspsim::scene {
namespace {

using math::Vector3;
using testing::Add;
using testing::At;
using testing::MakeBody;

constexpr double kGap = 5e-5;  // m: inside GraspIt!'s 0.1 mm contact threshold

// A 50 mm box resting kGap above the top face (z = 0.05) of a 100 mm box at the origin.
multibody::World StackedBoxes(const std::string& bottom_material, multibody::BodyRole bottom_role,
                              const std::string& top_material, multibody::BodyRole top_role) {
  multibody::World world;
  Add(&world,
      MakeBody("bottom", geometry::MakeBoxMesh(Vector3(0.1, 0.1, 0.1)), bottom_role,
               bottom_material),
      At(0, 0, 0));
  Add(&world,
      MakeBody("top", geometry::MakeBoxMesh(Vector3(0.05, 0.05, 0.05)), top_role, top_material),
      At(0, 0, 0.05 + kGap + 0.025));
  return world;
}

// Ericson, Real-Time Collision Detection §5.1.5: the point of triangle abc closest to p.
Vector3 ClosestPointOnTriangle(const Vector3& p, const Vector3& a, const Vector3& b,
                               const Vector3& c) {
  const Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

struct NearestTriangle {
  double distance = std::numeric_limits<double>::infinity();
  Vector3 outward_normal_W = Vector3::Zero();
};

NearestTriangle NearestOnMesh(const Vector3& p_W, const geometry::TriangleMesh& mesh,
                              const math::RigidTransform& X_WB) {
  NearestTriangle nearest;
  for (const auto& t : mesh.triangles) {
    const Vector3 a = X_WB * mesh.vertices[t[0]], b = X_WB * mesh.vertices[t[1]],
                  c = X_WB * mesh.vertices[t[2]];
    const double d = (ClosestPointOnTriangle(p_W, a, b, c) - p_W).norm();
    if (d < nearest.distance) {
      nearest.distance = d;
      nearest.outward_normal_W = (b - a).cross(c - a).normalized();  // CCW from outside
    }
  }
  return nearest;
}

// The number after "<prefix>" in one of the lines, or NaN when no line starts so.
double NumberAfter(const std::vector<std::string>& lines, const std::string& prefix) {
  for (const auto& line : lines)
    if (line.rfind(prefix, 0) == 0) return std::stod(line.substr(prefix.size()));
  return std::numeric_limits<double>::quiet_NaN();
}

bool Contains(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

TEST(BuildSceneSnapshot, OneMeshPerBodyWhereTheStatePutsItGraspableSeeThrough) {
  const motion::Scene scene(StackedBoxes("plastic", multibody::BodyRole::kObstacle, "wood",
                                         multibody::BodyRole::kGraspable));
  const auto state = motion::MakeSceneState(scene, scene.initial_state());
  const SceneSnapshot snapshot = BuildSceneSnapshot(scene, state);

  ASSERT_EQ(snapshot.meshes.size(), 2u);
  const MeshItem& bottom = snapshot.meshes[0];
  const MeshItem& top = snapshot.meshes[1];
  EXPECT_EQ(bottom.name, "bottom");
  EXPECT_EQ(top.name, "top");
  EXPECT_EQ(bottom.kind, MeshKind::kObstacle);
  EXPECT_EQ(top.kind, MeshKind::kGraspable);
  EXPECT_TRUE(bottom.X_WB.isApprox(At(0, 0, 0)));
  EXPECT_TRUE(top.X_WB.isApprox(At(0, 0, 0.075 + kGap)));
  EXPECT_EQ(bottom.mesh, scene.world().bodies[0].model->mesh);  // shared, not copied
  EXPECT_FLOAT_EQ(bottom.colour.opacity, 1.0f);
  EXPECT_FLOAT_EQ(top.colour.opacity, 0.6f);
  const Colour plastic = MaterialColour("plastic"), wood = MaterialColour("wood");
  EXPECT_FLOAT_EQ(bottom.colour.r, plastic.r);
  EXPECT_FLOAT_EQ(bottom.colour.g, plastic.g);
  EXPECT_FLOAT_EQ(top.colour.r, wood.r);
  EXPECT_FLOAT_EQ(top.colour.b, wood.b);
  EXPECT_FALSE(snapshot.camera.has_value());

  SnapshotOptions options;
  options.graspable_opacity = 0.25f;
  EXPECT_FLOAT_EQ(BuildSceneSnapshot(scene, state, options).meshes[1].colour.opacity, 0.25f);
}

TEST(MaterialColour, EveryGraspItMaterialHasItsOwnColourAndUnknownIsGrey) {
  const std::vector<std::string> names = {"frictionless", "glass",  "metal", "plastic",
                                          "wood",         "rubber", "stone"};
  const Colour unknown = MaterialColour("unobtainium");
  EXPECT_FLOAT_EQ(unknown.r, unknown.g);
  EXPECT_FLOAT_EQ(unknown.g, unknown.b);
  for (size_t i = 0; i < names.size(); ++i) {
    const Colour a = MaterialColour(names[i]);
    EXPECT_FLOAT_EQ(a.opacity, 1.0f);
    const auto differ = [](const Colour& x, const Colour& y) {
      return x.r != y.r || x.g != y.g || x.b != y.b;
    };
    EXPECT_TRUE(differ(a, unknown)) << names[i];
    for (size_t j = 0; j < i; ++j) EXPECT_TRUE(differ(a, MaterialColour(names[j]))) << names[i];
  }
}

// Plastic on wood: µs = 0.4 in GraspIt!'s table (reference §4).
TEST(BuildSceneSnapshot, ConesSitOnTheGraspableBodyPointingOutOfItWithTheTableFriction) {
  for (const bool top_graspable : {true, false}) {
    SCOPED_TRACE(top_graspable ? "top graspable" : "bottom graspable");
    const auto graspable = multibody::BodyRole::kGraspable;
    const auto obstacle = multibody::BodyRole::kObstacle;
    const motion::Scene scene(StackedBoxes("plastic", top_graspable ? obstacle : graspable, "wood",
                                           top_graspable ? graspable : obstacle));
    const auto state = motion::MakeSceneState(scene, scene.initial_state());
    ASSERT_FALSE(state.contacts.empty());
    const SceneSnapshot snapshot = BuildSceneSnapshot(scene, state);

    // Every touching point once, though the state has it from both sides.
    EXPECT_EQ(snapshot.cones.size() * 2, state.contacts.size());
    const auto& materials = multibody::MaterialTable::GraspItDefaults();
    const double mu =
        materials.static_friction(materials.FindOrThrow("plastic"), materials.FindOrThrow("wood"));
    EXPECT_DOUBLE_EQ(mu, 0.4);
    const double face_z = top_graspable ? 0.05 + kGap : 0.05;
    const Vector3 out_of_graspable =
        top_graspable ? Vector3(-Vector3::UnitZ()) : Vector3(Vector3::UnitZ());
    for (const ConeItem& cone : snapshot.cones) {
      EXPECT_NEAR(cone.apex_W.z(), face_z, 1e-9);
      EXPECT_LE(cone.apex_W.head<2>().cwiseAbs().maxCoeff(), 0.025 + 1e-9);
      EXPECT_NEAR((cone.axis_W - out_of_graspable).norm(), 0, 1e-9);
      EXPECT_NEAR(cone.half_angle, std::atan(0.4), 1e-12);
      EXPECT_DOUBLE_EQ(cone.height, 0.02);
      EXPECT_GT(cone.colour.r, 0.5f);
      EXPECT_EQ(cone.colour.g, 0.0f);
      EXPECT_EQ(cone.colour.b, 0.0f);
    }
  }
}

TEST(BuildSceneSnapshot, WithoutAGraspableBodyTheConeGoesOnOneSideOnly) {
  const motion::Scene scene(StackedBoxes("rubber", multibody::BodyRole::kGraspable, "stone",
                                         multibody::BodyRole::kGraspable));
  const auto state = motion::MakeSceneState(scene, scene.initial_state());
  ASSERT_FALSE(state.contacts.empty());
  const SceneSnapshot snapshot = BuildSceneSnapshot(scene, state);
  EXPECT_EQ(snapshot.cones.size() * 2, state.contacts.size());
  for (const ConeItem& cone : snapshot.cones) {
    EXPECT_NEAR(cone.apex_W.z(), 0.05, 1e-9);  // body 0, the bottom one
    EXPECT_NEAR((cone.axis_W - Vector3::UnitZ()).norm(), 0, 1e-9);
    EXPECT_NEAR(cone.half_angle, std::atan(1.5), 1e-12);  // rubber–stone
  }
  SnapshotOptions options;
  options.friction_cones = false;
  EXPECT_TRUE(BuildSceneSnapshot(scene, state, options).cones.empty());
}

TEST(BuildSceneSnapshot, BarrettMugHasEveryBodyAndTheWorldFilesCamera) {
  const motion::Scene scene(
      io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  const auto state = motion::MakeSceneState(scene, scene.initial_state());
  const SceneSnapshot snapshot = BuildSceneSnapshot(scene, state);

  ASSERT_EQ(static_cast<int>(snapshot.meshes.size()), scene.collision().body_count());
  int palms = 0, links = 0, graspable = 0;
  for (int b = 0; b < scene.collision().body_count(); ++b) {
    const MeshItem& item = snapshot.meshes[b];
    EXPECT_EQ(item.name, scene.collision().name(b));
    EXPECT_TRUE(item.X_WB.isApprox(state.X_WBody[b]));
    ASSERT_TRUE(item.mesh);
    palms += item.kind == MeshKind::kRobotPalm;
    links += item.kind == MeshKind::kRobotLink;
    graspable += item.kind == MeshKind::kGraspable;
    EXPECT_FLOAT_EQ(item.colour.opacity, item.kind == MeshKind::kGraspable ? 0.6f : 1.0f);
  }
  EXPECT_EQ(palms, 1);
  EXPECT_EQ(links, 8);  // the Barrett's three fingers: 2 + 3 + 3 links
  EXPECT_EQ(graspable, 1);

  // <camera> of worlds/barrett_mug.xml, millimetres there.
  ASSERT_TRUE(snapshot.camera.has_value());
  EXPECT_NEAR((snapshot.camera->p_W - Vector3(0.420, -0.350, 0.3125)).norm(), 0, 1e-12);
  EXPECT_NEAR(snapshot.camera->focal_distance, 0.558211429478, 1e-12);
  EXPECT_TRUE(snapshot.camera->R_WC.isApprox(scene.world().camera->R_WCamera));
  EXPECT_NEAR(
      std::abs(snapshot.camera->R_WC.normalized().dot(
          math::Quaternion(0.747878649, 0.451502861, 0.251512422, 0.416610363).normalized())),
      1, 1e-6);  // Inventor writes x y z w
}

// After a real approach and auto-grasp, each cone is on the mug: its apex on the mug's own
// triangles (within the contact threshold) and its axis out of the mug.
TEST(BuildSceneSnapshot, AutoGraspOnTheMugPutsTheConesOnTheMugsSurface) {
  const motion::Scene scene(
      io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  auto state = motion::MakeSceneState(scene, scene.initial_state());
  motion::ApproachToContact(scene, &state, 0, 0.25);
  motion::AutoGrasp(scene, &state, 0);
  const int mug = scene.world_body(0);
  const auto on_mug = motion::ContactsOn(state, mug);
  ASSERT_GE(on_mug.size(), 2u);

  const SceneSnapshot snapshot = BuildSceneSnapshot(scene, state);
  const auto& mesh = *scene.body_model(mug).mesh;
  for (const collision::Contact* contact : on_mug) {
    const auto cone = std::find_if(snapshot.cones.begin(), snapshot.cones.end(),
                                   [&](const ConeItem& c) { return c.apex_W == contact->p_W; });
    ASSERT_NE(cone, snapshot.cones.end()) << "no cone at a contact on the mug";
    const NearestTriangle nearest = NearestOnMesh(cone->apex_W, mesh, state.X_WBody[mug]);
    EXPECT_LE(nearest.distance, 1e-4);
    EXPECT_NEAR(cone->axis_W.norm(), 1, 1e-12);
    EXPECT_GT(cone->axis_W.dot(nearest.outward_normal_W), 0);
    EXPECT_NEAR(cone->half_angle, std::atan(contact->mu_static), 1e-12);
  }
  // The mug's contacts are the hand's mates: no cone of them on a finger.
  EXPECT_EQ(snapshot.cones.size() * 2, state.contacts.size());
}

// The 6-D cross-polytope (the hull of ±eᵢ): ε = 1/√6, volume 2⁶/6!, its force and torque slices
// the octahedron with vertices ±eᵢ.
grasp::WrenchSpace CrossPolytope() {
  grasp::ContactWrenches points;
  for (int i = 0; i < 6; ++i)
    for (const double sign : {1.0, -1.0}) points.push_back(sign * grasp::Wrench::Unit(i));
  grasp::WrenchSpaceOptions options;
  options.volume = true;
  return grasp::BuildWrenchSpace({points}, options);
}

// A box at (1, 2, 3), turned 90° about z, centre of mass at (0.01, 0, 0) in its frame.
multibody::World TurnedObject() {
  auto body = MakeBody("object", geometry::MakeBoxMesh(Vector3(0.05, 0.05, 0.05)),
                       multibody::BodyRole::kGraspable);
  auto model = std::make_shared<multibody::BodyModel>(*body.model);
  model->mass_properties.p_BBcm_B = Vector3(0.01, 0, 0);
  model->mass_properties.max_radius = 0.05;
  body.model = model;
  multibody::World world;
  math::RigidTransform X_WB = At(1, 2, 3);
  X_WB.linear() = math::MakeAxisRotation(2, M_PI / 2).linear();
  Add(&world, body, X_WB);
  return world;
}

Vector3 TurnedAboutZ(const Vector3& v) { return Vector3(-v.y(), v.x(), v.z()); }

TEST(AddGraspDrawing, WorstCaseArrowsTextAndHullsOfAKnownWrenchSpace) {
  const motion::Scene scene(TurnedObject());
  const auto state = motion::MakeSceneState(scene, scene.initial_state());
  const grasp::WrenchSpace space = CrossPolytope();
  const grasp::GraspQuality quality = grasp::CalcGraspQuality(space);
  ASSERT_TRUE(quality.force_closure);
  ASSERT_NEAR(quality.epsilon, 1 / std::sqrt(6.0), 1e-9);
  const std::vector<grasp::WrenchProjection> projections = {
      grasp::ProjectWrenchSpace(space, grasp::ForceSpaceSlice()),
      grasp::ProjectWrenchSpace(space, grasp::TorqueSpaceSlice()),
      grasp::ProjectWrenchSpace(space, grasp::TorqueSpaceSlice(Eigen::Vector3d(10, 0, 0)))};

  SceneSnapshot snapshot = BuildSceneSnapshot(scene, state);
  AddGraspDrawing(scene, state, 0, quality, projections, &snapshot);

  // Arrows: at the centre of mass, along the parts of the worst wrench turned into the world,
  // as long as each part's norm times the max radius (0.05 m).
  ASSERT_EQ(snapshot.arrows.size(), 2u);
  const Vector3 p_WBcm(1, 2.01, 3);
  const Vector3 force_B = quality.worst_wrench.head<3>();
  const Vector3 torque_B = quality.worst_wrench.tail<3>();
  const ArrowItem& force = snapshot.arrows[0];
  const ArrowItem& torque = snapshot.arrows[1];
  EXPECT_FALSE(force.torque);
  EXPECT_TRUE(torque.torque);
  EXPECT_NEAR((force.tail_W - p_WBcm).norm(), 0, 1e-12);
  EXPECT_NEAR((torque.tail_W - p_WBcm).norm(), 0, 1e-12);
  EXPECT_NEAR((force.direction_W - TurnedAboutZ(force_B).normalized()).norm(), 0, 1e-12);
  EXPECT_NEAR((torque.direction_W - TurnedAboutZ(torque_B).normalized()).norm(), 0, 1e-12);
  EXPECT_NEAR(force.length, 0.05 * force_B.norm(), 1e-12);
  EXPECT_NEAR(torque.length, 0.05 * torque_B.norm(), 1e-12);
  // Purple: red and blue, no green.
  EXPECT_GT(force.colour.r, 0.3f);
  EXPECT_GT(force.colour.b, 0.3f);
  EXPECT_LT(force.colour.g, 0.1f);

  // Text: ε and v to four significant digits.
  EXPECT_TRUE(Contains(snapshot.text, "ε = 0.4082")) << snapshot.text.front();
  EXPECT_TRUE(Contains(snapshot.text, "v = 0.08889")) << snapshot.text.back();
  EXPECT_NEAR(NumberAfter(snapshot.text, "ε = "), quality.epsilon, 5e-5);

  // Hulls: one per projection, in order; the octahedron's 8 faces out from its centre.
  ASSERT_EQ(snapshot.hulls.size(), 3u);
  const HullItem& forces = snapshot.hulls[0];
  EXPECT_EQ(forces.title, "force space (torques 0)");
  EXPECT_EQ(forces.axes, (std::array<std::string, 3>{"fx", "fy", "fz"}));
  EXPECT_EQ(snapshot.hulls[1].title, "torque space (forces 0)");
  EXPECT_EQ(snapshot.hulls[1].axes, (std::array<std::string, 3>{"tx", "ty", "tz"}));
  for (const HullItem* hull : {&snapshot.hulls[0], &snapshot.hulls[1]}) {
    SCOPED_TRACE(hull->title);
    ASSERT_EQ(hull->vertices.size(), 6u);
    ASSERT_EQ(hull->triangles.size(), 8u);
    Vector3 centroid = Vector3::Zero();
    for (const auto& v : hull->vertices) {
      EXPECT_NEAR(v.norm(), 1, 1e-9);
      centroid += v / 6;
    }
    double area = 0;
    for (const auto& t : hull->triangles) {
      const Vector3 &a = hull->vertices[t[0]], &b = hull->vertices[t[1]], &c = hull->vertices[t[2]];
      const Vector3 n = (b - a).cross(c - a);
      area += n.norm() / 2;
      EXPECT_GT(n.dot((a + b + c) / 3 - centroid), 0);
    }
    EXPECT_NEAR(area, 8 * std::sqrt(3.0) / 2, 1e-9);  // 8 equilateral faces of side √2
  }
  // A slice that misses the space: kept, empty, saying why.
  const HullItem& missed = snapshot.hulls[2];
  EXPECT_TRUE(missed.triangles.empty());
  EXPECT_TRUE(missed.vertices.empty());
  ASSERT_FALSE(projections[2].problem.empty());
  EXPECT_NE(missed.title.find("fx = 10"), std::string::npos) << missed.title;
  EXPECT_NE(missed.title.find(projections[2].problem), std::string::npos) << missed.title;
}

TEST(AddGraspDrawing, NoArrowsWithoutForceClosureAndNoneForAZeroPart) {
  const motion::Scene scene(TurnedObject());
  const auto state = motion::MakeSceneState(scene, scene.initial_state());

  grasp::GraspQuality open;  // the defaults: no closure, no volume
  open.worst_wrench = grasp::Wrench::Unit(0);
  SceneSnapshot snapshot;
  AddGraspDrawing(scene, state, 0, open, {}, &snapshot);
  EXPECT_TRUE(snapshot.arrows.empty());
  EXPECT_EQ(snapshot.text, std::vector<std::string>{"not force closure"});

  grasp::GraspQuality pushed;
  pushed.force_closure = true;
  pushed.epsilon = 0.125;
  pushed.volume = 0.5;
  pushed.worst_wrench << 0, 0, 0, 0, 0, 1;
  snapshot = {};
  GraspDrawingOptions options;
  options.arrow_length_per_unit = 0.1;
  AddGraspDrawing(scene, state, 0, pushed, {}, &snapshot, options);
  ASSERT_EQ(snapshot.arrows.size(), 1u);
  EXPECT_TRUE(snapshot.arrows[0].torque);
  EXPECT_NEAR((snapshot.arrows[0].direction_W - Vector3::UnitZ()).norm(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(snapshot.arrows[0].length, 0.1);
  EXPECT_EQ(snapshot.text, (std::vector<std::string>{"ε = 0.125", "v = 0.5"}));

  EXPECT_THROW(AddGraspDrawing(scene, state, 1, pushed, {}, &snapshot), std::out_of_range);

  // Without a max radius there is no scale for the arrows, and without arrows none is needed.
  const motion::Scene unscaled(StackedBoxes("wood", multibody::BodyRole::kObstacle, "wood",
                                            multibody::BodyRole::kGraspable));
  const auto unscaled_state = motion::MakeSceneState(unscaled, unscaled.initial_state());
  EXPECT_THROW(AddGraspDrawing(unscaled, unscaled_state, 1, pushed, {}, &snapshot), InputError);
  EXPECT_NO_THROW(AddGraspDrawing(unscaled, unscaled_state, 1, open, {}, &snapshot));
}

// The real grasp: the mug's contacts through the grasp layer into the drawing.
TEST(AddGraspDrawing, AutoGraspOnTheMugDrawsItsQuality) {
  const motion::Scene scene(
      io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  auto state = motion::MakeSceneState(scene, scene.initial_state());
  motion::ApproachToContact(scene, &state, 0, 0.25);
  motion::AutoGrasp(scene, &state, 0);
  const int mug = scene.world_body(0);
  std::vector<collision::Contact> contacts;
  for (const auto* contact : motion::ContactsOn(state, mug)) contacts.push_back(*contact);
  const auto& model = scene.body_model(mug);
  const auto grasp = grasp::ObjectGraspFromContacts(contacts, model, state.X_WBody[mug]);
  grasp::WrenchSpaceOptions space_options;
  space_options.volume = true;
  const auto space = grasp::BuildWrenchSpace(grasp::CalcGraspWrenches(grasp, 8), space_options);
  const auto quality = grasp::CalcGraspQuality(space);
  std::cout << "Barrett on the mug: " << contacts.size() << " contacts, force closure "
            << quality.force_closure << ", epsilon " << quality.epsilon << "\n";

  SceneSnapshot snapshot = BuildSceneSnapshot(scene, state);
  AddGraspDrawing(scene, state, 0, quality,
                  {grasp::ProjectWrenchSpace(space, grasp::ForceSpaceSlice())}, &snapshot);
  EXPECT_EQ(snapshot.arrows.size(), quality.force_closure ? 2u : 0u);
  if (quality.force_closure) {
    EXPECT_NEAR(NumberAfter(snapshot.text, "ε = "), quality.epsilon, 1e-3 * quality.epsilon);
    for (const auto& arrow : snapshot.arrows)
      EXPECT_NEAR((arrow.tail_W - state.X_WBody[mug] * model.mass_properties.p_BBcm_B).norm(), 0,
                  1e-12);
  } else {
    EXPECT_TRUE(Contains(snapshot.text, "not force closure"));
  }
  EXPECT_NEAR(NumberAfter(snapshot.text, "v = "), *quality.volume, 1e-3 * *quality.volume);
  EXPECT_EQ(snapshot.hulls.size(), 1u);
}

TEST(MakeContactForceArrows, OneArrowPerNonZeroForceScaledByTheGivenFactor) {
  const std::vector<PointForce> forces = {{Vector3(1, 0, 0), Vector3(0, 0, 2)},
                                          {Vector3(0, 1, 0), Vector3::Zero()},
                                          {Vector3(0, 0, 1), Vector3(3, 4, 0)}};
  const auto arrows = MakeContactForceArrows(forces, 0.01);
  ASSERT_EQ(arrows.size(), 2u);
  EXPECT_EQ(arrows[0].name, "contact force 0");
  EXPECT_EQ(arrows[1].name, "contact force 2");
  EXPECT_TRUE(arrows[0].tail_W.isApprox(Vector3(1, 0, 0)));
  EXPECT_TRUE(arrows[0].direction_W.isApprox(Vector3::UnitZ()));
  EXPECT_DOUBLE_EQ(arrows[0].length, 0.02);
  EXPECT_TRUE(arrows[1].direction_W.isApprox(Vector3(0.6, 0.8, 0)));
  EXPECT_DOUBLE_EQ(arrows[1].length, 0.05);
  EXPECT_FALSE(arrows[1].torque);
  EXPECT_THROW(MakeContactForceArrows(forces, 0), InputError);
  EXPECT_EQ(WrenchAxisName(3), "tx");
  EXPECT_THROW(WrenchAxisName(6), std::out_of_range);
}

}  // namespace
}  // namespace graspsim::scene
