// graspsim-cli reach, run as a separate process on the Obelix platform in the living room. The
// DOF values it prints are put back into the world here and checked by forward kinematics and
// the collision model, so the answer is tested, not just its format.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "cli_json.h"
#include "graspsim/io/graspit_files.h"
#include "graspsim/io/mesh_reader.h"
#include "graspsim/io_inventor/inventor_reader.h"
#include "graspsim/motion/scene.h"
#include "test_samples.h"

#ifndef GRASPSIM_CLI_PATH
#error "GRASPSIM_CLI_PATH must name the graspsim-cli binary (set in tests/CMakeLists.txt)"
#endif

namespace graspsim {
namespace {

using nlohmann::json;
using testing::ExpectInputError;
using testing::RunCli;
using testing::RunCliJson;

std::string Obelix() { return (testing::SourceDir() / "worlds/obelix_livingroom.xml").string(); }

// Palm down above the dinner table, 3 m from where the platform stands.
const char* kOverTheTable = "(0 0 1 0)[1300 5750 950]";

TEST(CliReach, PrintsDofValuesThatPutTheHandThereWithoutCollision) {
  const json reach =
      RunCliJson({"reach", Obelix(), "--robot", "Barrett", "--pose", kOverTheTable, "--json"});
  for (const char* key : {"file", "robot", "pose", "carried_by", "reachable", "reason", "carriers",
                          "levels_used", "position_error", "orientation_error",
                          "configurations_tried", "configurations_reaching", "collisions"})
    EXPECT_TRUE(reach.contains(key)) << "no \"" << key << "\"";
  ASSERT_EQ(reach["reachable"], true) << reach.dump(2);
  EXPECT_EQ(reach["carried_by"][0]["robot"], "Puma560");
  EXPECT_EQ(reach["carried_by"][1]["robot"], "XR4000");
  EXPECT_EQ(reach["levels_used"], 2);

  io_inventor::RegisterInventorReaders(io::MeshReaderRegistry::Global());
  motion::Scene scene(io::LoadWorldFile(Obelix()));
  motion::SceneState state;
  state.world = scene.initial_state();
  for (const auto& carrier : reach["carriers"])
    state.world.robots[carrier["index"].get<int>()].dof_values =
        carrier["dofs"].get<std::vector<double>>();
  motion::UpdatePoses(scene, &state);
  const math::RigidTransform& X = state.poses.robots[2].X_WPalm;
  EXPECT_LT((X.translation() - math::Vector3(1.3, 5.75, 0.95)).norm(), 1e-9);
  EXPECT_LT(
      Eigen::AngleAxisd(
          X.linear() * Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, math::Vector3::UnitY())).transpose())
          .angle(),
      1e-9);
  EXPECT_TRUE(motion::FindCollisions(scene, state).empty());
}

TEST(CliReach, SaysWhyNot) {
  // Behind the wall: the hand is free there, but the arm would have to pass through the wall.
  const json wall = RunCliJson(
      {"reach", Obelix(), "--robot", "Barrett", "--pose", "(0 0 1 0)[2500 -300 1000]", "--json"});
  EXPECT_EQ(wall["reachable"], false);
  EXPECT_NE(wall["reason"].get<std::string>().find("collides"), std::string::npos);
  EXPECT_FALSE(wall["collisions"].empty());
  // The arm alone cannot get to the table.
  const auto run =
      RunCli({"reach", Obelix(), "--robot", "Barrett", "--pose", kOverTheTable, "--arm-only"});
  EXPECT_EQ(run.exit_code, 0) << testing::Describe(run);
  EXPECT_NE(run.out.find("reachable: no: out of reach"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("Puma560 DOFs:"), std::string::npos) << run.out;
}

TEST(CliReach, TextSummaryNamesWhatMoves) {
  const auto run = RunCli({"reach", Obelix(), "--robot", "Barrett", "--pose", kOverTheTable});
  EXPECT_EQ(run.exit_code, 0) << testing::Describe(run);
  EXPECT_NE(run.out.find("by Puma560 on XR4000"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("reachable: yes, moving Puma560 and XR4000"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("XR4000 DOFs:"), std::string::npos) << run.out;
}

TEST(CliReach, BadInputIsReportedAndNothingPrinted) {
  ExpectInputError({"reach", Obelix(), "--robot", "Obelix", "--pose", kOverTheTable},
                   {"--robot", "no robot named \"Obelix\"", "XR4000, Puma560, Barrett"});
  ExpectInputError({"reach", Obelix(), "--robot", "Barrett", "--pose", "(1 0 0)[0 0 0]"},
                   {"--pose", "(1 0 0)[0 0 0]"});
  ExpectInputError({"reach", Obelix(), "--robot", "Barrett", "--pose", "(0 0 0 0)[0 0 0]"},
                   {"--pose", "quaternion is zero"});
  ExpectInputError({"reach", Obelix(), "--robot", "Barrett", "--pose", "(1 0 0 0)[nan 0 0]"},
                   {"--pose"});
  ExpectInputError({"reach", "no_such_world.xml", "--robot", "Barrett", "--pose", kOverTheTable},
                   {"no_such_world.xml"});
  const auto usage = RunCli({"reach", Obelix(), "--robot", "Barrett"});
  EXPECT_EQ(usage.exit_code, 2);
}

}  // namespace
}  // namespace graspsim
