// Forward kinematics: one robot's link poses, and a whole world with a robot mounted on a robot.
// Inverse kinematics of the PUMA 560: the closed form, and damped least squares; of the Obelix
// platform; reachability in its living room.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <vector>

#include "graspsim/io/graspit_files.h"
#include "graspsim/io/mesh_reader.h"
#include "graspsim/io_inventor/inventor_reader.h"
#include "graspsim/motion/reachability.h"
#include "graspsim/multibody/ik_solver_registry.h"
#include "graspsim/multibody/inverse_kinematics.h"
#include "graspsim/multibody/platform_kinematics.h"
#include "graspsim/multibody/robot.h"
#include "graspsim/multibody/world.h"

namespace {

using namespace graspsim;

std::filesystem::path Samples() {
  const char* env = std::getenv("GRASPSIM_SAMPLES");
  return env && *env ? env : GRASPSIM_BENCH_SAMPLES;
}

// Barrett-like hand built from reference §11.2's DH table, so the benchmark needs no files.
multibody::RobotModel MakeBarrettKinematics() {
  constexpr double kDeg = 3.14159265358979323846 / 180;
  auto joint = [&](int dof, double ratio, double offset_deg, double a_mm, double alpha_deg) {
    multibody::JointModel j;
    j.dof = dof;
    j.ratio = ratio;
    j.offset = offset_deg * kDeg;
    j.a = a_mm * 1e-3;
    j.alpha = alpha_deg * kDeg;
    j.min_value = 0;
    j.max_value = 144 * kDeg;
    return j;
  };
  multibody::RobotModel robot;
  robot.dofs.resize(4);
  for (int c = 0; c < 3; ++c) {
    multibody::ChainModel chain;
    if (c < 2) chain.joints.push_back(joint(0, 1, 90, 50, c == 0 ? -90 : 90));
    const int dof = c + 1;
    chain.joints.push_back(joint(dof, 1, 5, 70, 0));
    chain.joints.push_back(joint(dof, 0.333333333, 40, 55, 0));
    for (size_t l = 0; l < chain.joints.size(); ++l) {
      chain.links.emplace_back();
      chain.links.back().last_joint = static_cast<int>(l);
    }
    robot.chains.push_back(chain);
  }
  for (int c = 0; c < 3; ++c)
    for (int j = 0; j < static_cast<int>(robot.chains[c].joints.size()); ++j) {
      const auto& joint_model = robot.chains[c].joints[j];
      robot.dofs[joint_model.dof].joints.push_back({c, j});
      robot.dofs[joint_model.dof].static_ratios.push_back(joint_model.ratio);
    }
  return robot;
}

void BM_BarrettLinkPoses(benchmark::State& state) {
  const auto robot = MakeBarrettKinematics();
  auto robot_state = multibody::MakeDefaultState(robot);
  multibody::RobotPoses poses;
  double t = 0;
  for (auto _ : state) {
    for (double& v : robot_state.dof_values) v = 0.5 + 0.4 * std::sin(t += 0.01);
    multibody::CalcRobotPoses(robot, robot_state, math::RigidTransform::Identity(), &poses);
    benchmark::DoNotOptimize(poses.X_WLink[2][1]);
  }
  state.SetItemsProcessed(state.iterations() * 8);  // links
}
BENCHMARK(BM_BarrettLinkPoses);

void BM_SampleWorldPoses(benchmark::State& state) {
  const auto path = Samples() / "worlds/barrettGlassDyn.xml";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("GraspIt! samples not found");
    return;
  }
  io_inventor::RegisterInventorReaders(io::MeshReaderRegistry::Global());
  const auto world = io::LoadWorldFile(path);
  for (auto _ : state) {
    auto poses = multibody::CalcWorldPoses(world.model, world.state);
    benchmark::DoNotOptimize(poses.robots[1].X_WPalm);
  }
}
BENCHMARK(BM_SampleWorldPoses);

// Poses of the PUMA's end made by forward kinematics of seeded random DOF values within the
// limits (reachable), each with the start the solver is given: the default configuration (cold)
// or the generating one moved by up to ±0.1 rad per DOF (warm, as when tracking a moving target).
struct PumaTargets {
  multibody::RobotModel puma;
  std::vector<multibody::IkTarget> targets;
  std::vector<multibody::RobotState> starts;
};

PumaTargets MakePumaTargets(bool warm) {
  PumaTargets made;
  made.puma = io::LoadRobotFile(std::filesystem::path(GRASPSIM_SOURCE_DIR) /
                                "models/robots/Puma560/Puma560.xml");
  std::mt19937_64 random(560);
  std::uniform_real_distribution<double> nudge(-0.1, 0.1);
  for (int i = 0; i < 256; ++i) {
    multibody::RobotState state = multibody::MakeDefaultState(made.puma);
    for (size_t d = 0; d < made.puma.dofs.size(); ++d)
      state.dof_values[d] = std::uniform_real_distribution<double>(
          made.puma.dofs[d].min_value, made.puma.dofs[d].max_value)(random);
    multibody::RobotPoses poses;
    multibody::CalcRobotPoses(made.puma, state, math::RigidTransform::Identity(), &poses);
    multibody::IkTarget target;
    target.X_WTarget = multibody::CalcChainEndPose(made.puma, poses, 0);
    made.targets.push_back(target);
    multibody::RobotState start = multibody::MakeDefaultState(made.puma);
    if (warm)
      for (size_t d = 0; d < made.puma.dofs.size(); ++d)
        start.dof_values[d] =
            std::max(made.puma.dofs[d].min_value,
                     std::min(made.puma.dofs[d].max_value, state.dof_values[d] + nudge(random)));
    made.starts.push_back(start);
  }
  return made;
}

