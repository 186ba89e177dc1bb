// Inverse kinematics on the robots of our library (models/robots): the PUMA 560 closed form
// against forward kinematics at random reachable poses, and the iterative solver on the DLR and
// Robonaut fingers. Targets are made by forward kinematics of random DOF values, so each one is
// known to be reachable within the limits.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "graspsim/io/graspit_files.h"
#include "graspsim/multibody/ik_solver_registry.h"
#include "graspsim/multibody/inverse_kinematics.h"
#include "graspsim/multibody/puma560_ik.h"
#include "test_samples.h"

namespace graspsim::multibody {
namespace {

RobotModel LoadLibraryRobot(const std::string& name) {
  return io::LoadRobotFile(testing::SourceDir() / "models/robots" / name / (name + ".xml"));
}

std::vector<double> RandomDofValues(const RobotModel& model, std::mt19937_64* random) {
  std::vector<double> values;
  for (const DofModel& dof : model.dofs)
    values.push_back(std::uniform_real_distribution<double>(dof.min_value, dof.max_value)(*random));
  return values;
}

math::RigidTransform ToolPose(const RobotModel& model, const std::vector<double>& dof_values,
                              const math::RigidTransform& X_WPalm, const IkTarget& target) {
  RobotState state = MakeDefaultState(model);
  state.dof_values = dof_values;
  RobotPoses poses;
  CalcRobotPoses(model, state, X_WPalm, &poses);
  return CalcChainEndPose(model, poses, target.chain) * target.X_EndTool;
}

double PoseDistance(const math::RigidTransform& A, const math::RigidTransform& B) {
  return std::max((A.translation() - B.translation()).norm(),
                  (A.linear() - B.linear()).cwiseAbs().maxCoeff());
}

const math::RigidTransform kPalm = math::MakeRigidTransform(
    math::Quaternion(Eigen::AngleAxisd(0.4, math::Vector3(1, -2, 1).normalized())),
    math::Vector3(0.3, -0.1, 0.8));

TEST(Puma560ClosedForm, AllEightBranchesAgreeWithForwardKinematics) {
  const RobotModel puma = LoadLibraryRobot("Puma560");
  ASSERT_EQ(CheckPuma560Structure(puma), "");
  std::mt19937_64 random(6);
  int within = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const std::vector<double> q = RandomDofValues(puma, &random);
    IkTarget target;
    const math::RigidTransform X_0End = ToolPose(puma, q, math::RigidTransform::Identity(), target);
    const std::array<double, 6> reference{};
    const auto solutions = CalcPuma560Solutions(puma, X_0End, reference);
    ASSERT_TRUE(solutions) << "trial " << trial;
    bool generator_found = false;
    for (const Puma560Solution& solution : *solutions) {
      const std::vector<double> values(solution.joint_values.begin(), solution.joint_values.end());
      EXPECT_LT(
          PoseDistance(ToolPose(puma, values, math::RigidTransform::Identity(), target), X_0End),
          1e-9)
          << "trial " << trial << " shoulder " << solution.shoulder_left << " elbow "
          << solution.elbow_up << " flip " << solution.wrist_flipped;
      within += solution.within_limits;
      double distance = 0;
      for (int j = 0; j < 6; ++j) distance += std::abs(std::remainder(values[j] - q[j], 2 * M_PI));
      generator_found = generator_found || distance < 1e-6;
    }
    // The configuration the pose was made from is one of the eight.
    EXPECT_TRUE(generator_found) << "trial " << trial;
  }
  EXPECT_GT(within, 500);  // at least the generating configuration, mostly more
}

TEST(Puma560ClosedForm, SolveIkReachesRandomPosesAndPicksTheNearestSolution) {
  const RobotModel puma = LoadLibraryRobot("Puma560");
  std::mt19937_64 random(7);
  for (int trial = 0; trial < 300; ++trial) {
    IkTarget target;
    target.X_WTarget = ToolPose(puma, RandomDofValues(puma, &random), kPalm, target);
    RobotState state = MakeDefaultState(puma);
    state.dof_values = RandomDofValues(puma, &random);
    const IkResult result = SolveIk(puma, state, kPalm, target);
    ASSERT_TRUE(result.converged) << "trial " << trial << ": " << result.reason;
    EXPECT_EQ(result.solver, "PUMA 560 closed form");
    EXPECT_LT(PoseDistance(ToolPose(puma, result.dof_values, kPalm, target), target.X_WTarget),
              1e-9);
    for (size_t d = 0; d < puma.dofs.size(); ++d) {
      EXPECT_GE(result.dof_values[d], puma.dofs[d].min_value - 1e-12);
      EXPECT_LE(result.dof_values[d], puma.dofs[d].max_value + 1e-12);
    }
    // No solution within the limits is nearer the start than the one picked.
    const auto solutions =
        CalcPuma560Solutions(puma, (kPalm * puma.chains[0].X_PalmBase).inverse() * target.X_WTarget,
                             {state.dof_values[0], state.dof_values[1], state.dof_values[2],
                              state.dof_values[3], state.dof_values[4], state.dof_values[5]});
    ASSERT_TRUE(solutions);
    auto distance = [&](const std::vector<double>& values) {
      double sum = 0;
      for (int d = 0; d < 6; ++d) sum += std::pow(values[d] - state.dof_values[d], 2);
      return sum;
    };
    const double picked = distance(result.dof_values);
    for (const Puma560Solution& solution : *solutions)
      if (solution.within_limits) {
        EXPECT_GE(distance({solution.joint_values.begin(), solution.joint_values.end()}),
                  picked - 1e-9);
      }
  }
}

TEST(Puma560ClosedForm, AStartAtTheSolutionStaysThere) {
  const RobotModel puma = LoadLibraryRobot("Puma560");
  std::mt19937_64 random(8);
  for (int trial = 0; trial < 100; ++trial) {
    RobotState state = MakeDefaultState(puma);
    state.dof_values = RandomDofValues(puma, &random);
    IkTarget target;
    target.X_WTarget = ToolPose(puma, state.dof_values, kPalm, target);
    const IkResult result = SolveIk(puma, state, kPalm, target);
    ASSERT_TRUE(result.converged);
    for (int d = 0; d < 6; ++d) EXPECT_NEAR(result.dof_values[d], state.dof_values[d], 1e-7);
  }
}

TEST(Puma560ClosedForm, UnreachablePosesFailCleanly) {
  const RobotModel puma = LoadLibraryRobot("Puma560");
  const RobotState state = MakeDefaultState(puma);
  IkOptions options;
  options.restarts = 2;
  for (const math::Vector3& p :
       {math::Vector3(3, 0, 0), math::Vector3(0, 0, 2), math::Vector3(0, 0, 0.01)}) {
    IkTarget target;
    target.X_WTarget = kPalm * math::MakeTranslation(p);
    IkResult result;
    ASSERT_NO_THROW(result = SolveIk(puma, state, kPalm, target, options));
    EXPECT_FALSE(result.converged) << p.transpose();
    EXPECT_FALSE(result.reason.empty());
    EXPECT_GT(result.position_error, 1e-3);
    ASSERT_EQ(result.dof_values.size(), 6u);
    for (size_t d = 0; d < 6; ++d) {
      EXPECT_GE(result.dof_values[d], puma.dofs[d].min_value);
      EXPECT_LE(result.dof_values[d], puma.dofs[d].max_value);
    }
    // The reported residual is that of the reported configuration.
    double position_error = 0, orientation_error = 0;
    CalcIkError(puma, state, result.dof_values, kPalm, target, &position_error, &orientation_error);
    EXPECT_NEAR(position_error, result.position_error, 1e-12);
  }
  // Far out of reach: the closest configuration stretches the arm towards the target, so the
  // residual is the distance less about the arm's reach (0.86–0.92 m from the shoulder).
  IkTarget far;
  far.position_only = true;
  far.X_WTarget = kPalm * math::MakeTranslation(math::Vector3(5, 0, 0));
  const IkResult result = SolveIk(puma, state, kPalm, far, options);
  EXPECT_FALSE(result.converged);
  EXPECT_GT(result.position_error, 5 - 0.95);
  EXPECT_LT(result.position_error, 5 - 0.8);
}

TEST(Puma560ClosedForm, IterativeSolverAgreesOnThePuma) {
  const RobotModel puma = LoadLibraryRobot("Puma560");
  std::mt19937_64 random(9);
  int converged = 0;
  const int trials = 100;
  for (int trial = 0; trial < trials; ++trial) {
    IkTarget target;
    target.X_WTarget = ToolPose(puma, RandomDofValues(puma, &random), kPalm, target);
    const IkResult result =
        SolveIkByDampedLeastSquares(puma, MakeDefaultState(puma), kPalm, target);
    if (!result.converged) continue;
    ++converged;
    EXPECT_LT(PoseDistance(ToolPose(puma, result.dof_values, kPalm, target), target.X_WTarget),
              1e-8);
  }
  // The iterative solver is local: a start can end against a joint limit in a local minimum,
  // and 21 starts miss about 4 poses in 1,000 (seeded runs of this test); these 100 all converge.
  EXPECT_GE(converged, trials - 2);
}

// Fingertips: a point 2 cm out along the last link's x axis.
void CheckFingers(const std::string& robot_name, bool position_only) {
  SCOPED_TRACE(robot_name + (position_only ? " position" : " pose"));
  const RobotModel hand = LoadLibraryRobot(robot_name);
  std::mt19937_64 random(10);
  int solved = 0, trials = 0;
  for (int chain = 0; chain < static_cast<int>(hand.chains.size()); ++chain)
    for (int trial = 0; trial < 20; ++trial, ++trials) {
      IkTarget target;
      target.chain = chain;
      target.position_only = position_only;
      target.X_EndTool = math::MakeTranslation(math::Vector3(0.02, 0, 0));
      target.X_WTarget = ToolPose(hand, RandomDofValues(hand, &random), kPalm, target);
      const RobotState start = MakeDefaultState(hand);
      const IkResult result = SolveIk(hand, start, kPalm, target);
      EXPECT_TRUE(result.converged)
          << "chain " << chain << " trial " << trial << ": " << result.reason;
      solved += result.converged;
      const math::RigidTransform X_WTool = ToolPose(hand, result.dof_values, kPalm, target);
      EXPECT_LT((X_WTool.translation() - target.X_WTarget.translation()).norm(), 1e-9);
      if (!position_only) {
        EXPECT_LT(PoseDistance(X_WTool, target.X_WTarget), 1e-8);
      }
      for (size_t d = 0; d < hand.dofs.size(); ++d) {
        EXPECT_GE(result.dof_values[d], hand.dofs[d].min_value);
        EXPECT_LE(result.dof_values[d], hand.dofs[d].max_value);
      }
    }
  EXPECT_EQ(solved, trials);
}

TEST(IterativeIk, ReachesRandomFingertipPositionsOfTheDlrAndRobonautHands) {
  CheckFingers("DLR", true);
  CheckFingers("Robonaut", true);
}

TEST(IterativeIk, ReachesRandomFingertipPosesOfTheDlrAndRobonautHands) {
  CheckFingers("DLR", false);
  CheckFingers("Robonaut", false);
}

TEST(IterativeIk, UnreachableFingertipTargetsFailCleanly) {
  for (const char* name : {"DLR", "Robonaut"}) {
    SCOPED_TRACE(name);
    const RobotModel hand = LoadLibraryRobot(name);
    const RobotState start = MakeDefaultState(hand);
    for (int chain = 0; chain < static_cast<int>(hand.chains.size()); ++chain) {
      IkTarget target;
      target.chain = chain;
      target.position_only = true;
      target.X_WTarget = kPalm * math::MakeTranslation(math::Vector3(1, 1, 1));  // a metre away
      IkOptions options;
      options.restarts = 3;
      IkResult result;
      ASSERT_NO_THROW(result = SolveIk(hand, start, kPalm, target, options));
      EXPECT_FALSE(result.converged);
      EXPECT_GT(result.position_error, 1.5);
      EXPECT_NE(result.reason.find("not reached"), std::string::npos) << result.reason;
      for (size_t d = 0; d < hand.dofs.size(); ++d) {
        EXPECT_GE(result.dof_values[d], hand.dofs[d].min_value);
        EXPECT_LE(result.dof_values[d], hand.dofs[d].max_value);
      }
      // A reachable position but an orientation the finger cannot take.
      IkTarget twisted;
      twisted.chain = chain;
      twisted.X_EndTool = math::MakeTranslation(math::Vector3(0.02, 0, 0));
      twisted.X_WTarget = ToolPose(hand, start.dof_values, kPalm, twisted) *
                          math::MakeAxisRotation(0, 2.5);  // 143° about the finger's own x axis
      result = SolveIk(hand, start, kPalm, twisted, options);
      EXPECT_FALSE(result.converged);
      EXPECT_GT(result.orientation_error, 0.1);
    }
  }
}

}  // namespace
}  // namespace graspsim::multibody
