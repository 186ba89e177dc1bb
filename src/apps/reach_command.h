// The `reach` subcommand: can the robots that carry a hand put it at a pose without collision
// (the paper's Obelix platform in the living room)? Prints the DOF values that do, or why not.
#pragma once

#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace graspsim::cli {

struct ReachCommandOptions {
  std::string file;
  std::string models_root;
  std::string robot;        ///< the robot whose base pose is asked for, by name
  std::string pose;         ///< "(qw qx qy qz)[x y z]", mm
  bool arm_only = false;    ///< only the parent's chain may move
  int configurations = 64;  ///< inverse kinematics starts searched for a collision-free one
  bool json = false;
};

/// Declares `reach WORLD --robot NAME --pose "(qw qx qy qz)[x y z]" [--arm-only]
/// [--configurations N] [--json] [--models-root DIR]` on `app`.
CLI::App* AddReachCommand(CLI::App& app, ReachCommandOptions* options);

/// Loads the world, answers, writes the report at the end. Throws InputError (before writing
/// anything) for bad input: an unreadable world, an unknown robot, a malformed pose.
void RunReachCommand(const ReachCommandOptions& options, std::ostream& out);

}  // namespace graspsim::cli