// Arg 0: the registered closed form (SolveIk); 1: damped least squares from the default
// configuration; 2: damped least squares from a start near the solution.
void BM_Puma560Ik(benchmark::State& state) {
  const PumaTargets made = MakePumaTargets(state.range(0) == 2);
  size_t i = 0;
  int64_t iterations = 0, failures = 0;
  for (auto _ : state) {
    const size_t k = i++ % made.targets.size();
    const multibody::IkResult result =
        state.range(0) == 0
            ? multibody::SolveIk(made.puma, made.starts[k], math::RigidTransform::Identity(),
                                 made.targets[k])
            : multibody::SolveIkByDampedLeastSquares(
                  made.puma, made.starts[k], math::RigidTransform::Identity(), made.targets[k]);
    iterations += result.iterations;
    failures += !result.converged;
    benchmark::DoNotOptimize(result.dof_values.data());
  }
  state.SetItemsProcessed(state.iterations());  // solves
  state.counters["iterations_per_solve"] =
      static_cast<double>(iterations) / static_cast<double>(state.iterations());
  state.counters["failed_fraction"] =
      static_cast<double>(failures) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Puma560Ik)->Arg(0)->Arg(1)->Arg(2);

// The Obelix platform (worlds/obelix_livingroom.xml): the Barrett's base put at poses that random
// configurations reach. Arg 0: the PUMA alone (its closed form, through SolvePlatformIk);
// 1: PUMA and XR4000 together (damped least squares over 9 DOFs, targets up to 2 m away).
void BM_PlatformIk(benchmark::State& state) {
  graspsim::io_inventor::RegisterInventorReaders(graspsim::io::MeshReaderRegistry::Global());
  const multibody::World world = io::LoadWorldFile(std::filesystem::path(GRASPSIM_SOURCE_DIR) /
                                                   "worlds/obelix_livingroom.xml");
  const bool platform = state.range(0) == 1;
  std::mt19937_64 random(3);
  std::vector<math::RigidTransform> targets;
  for (int i = 0; i < 256; ++i) {
    multibody::World posed = world;
    for (int r : {0, 1}) {
      if (r == 0 && !platform) continue;
      const auto& model = *world.model.robots[r].model;
      auto& values = posed.state.robots[r].dof_values;
      for (size_t d = 0; d < model.dofs.size(); ++d)
        values[d] = r == 0 && d < 2
                        ? values[d] + std::uniform_real_distribution<double>(-2, 2)(random)
                        : std::uniform_real_distribution<double>(model.dofs[d].min_value,
                                                                 model.dofs[d].max_value)(random);
    }
    targets.push_back(multibody::CalcWorldPoses(posed.model, posed.state).robots[2].X_WPalm);
  }
  multibody::PlatformIkOptions options;
  options.levels = platform ? 2 : 1;
  size_t i = 0;
  int64_t failures = 0;
  for (auto _ : state) {
    const auto result = multibody::SolvePlatformIk(world.model, world.state, 2,
                                                   targets[i++ % targets.size()], options);
    failures += !result.converged;
    benchmark::DoNotOptimize(result.position_error);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["failed_fraction"] =
      static_cast<double>(failures) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PlatformIk)->Arg(0)->Arg(1);

// Reachability in the living room (motion/reachability.h): Arg 0, the hand over the dinner table
// (reachable, the base drives 3 m); 1, the hand behind the wall (every configuration collides,
// all 64 are tried).
void BM_Reach(benchmark::State& state) {
  graspsim::io_inventor::RegisterInventorReaders(graspsim::io::MeshReaderRegistry::Global());
  const motion::Scene scene(io::LoadWorldFile(std::filesystem::path(GRASPSIM_SOURCE_DIR) /
                                              "worlds/obelix_livingroom.xml"));
  math::RigidTransform X_WHand = math::RigidTransform::Identity();
  X_WHand.linear() =
      Eigen::AngleAxisd(3.14159265358979323846, math::Vector3::UnitY()).toRotationMatrix();
  X_WHand.translation() =
      state.range(0) == 0 ? math::Vector3(1.3, 5.75, 0.95) : math::Vector3(2.5, -0.3, 1.0);
  int tried = 0;
  for (auto _ : state) {
    const auto result = motion::CalcReach(scene, scene.initial_state(), 2, X_WHand);
    tried = result.configurations_tried;
    benchmark::DoNotOptimize(result.reachable);
  }
  state.counters["configurations"] = tried;
}
BENCHMARK(BM_Reach)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
