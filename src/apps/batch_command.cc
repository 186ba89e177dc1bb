#include "batch_command.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "batch_output.h"
#include "batch_progress.h"
#include "grasp_setup.h"
#include "graspsim/common/error.h"
#include "json_values.h"
#include "poses_file.h"
#include "trial_quality.h"

namespace graspsim::cli {
namespace {

/// The thread count RunGraspBatch will use: 0 means one per core, and there is no point in more
/// threads than poses.
int ResolveThreadCount(int requested, size_t poses) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int wanted = requested == 0 ? cores : requested;
  return std::max(1, std::min(wanted, static_cast<int>(poses)));
}

}  // namespace

CLI::App* AddBatchCommand(CLI::App& app, BatchCommandOptions* options) {
  CLI::App* command = app.add_subcommand(
      "batch", "Run one grasp trial per hand pose of a POSES.json file, on parallel threads");
  command->add_option("WORLD", options->file, "World file (or a robot or body file)")->required();
  command
      ->add_option("POSES", options->poses_file,
                   "JSON file {\"poses\": [{\"position\": [x, y, z], \"quaternion\": [w, x, y, z], "
                   "\"dofs\": [...]}]}: palm poses in the world frame (m), DOFs in rad or m")
      ->required();
  command->add_option("--approach", options->approach_mm,
                      "From each pose, move the hand up to MM millimetres along its approach "
                      "direction, stopping at the first contact (default: 0, no approach)");
  command->add_option("--hand-material", options->hand_material, "Set the palm's material");
  command->add_option("--finger-material", options->finger_material,
                      "Set the material of every link of the fingers");
  command->add_option("--contact-threshold", options->contact_threshold_mm,
                      "Bodies closer than MM millimetres touch (default: the world's, 0.1)");
  command->add_option("--threads", options->threads,
                      "Run N grasps in parallel (default: 0, one thread per core)");
  command->add_option("--hand", options->hand,
                      "Grasp with the robot of this name (default: the first hand)");
  command->add_flag("!--no-volume", options->volume,
                    "Grade the grasp without the volume: force closure and epsilon from the "
                    "support search, without building the hull (much faster)");
  command->add_flag("--soft-fingers", options->soft_fingers,
                    "Grade each grasp with soft-finger contacts: torsional friction from the "
                    "curvature of the object and finger meshes (5 N, 3 mm rubber layer)");
  command->add_flag("--json", options->json,
                    "Print one JSON object in SI units (m, rad) instead of a summary");
  command->add_option("--models-root", options->models_root, "Folder holding models/")
      ->check(CLI::ExistingDirectory);
  return command;
}

void RunBatchCommand(const BatchCommandOptions& options, std::ostream& out) {
  motion::GraspTrialOptions trial_options;
  trial_options.approach_distance = ApproachDistanceMetres(options.approach_mm, "--approach");
  if (options.contact_threshold_mm)
    CheckContactThreshold(*options.contact_threshold_mm, "--contact-threshold");
  if (options.threads < 0)
    throw InputError(
        InputLocation{"", 0, "--threads"},
        "the thread count must be >= 0 (0: one per core), not " + std::to_string(options.threads));

  GraspWorldOptions world_options;
  world_options.file = options.file;
  world_options.models_root = options.models_root;
  world_options.hand_name = options.hand;
  world_options.contact_threshold_mm = options.contact_threshold_mm;
  world_options.palm_material = options.hand_material;
  world_options.link_material = options.finger_material;
  const GraspSetup setup = LoadGraspSetup(world_options);
  trial_options.evaluate_quality =
      MakeTrialQualityHook(setup.object, options.volume, options.soft_fingers);
  const auto poses =
      ReadPosesFile(options.poses_file, *setup.scene.world().robots[setup.hand].model);

  const int threads = ResolveThreadCount(options.threads, poses.size());
  const auto start = std::chrono::steady_clock::now();
  std::vector<motion::GraspTrialResult> results;
  {
    BatchProgress progress(static_cast<int>(poses.size()));
    results = motion::RunGraspBatch(setup.scene, setup.hand, setup.object, poses, trial_options,
                                    threads, [&progress](int done) { progress.Report(done); });
  }  // the progress line is gone before the report is written
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  BatchRun run{options.file, options.poses_file, setup, trial_options, {}, {}, threads, wall_ms};
  run.soft_fingers = options.soft_fingers;
  run.results = std::move(results);
  for (const auto& result : run.results)
    run.reports.push_back(MakeTrialReport(setup.scene, setup.hand, trial_options, result));
  out << (options.json ? DumpDocument(BatchJson(run)) : BatchText(run)) << std::flush;
}

}  // namespace graspsim::cli
