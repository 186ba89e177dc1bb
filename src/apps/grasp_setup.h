// What `grasp` and `batch` share before the first motion: checking their numeric options, loading
// the world, choosing the hand and the object, setting materials and the contact threshold, and
// building the Scene the trials run in.
#pragma once

#include <optional>
#include <string>

#include "graspsim/motion/grasp_trial.h"
#include "graspsim/motion/scene.h"

namespace graspsim::cli {

struct GraspWorldOptions {
  std::string file;
  std::string models_root;                     ///< empty: as for `info`
  std::string hand_name;                       ///< empty: the first robot that is a hand
  std::optional<double> contact_threshold_mm;  ///< none: the world's (0.1 mm by default)
  std::string palm_material;                   ///< empty: as the robot file says
  std::string link_material;                   ///< empty: as the robot file says
  /// The options that set the materials, for messages (`grasp` sets both with --material).
  const char* palm_material_option = "--hand-material";
  const char* link_material_option = "--finger-material";
};

/// A loaded world ready for grasp trials of `hand` (robot index) on `object` (body index).
struct GraspSetup {
  motion::Scene scene;
  int hand = 0;
  int object = 0;
};

/// Throws InputError naming `option` unless `mm` is finite and >= 0; returns metres.
double ApproachDistanceMetres(double mm, const char* option);
/// Throws InputError unless the threshold is finite and > 0 (mm).
void CheckContactThreshold(double mm, const char* option);

/// Options for the world `file` with `material` (empty: the robot file's) on every body of the
/// hand, as `grasp` and `render` take it (`--material`).
GraspWorldOptions HandMaterialWorldOptions(const std::string& file, const std::string& models_root,
                                           const std::string& hand, const std::string& material);

/// The hand where the world file puts it, with the file's DOF values.
motion::HandPose WorldHandPose(const GraspSetup& setup);

/// Loads the world and applies the options. Throws InputError naming the file or the option when
/// the world has no hand or no graspable body, --hand names no hand, or a material is unknown.
GraspSetup LoadGraspSetup(const GraspWorldOptions& options);

}  // namespace graspsim::cli
