// The `batch` subcommand: one grasp trial per hand pose of a POSES.json file, on threads.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace graspsim::cli {

struct BatchCommandOptions {
  std::string file;
  std::string poses_file;
  std::string models_root;
  std::string hand;  ///< empty: the world's first hand
  double approach_mm = 0;
  std::string hand_material;    ///< the palm's; empty: as the robot file says
  std::string finger_material;  ///< every chain link's; empty: as the robot file says
  std::optional<double> contact_threshold_mm;
  int threads = 0;  ///< 0: one per core
  bool json = false;
  bool volume = true;  ///< false (--no-volume): the trial's ε by the support search, no hull
  bool soft_fingers = false;  ///< soft-finger contacts with torsion from the meshes (§5.6)
};

/// Declares `batch WORLD POSES.json [--approach MM] [--hand-material NAME]
/// [--finger-material NAME] [--contact-threshold MM] [--threads N] [--hand NAME] [--no-volume]
/// [--soft-fingers] [--json] [--models-root DIR]` on `app`.
CLI::App* AddBatchCommand(CLI::App& app, BatchCommandOptions* options);

/// Runs every pose (a pose that fails is reported in its result; the batch goes on) and writes
/// the report to `out` at the end. Progress goes to stderr when it is a terminal. Throws
/// InputError, before any trial runs, for bad options, a bad world or a bad POSES.json.
void RunBatchCommand(const BatchCommandOptions& options, std::ostream& out);

}  // namespace graspsim::cli
