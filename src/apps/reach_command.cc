#include "reach_command.h"

#include "graspsim/common/error.h"
#include "graspsim/io/graspit_files.h"
#include "graspsim/io/pose_text.h"
#include "graspsim/motion/reachability.h"
#include "input_files.h"
#include "json_values.h"
#include "reach_output.h"

namespace graspsim::cli {
namespace {

int FindRobot(const multibody::WorldModel& world, const std::string& name,
              const std::string& file) {
  std::string names;
  for (size_t r = 0; r < world.robots.size(); ++r) {
    if (world.robots[r].model->name == name) return static_cast<int>(r);
    names += (r ? ", " : "") + world.robots[r].model->name;
  }
  throw InputError(InputLocation{"", 0, "--robot"},
                   "no robot named \"" + name + "\" in " + file +
                       (names.empty() ? " (it has no robots)" : " (its robots: " + names + ")"));
}

}  // namespace

CLI::App* AddReachCommand(CLI::App& app, ReachCommandOptions* options) {
  CLI::App* command = app.add_subcommand(
      "reach",
      "Whether the robots carrying a robot (a hand on an arm on a mobile base) can put its base "
      "at a pose without collision, and with which DOF values");
  command->add_option("WORLD", options->file, "World file")->required();
  command->add_option("--robot", options->robot, "The robot whose base pose is asked for")
      ->required();
  command
      ->add_option("--pose", options->pose,
                   "Its base pose in the world, GraspIt!'s \"(qw qx qy qz)[x y z]\" in mm")
      ->required();
  command->add_flag("--arm-only", options->arm_only,
                    "Only the robot it is mounted on may move (GraspIt!'s rule), not the robots "
                    "that carry that one");
  command
      ->add_option("--configurations", options->configurations,
                   "Inverse kinematics solutions to try for a collision-free one (default 64)")
      ->check(CLI::Range(1, 100000));
  command->add_flag("--json", options->json,
                    "Print one JSON object in SI units (m, rad) instead of a summary");
  command->add_option("--models-root", options->models_root, "Folder holding models/")
      ->check(CLI::ExistingDirectory);
  return command;
}

void RunReachCommand(const ReachCommandOptions& options, std::ostream& out) {
  const math::RigidTransform X_WBase = io::ParsePoseText(options.pose, "--pose");
  CheckInputFile(options.file, "a world file");
  io::LoadOptions load_options;
  load_options.models_root = options.models_root;
  multibody::World world = io::LoadWorldFile(options.file, load_options);
  const int robot = FindRobot(world.model, options.robot, options.file);
  const motion::Scene scene(std::move(world));

  motion::ReachOptions reach_options;
  if (options.arm_only) reach_options.ik.levels = 1;
  reach_options.configurations = options.configurations;
  const motion::ReachResult result =
      motion::CalcReach(scene, scene.initial_state(), robot, X_WBase, reach_options);
  const ReachRun run{options.file, scene, robot, X_WBase, result};
  out << (options.json ? DumpDocument(ReachJson(run)) : ReachText(run)) << std::flush;
}

}  // namespace graspsim::cli
