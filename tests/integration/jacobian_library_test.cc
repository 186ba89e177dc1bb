// Link Jacobians (multibody/jacobian.h) against central finite differences of forward
// kinematics, at random configurations within the DOF limits, on every robot of our library and
// on GraspIt!'s sample robots.
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "graspsim/io/graspit_files.h"
#include "graspsim/io/mesh_reader.h"
#include "graspsim/io_inventor/inventor_reader.h"
#include "graspsim/multibody/jacobian.h"
#include "test_samples.h"

namespace graspsim::multibody {
namespace {

namespace fs = std::filesystem;

// Angular velocity that turns R_minus into R_plus over a time 2h.
math::Vector3 AngularDifference(const math::Matrix3& R_plus, const math::Matrix3& R_minus,
                                double h) {
  const Eigen::AngleAxisd turn(R_plus * R_minus.transpose());
  return turn.axis() * turn.angle() / (2 * h);
}

// The model with one DOF per joint (ratio 1, limits of the joint): its DOF Jacobian is the joint
// Jacobian, and its forward kinematics take joint values directly.
RobotModel UnrollJoints(const RobotModel& model) {
  RobotModel unrolled = model;
  unrolled.dofs.clear();
  for (size_t c = 0; c < model.chains.size(); ++c)
    for (size_t j = 0; j < model.chains[c].joints.size(); ++j) {
      DofModel dof;
      dof.joints = {{static_cast<int>(c), static_cast<int>(j)}};
      dof.static_ratios = {1.0};
      dof.min_value = model.chains[c].joints[j].min_value;
      dof.max_value = model.chains[c].joints[j].max_value;
      dof.prismatic = model.chains[c].joints[j].type == JointType::kPrismatic;
      unrolled.dofs.push_back(dof);
    }
  return unrolled;
}

RobotState RandomState(const RobotModel& model, std::mt19937* rng) {
  RobotState state = MakeDefaultState(model);
  for (size_t d = 0; d < model.dofs.size(); ++d) {
    std::uniform_real_distribution<double> value(model.dofs[d].min_value, model.dofs[d].max_value);
    state.dof_values[d] = value(*rng);
  }
  return state;
}

// Checks the DOF Jacobian of a point on every link against central differences; returns how
// many columns were checked.
int CheckAgainstFiniteDifferences(const RobotModel& model, const RobotState& state,
                                  const math::RigidTransform& X_WPalm, std::mt19937* rng) {
  RobotPoses poses;
  CalcRobotPoses(model, state, X_WPalm, &poses);
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  const double h = 1e-6;
  int checked = 0;
  for (int c = 0; c < static_cast<int>(model.chains.size()); ++c)
    for (int l = 0; l < static_cast<int>(model.chains[c].links.size()); ++l) {
      // A point fixed on the link, some centimetres from its frame origin.
      const math::Vector3 p_L(offset(*rng), offset(*rng), offset(*rng));
      const math::Vector3 p_W = poses.X_WLink[c][l] * p_L;
      const Jacobian J = CalcDofJacobian(model, state, poses, {c, l}, p_W);
      EXPECT_EQ(J.cols(), static_cast<int>(model.dofs.size()));
      EXPECT_TRUE(
          CalcDofPointJacobian(model, state, poses, {c, l}, p_W).isApprox(J.bottomRows<3>(), 0));
      for (size_t d = 0; d < model.dofs.size(); ++d) {
        RobotState plus = state, minus = state;
        plus.dof_values[d] += h;
        minus.dof_values[d] -= h;
        RobotPoses poses_plus, poses_minus;
        CalcRobotPoses(model, plus, X_WPalm, &poses_plus);
        CalcRobotPoses(model, minus, X_WPalm, &poses_minus);
        const math::Vector3 v =
            (poses_plus.X_WLink[c][l] * p_L - poses_minus.X_WLink[c][l] * p_L) / (2 * h);
        const math::Vector3 w = AngularDifference(poses_plus.X_WLink[c][l].linear(),
                                                  poses_minus.X_WLink[c][l].linear(), h);
        const double scale = 1 + J.col(d).norm();
        EXPECT_LT((J.col(d).tail<3>() - v).norm(), 1e-6 * scale)
            << "chain " << c << " link " << l << " dof " << d;
        EXPECT_LT((J.col(d).head<3>() - w).norm(), 1e-6 * scale)
            << "chain " << c << " link " << l << " dof " << d;
        ++checked;
      }
    }
  return checked;
}

void CheckRobot(const fs::path& file) {
  SCOPED_TRACE(file.string());
  const RobotModel model = io::LoadRobotFile(file);
  const RobotModel unrolled = UnrollJoints(model);
  std::mt19937 rng(20261214);
  const math::RigidTransform X_WPalm = math::MakeRigidTransform(
      math::Quaternion(Eigen::AngleAxisd(0.7, math::Vector3(1, 2, 3).normalized())),
      math::Vector3(0.1, -0.2, 0.3));
  int nonzero = 0;
  for (int trial = 0; trial < 5; ++trial) {
    EXPECT_GT(CheckAgainstFiniteDifferences(model, RandomState(model, &rng), X_WPalm, &rng), 0);
    // Joint space: the unrolled model's DOF Jacobian is each chain's joint Jacobian.
    const RobotState joints = RandomState(unrolled, &rng);
    CheckAgainstFiniteDifferences(unrolled, joints, X_WPalm, &rng);
    RobotPoses poses;
    CalcRobotPoses(unrolled, joints, X_WPalm, &poses);
    int first = 0;
    for (int c = 0; c < static_cast<int>(model.chains.size()); ++c) {
      const int n = static_cast<int>(model.chains[c].joints.size());
      const LinkRef last{c, static_cast<int>(model.chains[c].links.size()) - 1};
      const math::Vector3 p_W = poses.X_WLink[c].back().translation();
      const Jacobian chain = CalcChainJacobian(unrolled, joints, poses, last, p_W);
      const Jacobian all = CalcDofJacobian(unrolled, joints, poses, last, p_W);
      ASSERT_EQ(chain.cols(), n);
      EXPECT_LT((chain - all.middleCols(first, n)).norm(), 1e-12);
      nonzero += chain.norm() > 0;
      first += n;
    }
  }
  EXPECT_GT(nonzero, 0);
}

TEST(JacobianLibrary, EveryRobotOfOurLibraryMatchesFiniteDifferences) {
  int robots = 0;
  for (const auto& entry : fs::directory_iterator(testing::SourceDir() / "models/robots")) {
    CheckRobot(entry.path() / (entry.path().filename().string() + ".xml"));
    ++robots;
  }
  EXPECT_EQ(robots, 8);
}

TEST(JacobianLibrary, GraspItSampleRobotsMatchFiniteDifferences) {
  GRASPSIM_REQUIRE_SAMPLES(samples);
  io_inventor::RegisterInventorReaders(io::MeshReaderRegistry::Global());
  for (const char* robot : {"Barrett", "DLR", "Puma560"})
    CheckRobot(samples / "models/robots" / robot / (std::string(robot) + ".xml"));
}

}  // namespace
}  // namespace graspsim::multibody
