// One picture of a world: what `render` draws and what `figures` regenerates the paper's figures
// with. Loading, the optional grasp (approach, auto-grasp, quality with the volume and the
// chosen projections of the wrench space), the scene snapshot and the camera, then the image.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graspsim/grasp/grasp_quality.h"
#include "graspsim/math/rigid_transform.h"
#include "graspsim/render_offscreen/image.h"
#include "graspsim/scene/scene_snapshot.h"

namespace graspsim::cli {

struct RenderJob {
  std::string file;
  std::string models_root;
  int width = 800;
  int height = 600;
  /// Inventor camera pose (looks along its −z, up +y); none: the world's camera, else view all.
  std::optional<math::RigidTransform> X_WCamera;
  bool view_all = false;  ///< frame everything even when the world has a camera
  bool grasp = false;     ///< approach and auto-grasp with the world's hand first
  std::string hand;       ///< empty: the world's first hand
  std::string material;   ///< empty: the robot file's; else every body of the hand
  double approach_mm = 0;
  std::vector<std::string> projections;  ///< "force" and/or "torque" (needs grasp)
};

struct RenderOutcome {
  scene::SceneSnapshot snapshot;
  render_offscreen::Image image;
  int contacts = 0;  ///< touching points drawn as cones
  std::optional<grasp::GraspQuality> quality;
  std::string grasp_error;  ///< why the grasp did not touch the object, if it did not
};

/// Throws InputError (naming the option) for bad input before rendering anything.
RenderOutcome RunRenderJob(const RenderJob& job);

/// Reads an Inventor camera pose "(qx qy qz qw)[x y z]" (quaternion in Inventor's x y z w order,
/// position in mm). Throws InputError naming `what`.
math::RigidTransform ParseCameraText(const std::string& text, const std::string& what);

}  // namespace graspsim::cli
