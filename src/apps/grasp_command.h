// The `grasp` subcommand: approach and auto-grasp with a world's hand, and print the contacts.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace graspsim::cli {

struct GraspCommandOptions {
  std::string file;
  std::string models_root;
  std::string hand;  ///< empty: the world's first hand
  double approach_mm = 0;
  std::string material;  ///< empty: the materials of the robot file
  std::optional<double> contact_threshold_mm;
  bool json = false;
  bool forces = false;        ///< also optimise the grasp forces and report manipulability
  bool soft_fingers = false;  ///< soft-finger contacts with torsion from the meshes (§5.6)
  bool volume = true;  ///< false (--no-volume): the trial's ε by the support search, no hull
};

/// Declares `grasp WORLD [--hand NAME] [--approach MM] [--material NAME] [--contact-threshold MM]
/// [--forces] [--soft-fingers] [--no-volume] [--json] [--models-root DIR]` on `app`, parsing into
/// `*options`.
CLI::App* AddGraspCommand(CLI::App& app, GraspCommandOptions* options);

/// Runs the grasp from the world's hand pose and DOF values and writes the report to `out`, all
/// at once at the end. Throws InputError (before writing anything) for bad input.
void RunGraspCommand(const GraspCommandOptions& options, std::ostream& out);

}  // namespace graspsim::cli
