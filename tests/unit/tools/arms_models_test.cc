// The Puma 560, the XR4000 base and the obstacles (floor, table, Puma stand, CAS living room),
// loaded from the committed files: kinematics of reference §11.6–§11.8, the Robotics Toolbox
// masses, closed meshes and the heights that make the pieces fit together.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "body_checks.h"
#include "graspsim/geometry/mass_properties.h"
#include "graspsim/geometry/primitive_meshes.h"
#include "graspsim/io/graspit_files.h"
#include "model_generator/arms_layout.h"
#include "model_generator/generator_registry.h"
#include "model_generator/livingroom_layout.h"
#include "model_generator/shapes_arms.h"
#include "test_samples.h"

namespace graspsim {
namespace {

using testing::ExpectPhysicalMassProperties;
using testing::ExpectWatertight;

using geometry::TriangleMesh;
using multibody::BodyModel;
using multibody::RobotModel;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMm = 1e-3;  // metres per millimetre: the loader holds SI
// Files hold numbers to 7 significant digits (model_output.cc): 1e-3 mm at the metre scale.
constexpr double kFileTolerance = 1e-5;  // m

std::filesystem::path Models() { return testing::SourceDir() / "models"; }

RobotModel LoadRobot(const std::string& name) {
  return io::LoadRobotFile(Models() / "robots" / name / (name + ".xml"));
}

BodyModel LoadObstacle(const std::string& name) {
  return io::LoadBodyFile(Models() / "obstacles" / (name + ".xml"));
}

/// Bounds of a body's mesh (m) moved by X.
geometry::Aabb WorldBounds(const BodyModel& body, const math::RigidTransform& X) {
  TriangleMesh moved = *body.mesh;
  geometry::TransformMesh(Eigen::Affine3d(X.matrix()), &moved);
  return geometry::CalcAabb(moved);
}

std::vector<const BodyModel*> AllBodies(const RobotModel& robot) {
  std::vector<const BodyModel*> bodies{&robot.palm};
  for (const auto& chain : robot.chains)
    for (const auto& link : chain.links) bodies.push_back(&link.body);
  return bodies;
}

TEST(ArmsModels, GeneratedFilesAreCommitted) {
  // The files under models/ must be what the generators make now (regenerate with
  // graspsim-modelgen --root <repository>).
  modelgen::ModelOutput output;
  for (const char* name : {"robot_puma560", "robot_xr4000", "obstacles", "obstacles_livingroom"}) {
    const auto it = modelgen::Generators().find(name);
    ASSERT_NE(it, modelgen::Generators().end()) << name;
    it->second(&output);
  }
  EXPECT_EQ(output.Differences(testing::SourceDir()), std::vector<std::string>());
}

TEST(ArmsModels, Puma560HasTheKinematicsOfTheReference) {
  const RobotModel puma = LoadRobot("Puma560");
  EXPECT_EQ(puma.class_name, "Puma560");
  EXPECT_FALSE(puma.is_hand());  // an arm: GraspIt!'s Puma560 derives from Robot, not Hand
  ASSERT_EQ(puma.dofs.size(), 6u);
  ASSERT_EQ(puma.chains.size(), 1u);
  ASSERT_EQ(puma.joint_count(), 6);
  ASSERT_EQ(puma.link_count(), 6);
  // Reference §11.6: limits in degrees, d and a in mm, alpha in degrees.
  const double limits[6][2] = {{-160, 160}, {-40, 215},  {-232, 51.5},
                               {-135, 110}, {-100, 100}, {-215, 215}};
  const double dh[6][3] = {{0, 0, 90},     {0, 431.8, 0}, {149, 20.3, -90},
                           {431.8, 0, 90}, {0, 0, -90},   {0, 0, 0}};
  for (int j = 0; j < 6; ++j) {
    SCOPED_TRACE(j);
    const auto& joint = puma.chains[0].joints[j];
    EXPECT_EQ(joint.type, multibody::JointType::kRevolute);
    EXPECT_EQ(joint.dof, j);
    EXPECT_NEAR(joint.min_value, limits[j][0] * kPi / 180, 1e-12);
    EXPECT_NEAR(joint.max_value, limits[j][1] * kPi / 180, 1e-12);
    EXPECT_NEAR(joint.d, dh[j][0] * kMm, 1e-12);
    EXPECT_NEAR(joint.a, dh[j][1] * kMm, 1e-12);
    EXPECT_NEAR(joint.alpha, dh[j][2] * kPi / 180, 1e-12);
    EXPECT_EQ(puma.chains[0].links[j].dynamic_joint, multibody::DynamicJointType::kRevolute);
    EXPECT_EQ(puma.chains[0].links[j].last_joint, j);
  }
  for (const BodyModel* body : AllBodies(puma)) EXPECT_EQ(body->material, "metal");
}

TEST(ArmsModels, Puma560LinkMassesAreTheRoboticsToolboxValues) {
  const RobotModel puma = LoadRobot("Puma560");
  EXPECT_NEAR(puma.palm.mass_properties.mass, 100.0, 1e-9);
  // Corke's puma560: m = 0 (GraspIt! needs a mass: 13 kg, reference §11.6), 17.4, 4.8, 0.82,
  // 0.34, 0.09 kg; r in m; I about the CoG, kg·m², diagonal.
  const double mass[6] = {13.0, 17.4, 4.8, 0.82, 0.34, 0.09};
  const Eigen::Vector3d cog[6] = {
      {0, 0, 0},    {-0.3638, 0.006, 0.2275}, {-0.0203, -0.0141, 0.070}, {0, 0.019, 0}, {0, 0, 0},
      {0, 0, 0.032}};
  const Eigen::Vector3d inertia[6] = {{0, 0.35, 0},
                                      {0.13, 0.524, 0.539},
                                      {0.066, 0.086, 0.0125},
                                      {1.8e-3, 1.3e-3, 1.8e-3},
                                      {0.3e-3, 0.4e-3, 0.3e-3},
                                      {0.15e-3, 0.15e-3, 0.04e-3}};
  for (int l = 0; l < 6; ++l) {
    SCOPED_TRACE(l);
    const auto& mp = puma.chains[0].links[l].body.mass_properties;
    EXPECT_TRUE(mp.mass_from_file && mp.center_of_mass_from_file && mp.inertia_from_file);
    EXPECT_NEAR(mp.mass, mass[l], 1e-9);
    EXPECT_LT((mp.p_BBcm_B - cog[l]).norm(), 1e-9);
    if (l == 0) {
      // Only Iyy (about the column axis) is the Toolbox's; the rest is scaled from our mesh.
      EXPECT_NEAR(mp.I_Bcm_B(1, 1), 0.35, 1e-8);
    } else {
      const Eigen::Matrix3d expected = inertia[l].asDiagonal();
      EXPECT_LT((mp.I_Bcm_B - expected).norm(), 1e-8 * expected.norm()) << mp.I_Bcm_B;
    }
  }
}

TEST(ArmsModels, Puma560ReachAtTheZeroPoseMatchesTheDhTable) {
  const RobotModel puma = LoadRobot("Puma560");
  multibody::RobotPoses poses;
  multibody::CalcRobotPoses(puma, multibody::MakeDefaultState(puma),
                            math::RigidTransform::Identity(), &poses);
  const auto& X = poses.X_WLink[0];
  const Eigen::Vector3d shoulder = X[0].translation();  // joint 2 axis meets the column axis
  const Eigen::Vector3d elbow = X[1].translation();
  const Eigen::Vector3d wrist = X[3].translation();  // frame after joint 4: the wrist centre
  EXPECT_LT(shoulder.norm(), 1e-12);
  // Upper arm a2 = 431.8 mm along x; the wrist at a2 + a3 forward, d3 = 149 mm to the side,
  // d4 = 431.8 mm up: the arm's "ready" pose, upper arm level, forearm up.
  EXPECT_NEAR((elbow - shoulder).norm(), 431.8 * kMm, 1e-12);
  EXPECT_TRUE(wrist.isApprox(Eigen::Vector3d(452.1, -149.0, 431.8) * kMm, 1e-12)) << wrist;
  const double reach = std::sqrt(452.1 * 452.1 + 149.0 * 149.0 + 431.8 * 431.8) * kMm;
  EXPECT_NEAR((wrist - shoulder).norm(), reach, 1e-12);
  for (int l = 3; l < 6; ++l) EXPECT_LT((X[l].translation() - wrist).norm(), 1e-12);
  // The flange face 56.25 mm beyond the wrist centre, along the last joint's axis.
  const geometry::Aabb flange = WorldBounds(puma.chains[0].links[5].body, X[5]);
  EXPECT_NEAR(flange.max.z(), wrist.z() + 56.25 * kMm, kFileTolerance);
  // Each link's mesh lies where the DH puts it: the upper arm spans shoulder to elbow, the
  // forearm rises from the elbow towards the wrist.
  const geometry::Aabb upper = WorldBounds(puma.chains[0].links[1].body, X[1]);
  EXPECT_LT(upper.min.x(), 0);
  EXPECT_GT(upper.max.x(), 431.8 * kMm);
  EXPECT_LT(upper.max.y(), -149.0 * kMm);  // outboard of the forearm
  const geometry::Aabb forearm = WorldBounds(puma.chains[0].links[2].body, X[2]);
  EXPECT_GT(forearm.min.y(), upper.max.y());
  EXPECT_LT(forearm.max.z(), wrist.z());
  EXPECT_GT(forearm.max.z(), wrist.z() - 120 * kMm);
  // The pedestal's floor flange: kPuma560ShoulderAboveMountMm below the shoulder.
  const geometry::Aabb base = WorldBounds(puma.palm, poses.X_WPalm);
  EXPECT_NEAR(base.min.z(), -modelgen::kPuma560ShoulderAboveMountMm * kMm, kFileTolerance);
}

TEST(ArmsModels, Xr4000IsAHolonomicBaseOfOneLink) {
  const RobotModel xr = LoadRobot("XR4000");
  EXPECT_EQ(xr.class_name, "Robot");
  EXPECT_FALSE(xr.is_hand());
  ASSERT_EQ(xr.dofs.size(), 3u);
  ASSERT_EQ(xr.chains.size(), 1u);
  ASSERT_EQ(xr.joint_count(), 3);
  ASSERT_EQ(xr.link_count(), 1);
  const auto& joints = xr.chains[0].joints;
  EXPECT_EQ(joints[0].type, multibody::JointType::kPrismatic);
  EXPECT_EQ(joints[1].type, multibody::JointType::kPrismatic);
  EXPECT_EQ(joints[2].type, multibody::JointType::kRevolute);
  EXPECT_NEAR(joints[2].d, 845 * kMm, 1e-12);
  EXPECT_EQ(xr.chains[0].links[0].dynamic_joint, multibody::DynamicJointType::kBall);
  EXPECT_EQ(xr.chains[0].links[0].last_joint, 2);
  EXPECT_NEAR(xr.palm.mass_properties.mass, 0.0001e-3, 1e-15);
  EXPECT_NEAR(xr.chains[0].links[0].body.mass_properties.mass, 100.0, 1e-9);
  EXPECT_EQ(xr.palm.material, "plastic");
  EXPECT_EQ(xr.chains[0].links[0].body.material, "plastic");

  // Driving x then y then turning: the link moves by (x, y) on the floor and turns about z.
  multibody::RobotState state = multibody::MakeDefaultState(xr);
  state.dof_values = {3.0, 5.0, kPi / 2};
  multibody::RobotPoses poses;
  multibody::CalcRobotPoses(xr, state, math::RigidTransform::Identity(), &poses);
  const math::RigidTransform& X_WBase = poses.X_WLink[0][0];
  EXPECT_TRUE(X_WBase.translation().isApprox(Eigen::Vector3d(3.0, 5.0, 0.845), 1e-12));
  EXPECT_TRUE(X_WBase.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(X_WBase.linear().col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12));

  // The body stands on the floor with its top plate at the chain end; about 620 mm across.
  const geometry::Aabb body = WorldBounds(xr.chains[0].links[0].body, X_WBase);
  EXPECT_NEAR(body.min.z(), 0, kFileTolerance);
  EXPECT_NEAR(body.max.z(), modelgen::kXr4000TopPlateHeightMm * kMm, kFileTolerance);
  const double diameter = body.max.x() - body.min.x();
  EXPECT_GT(diameter, 0.60);
  EXPECT_LT(diameter, 0.64);
  // The fake palm stays clear of the floor.
  EXPECT_GT(WorldBounds(xr.palm, poses.X_WPalm).min.z(), 0.01);
}

TEST(ArmsModels, PumaStandsOnTheXr4000TopPlateAndOnItsStand) {
  const RobotModel xr = LoadRobot("XR4000");
  const RobotModel puma = LoadRobot("Puma560");
  multibody::RobotPoses xr_poses;
  multibody::CalcRobotPoses(xr, multibody::MakeDefaultState(xr), math::RigidTransform::Identity(),
                            &xr_poses);
  // worlds/cvap.xml: the Puma on XR4000 chain 0 with offset z +686.8 mm (reference §11.8).
  const math::RigidTransform X_WPuma =
      multibody::CalcChainEndPose(xr, xr_poses, 0) * math::MakeTranslation({0, 0, 686.8 * kMm});
  const geometry::Aabb pedestal = WorldBounds(puma.palm, X_WPuma);
  const geometry::Aabb top_plate = WorldBounds(xr.chains[0].links[0].body, xr_poses.X_WLink[0][0]);
  EXPECT_NEAR(pedestal.min.z(), top_plate.max.z(), kFileTolerance);
  EXPECT_GT(pedestal.min.x(), top_plate.min.x());
  EXPECT_LT(pedestal.max.x(), top_plate.max.x());
  EXPECT_GT(pedestal.min.y(), top_plate.min.y());
  EXPECT_LT(pedestal.max.y(), top_plate.max.y());

  // On its stand: the Puma's base frame at the stand's top plus the shoulder height.
  const BodyModel stand = LoadObstacle("puma_stand");
  EXPECT_EQ(stand.material, "metal");
  const geometry::Aabb stand_box = geometry::CalcAabb(*stand.mesh);
  EXPECT_NEAR(stand_box.min.z(), 0, kFileTolerance);
  EXPECT_NEAR(stand_box.max.z(), modelgen::kPumaStandTopMm * kMm, kFileTolerance);
  const math::RigidTransform X_WPumaOnStand = math::MakeTranslation(
      {0, 0, (modelgen::kPumaStandTopMm + modelgen::kPuma560ShoulderAboveMountMm) * kMm});
  const geometry::Aabb on_stand = WorldBounds(puma.palm, X_WPumaOnStand);
  EXPECT_NEAR(on_stand.min.z(), stand_box.max.z(), kFileTolerance);
  // The pedestal flange fits on the stand's 420 mm top plate.
  EXPECT_LT(on_stand.max.x() - on_stand.min.x(), 0.42);
}

TEST(ArmsModels, EveryRobotBodyIsWatertightWithPhysicalMassProperties) {
  for (const char* name : {"Puma560", "XR4000"}) {
    const RobotModel robot = LoadRobot(name);
    for (const BodyModel* body : AllBodies(robot)) {
      ExpectWatertight(*body);
      ExpectPhysicalMassProperties(*body);
    }
  }
}

TEST(ArmsModels, FloorTableAndStandHaveTheirHeights) {
  const BodyModel floor = LoadObstacle("floor");
  ExpectWatertight(floor);
  const geometry::Aabb floor_box = geometry::CalcAabb(*floor.mesh);
  EXPECT_NEAR(floor_box.max.z(), 0, 1e-12);
  EXPECT_LT(floor_box.min.z(), 0);
  // It covers the living room, which lies in x, y > 0.
  EXPECT_LE(floor_box.min.x(), 0);
  EXPECT_GE(floor_box.max.x(), modelgen::kLivingRoomLengthXMm * kMm);
  EXPECT_GE(floor_box.max.y(), modelgen::kLivingRoomLengthYMm * kMm);

  const BodyModel table = LoadObstacle("table");
  ExpectWatertight(table);
  EXPECT_EQ(table.material, "wood");
  const geometry::Aabb table_box = geometry::CalcAabb(*table.mesh);
  EXPECT_NEAR(table_box.max.z(), modelgen::kTableTopHeightMm * kMm, kFileTolerance);
  EXPECT_NEAR(table_box.max.z(), 0.750, kFileTolerance);
  EXPECT_NEAR(table_box.min.z(), 0, kFileTolerance);
  EXPECT_NEAR(table_box.max.x() - table_box.min.x(), 1.200, kFileTolerance);
  EXPECT_NEAR(table_box.max.y() - table_box.min.y(), 0.800, kFileTolerance);
  EXPECT_NEAR(table_box.max.x() + table_box.min.x(), 0, kFileTolerance);  // centred
  // Four legs, a top and four apron rails.
  EXPECT_EQ(geometry::AnalyzeTopology(*table.mesh).component_count, 9);

  ExpectWatertight(LoadObstacle("puma_stand"));
}

TEST(ArmsModels, LivingRoomPiecesAreWatertightAndFitTheRoom) {
  const auto layout = modelgen::LivingRoomLayout();
  ASSERT_EQ(layout.size(), 23u);  // reference §11.8: 21 pieces of furniture, walls, floor
  std::map<std::string, BodyModel> bodies;
  for (const auto& piece : layout)
    if (!bodies.count(piece.filename))
      bodies.emplace(piece.filename, io::LoadBodyFile(testing::SourceDir() / piece.filename));
  EXPECT_EQ(bodies.size(), 16u);
  const std::set<std::string> materials = {"wood", "stone", "plastic", "metal"};
  for (const auto& [file, body] : bodies) {
    ExpectWatertight(body);
    EXPECT_TRUE(materials.count(body.material)) << file << ": " << body.material;
  }

  // Every piece but the walls and the floor stands inside the room, on its floor, and no two
  // overlap, except the chairs pushed in under the dinner table (their seats below its apron).
  const double eps = 1e-6;
  struct Placed {
    std::string file;
    geometry::Aabb box;
  };
  std::vector<Placed> placed;
  for (const auto& piece : layout) {
    const math::RigidTransform X =
        math::MakeTranslation(Eigen::Vector3d(piece.x_mm, piece.y_mm, piece.z_mm) * kMm) *
        math::MakeAxisRotation(2, piece.yaw_deg * kPi / 180);
    const geometry::Aabb box = WorldBounds(bodies.at(piece.filename), X);
    if (piece.filename.find("walls") != std::string::npos) {
      EXPECT_NEAR(box.max.z(), modelgen::kLivingRoomHeightMm * kMm, kFileTolerance);
      continue;
    }
    if (piece.filename.find("floor") != std::string::npos) continue;
    SCOPED_TRACE(piece.filename + " at " + std::to_string(piece.x_mm) + ", " +
                 std::to_string(piece.y_mm));
    EXPECT_GT(box.min.x(), 0);
    EXPECT_GT(box.min.y(), 0);
    EXPECT_LT(box.max.x(), modelgen::kLivingRoomLengthXMm * kMm);
    EXPECT_LT(box.max.y(), modelgen::kLivingRoomLengthYMm * kMm);
    EXPECT_LE(box.max.z(), modelgen::kLivingRoomHeightMm * kMm + kFileTolerance);
    const bool hangs = piece.filename.find("lamp") != std::string::npos;
    if (hangs)
      EXPECT_NEAR(box.max.z(), modelgen::kLivingRoomHeightMm * kMm, kFileTolerance);
    else
      EXPECT_NEAR(box.min.z(), 0, kFileTolerance);
    placed.push_back({piece.filename, box});
  }
  auto is = [](const Placed& p, const char* name) {
    return p.file == std::string("models/obstacles/") + name + ".xml";
  };
  for (size_t i = 0; i < placed.size(); ++i)
    for (size_t j = i + 1; j < placed.size(); ++j) {
      const Placed &a = placed[i], &b = placed[j];
      if ((is(a, "dinner_table") && is(b, "dinner_chair")) ||
          (is(b, "dinner_table") && is(a, "dinner_chair")))
        continue;
      const bool overlap = (a.box.min.array() < b.box.max.array() - eps).all() &&
                           (b.box.min.array() < a.box.max.array() - eps).all();
      EXPECT_FALSE(overlap) << a.file << " and " << b.file;
    }
}

TEST(ArmsModels, LivingRoomObstacleTextLoadsAsAWorld) {
  const std::string text = modelgen::LivingRoomObstacles();
  size_t count = 0;
  for (size_t at = text.find("<obstacle>"); at != std::string::npos;
       at = text.find("<obstacle>", at + 1))
    ++count;
  EXPECT_EQ(count, modelgen::LivingRoomLayout().size());
  EXPECT_NE(text.find("<translation>40 5565 0</translation>"), std::string::npos);
  EXPECT_NE(text.find("<rotation>-90 z</rotation>"), std::string::npos);

  const auto dir = testing::MakeScratchDir();
  const auto path = dir / "livingroom.xml";
  std::ofstream(path) << "<?xml version=\"1.0\" ?>\n<world>\n" << text << "</world>\n";
  io::LoadOptions options;
  options.models_root = testing::SourceDir();
  const multibody::World world = io::LoadWorldFile(path, options);
  ASSERT_EQ(world.model.bodies.size(), count);
  // The second sofa, turned −90° about z at (50, 2920): its back against the wall x = 0.
  const auto& layout = modelgen::LivingRoomLayout();
  for (size_t i = 0; i < layout.size(); ++i) {
    const Eigen::Vector3d p = world.state.X_WBody[i].translation() / kMm;
    EXPECT_TRUE(
        p.isApprox(Eigen::Vector3d(layout[i].x_mm, layout[i].y_mm, layout[i].z_mm), 1e-12) ||
        p.norm() < 1e-9)
        << layout[i].filename;
    const double yaw =
        std::atan2(world.state.X_WBody[i].linear()(1, 0), world.state.X_WBody[i].linear()(0, 0));
    EXPECT_NEAR(std::remainder(yaw - layout[i].yaw_deg * kPi / 180, 2 * kPi), 0, 1e-12)
        << layout[i].filename;
  }
}

TEST(ArmsShapes, HelpersMakeClosedSolidsOfTheRightSize) {
  using namespace modelgen;
  auto expect_closed = [](const TriangleMesh& mesh) {
    const auto topology = geometry::AnalyzeTopology(mesh);
    EXPECT_TRUE(topology.IsClosedOriented());
    EXPECT_EQ(topology.euler_characteristic, 2 * topology.component_count);
    EXPECT_GT(geometry::CalcVolumeProperties(mesh).volume, 0);
  };
  // Tapered stadium: spans both circles, convex (every turn to the left).
  const Outline stadium = arms::MakeTaperedStadium({0, 0}, 50, {200, 0}, 20, 48);
  double min_x = 1e9, max_x = -1e9, max_y = -1e9;
  for (size_t i = 0; i < stadium.size(); ++i) {
    min_x = std::min(min_x, stadium[i].x());
    max_x = std::max(max_x, stadium[i].x());
    max_y = std::max(max_y, stadium[i].y());
    const Eigen::Vector2d e0 = stadium[(i + 1) % stadium.size()] - stadium[i];
    const Eigen::Vector2d e1 =
        stadium[(i + 2) % stadium.size()] - stadium[(i + 1) % stadium.size()];
    EXPECT_GT(e0.x() * e1.y() - e0.y() * e1.x(), 0) << i;
  }
  EXPECT_NEAR(min_x, -50, 1e-9);
  EXPECT_NEAR(max_x, 220, 1e-9);
  EXPECT_LE(max_y, 50 + 1e-9);
  // A rounded prism keeps its full extent; its volume lies between the rounded-off and the
  // sharp prism.
  const TriangleMesh prism = arms::MakeRoundedPrism(stadium, 0, 40, 10, 4);
  expect_closed(prism);
  const auto box = geometry::CalcAabb(prism);
  EXPECT_NEAR(box.min.x(), -50, 1e-9);
  EXPECT_NEAR(box.max.x(), 220, 1e-9);
  EXPECT_NEAR(box.max.z(), 40, 1e-9);
  EXPECT_LT(geometry::CalcVolumeProperties(prism).volume,
            geometry::CalcVolumeProperties(Extrude(stadium, 0, 40)).volume);
  EXPECT_THROW(arms::InsetOutline(stadium, 30), std::invalid_argument);
  expect_closed(arms::MakeRoundedPrism(arms::MakeArchOutline(40, -60, 12, 24), -5, 5, 5, 2));
  expect_closed(arms::MakeRoundedCylinder(30, 0, 20, 10, 32));
  // A shell of revolution: closed, and much lighter than the solid dome it lines.
  const std::vector<Eigen::Vector2d> dome{{0, 100}, {40, 95}, {80, 70}, {100, 0}};
  const TriangleMesh shell = arms::MakeRevolvedShell(dome, 3, 32);
  expect_closed(shell);
  std::vector<Eigen::Vector2d> solid{{0, 0}};
  for (auto it = dome.rbegin(); it != dome.rend(); ++it) solid.push_back(*it);
  EXPECT_LT(geometry::CalcVolumeProperties(shell).volume,
            0.2 * geometry::CalcVolumeProperties(geometry::MakeRevolvedMesh(solid, 32)).volume);
}

}  // namespace
}  // namespace graspsim
