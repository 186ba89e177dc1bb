#include "grasp_command.h"

#include <optional>

#include "grasp_forces_report.h"
#include "grasp_output.h"
#include "grasp_setup.h"
#include "json_values.h"
#include "trial_quality.h"
#include "trial_report.h"

namespace graspsim::cli {

CLI::App* AddGraspCommand(CLI::App& app, GraspCommandOptions* options) {
  CLI::App* command = app.add_subcommand(
      "grasp", "Approach and auto-grasp with a world's hand, then print the contacts it made");
  command->add_option("WORLD", options->file, "World file (or a robot or body file)")->required();
  command->add_option("--hand", options->hand,
                      "Grasp with the robot of this name (default: the first hand)");
  command->add_option("--approach", options->approach_mm,
                      "First move the hand up to MM millimetres along its approach direction, "
                      "stopping at the first contact (default: 0, no approach)");
  command->add_option("--material", options->material,
                      "Set the material of every body of the hand (palm and links)");
  command->add_option("--contact-threshold", options->contact_threshold_mm,
                      "Bodies closer than MM millimetres touch (default: the world's, 0.1)");
  command->add_flag("--forces", options->forces,
                    "After the grasp, optimise the contact forces that hold the object's weight "
                    "(smallest largest normal force, within the DOF effort limits) and report "
                    "them, the DOF torques and the grasp's manipulability");
  command->add_flag("--soft-fingers", options->soft_fingers,
                    "Grade the grasp with soft-finger contacts: torsional friction from the "
                    "curvature of the object and finger meshes (5 N, 3 mm rubber layer)");
  command->add_flag("!--no-volume", options->volume,
                    "Grade the grasp without the volume: force closure and epsilon from the "
                    "support search, without building the hull (much faster)");
  command->add_flag("--json", options->json,
                    "Print one JSON object in SI units (m, rad) instead of a summary");
  command->add_option("--models-root", options->models_root, "Folder holding models/")
      ->check(CLI::ExistingDirectory);
  return command;
}

void RunGraspCommand(const GraspCommandOptions& options, std::ostream& out) {
  motion::GraspTrialOptions trial_options;
  trial_options.approach_distance = ApproachDistanceMetres(options.approach_mm, "--approach");
  if (options.contact_threshold_mm)
    CheckContactThreshold(*options.contact_threshold_mm, "--contact-threshold");

  GraspWorldOptions world_options =
      HandMaterialWorldOptions(options.file, options.models_root, options.hand, options.material);
  world_options.contact_threshold_mm = options.contact_threshold_mm;
  const GraspSetup setup = LoadGraspSetup(world_options);
  trial_options.evaluate_quality =
      MakeTrialQualityHook(setup.object, options.volume, options.soft_fingers);

  const motion::HandPose start = WorldHandPose(setup);
  auto state = motion::MakeSceneState(setup.scene, setup.scene.initial_state());
  const motion::GraspTrialResult result =
      motion::RunGraspTrial(setup.scene, setup.hand, setup.object, start, trial_options, &state);

  std::optional<ForcesReport> forces;
  if (options.forces && result.ok)
    forces = MakeForcesReport(setup.scene, setup.hand, setup.object, result);
  GraspRun run{options.file,
               setup,
               trial_options,
               start,
               MakeTrialReport(setup.scene, setup.hand, trial_options, result),
               forces ? &*forces : nullptr,
               options.forces,
               options.soft_fingers};
  out << (options.json ? DumpDocument(GraspJson(run)) : GraspText(run)) << std::flush;
}

}  // namespace graspsim::cli
