#include "render_job.h"

#include <algorithm>

#include "grasp_setup.h"
#include "graspsim/common/error.h"
#include "graspsim/grasp/object_grasp.h"
#include "graspsim/grasp/wrench_projection.h"
#include "graspsim/grasp/wrench_space.h"
#include "graspsim/io/graspit_files.h"
#include "graspsim/io/pose_text.h"
#include "graspsim/motion/grasp_trial.h"
#include "graspsim/render_offscreen/offscreen_renderer.h"
#include "graspsim/scene/scene_builder.h"
#include "input_files.h"

namespace graspsim::cli {
namespace {

constexpr int kConeEdges = 8;

void CheckJob(const RenderJob& job) {
  if (job.width < 1 || job.height < 1 || job.width > 16384 || job.height > 16384)
    throw InputError(InputLocation{"", 0, "--size"},
                     "the image size must be between 1 and 16384 pixels each way, not " +
                         std::to_string(job.width) + "x" + std::to_string(job.height));
  if (job.X_WCamera && job.view_all)
    throw InputError(InputLocation{"", 0, "--camera"},
                     "--camera and --view-all both choose the view: give one of them");
  for (const auto& projection : job.projections) {
    if (projection != "force" && projection != "torque")
      throw InputError(InputLocation{"", 0, "--projection"},
                       "--projection must be force or torque, not \"" + projection + "\"");
    if (!job.grasp)
      throw InputError(InputLocation{"", 0, "--projection"},
                       "a projection of the grasp wrench space needs --grasp");
  }
  if (!job.grasp && (!job.hand.empty() || !job.material.empty() || job.approach_mm != 0))
    throw InputError(InputLocation{"", 0, "--grasp"},
                     "--hand, --material and --approach only apply with --grasp");
}

// The view: as asked, else the world's camera (copied by the snapshot), else everything framed.
void SetCamera(const RenderJob& job, scene::SceneSnapshot* snapshot) {
  if (job.view_all) snapshot->camera.reset();
  if (!job.X_WCamera) return;
  scene::CameraItem camera = snapshot->camera.value_or(scene::CameraItem{});
  camera.p_W = job.X_WCamera->translation();
  camera.R_WC = math::Quaternion(job.X_WCamera->linear());
  snapshot->camera = camera;
}

}  // namespace

math::RigidTransform ParseCameraText(const std::string& text, const std::string& what) {
  // Same grammar as a pose, the quaternion's components in Inventor's order.
  const math::RigidTransform X_read = io::ParsePoseText(text, what);
  const math::Quaternion read(X_read.linear());  // (w, x, y, z) = the text's (qx, qy, qz, qw)
  math::RigidTransform X = math::RigidTransform::Identity();
  X.linear() = math::Quaternion(read.z(), read.w(), read.x(), read.y()).toRotationMatrix();
  X.translation() = X_read.translation();
  return X;
}

RenderOutcome RunRenderJob(const RenderJob& job) {
  CheckJob(job);
  RenderOutcome outcome;
  if (!job.grasp) {
    CheckInputFile(job.file, "a world file");
    io::LoadOptions load_options;
    load_options.models_root = job.models_root;
    const motion::Scene scene(io::LoadFileAsWorld(job.file, load_options));
    const motion::SceneState state = motion::MakeSceneState(scene, scene.initial_state());
    outcome.snapshot = scene::BuildSceneSnapshot(scene, state);
  } else {
    const GraspSetup setup =
        LoadGraspSetup(HandMaterialWorldOptions(job.file, job.models_root, job.hand, job.material));
    motion::GraspTrialOptions trial_options;
    trial_options.approach_distance = ApproachDistanceMetres(job.approach_mm, "--approach");
    const auto& initial = setup.scene.initial_state();
    motion::SceneState state = motion::MakeSceneState(setup.scene, initial);
    const motion::HandPose start = WorldHandPose(setup);
    const motion::GraspTrialResult trial =
        motion::RunGraspTrial(setup.scene, setup.hand, setup.object, start, trial_options, &state);
    outcome.grasp_error = trial.error;
    outcome.snapshot = scene::BuildSceneSnapshot(setup.scene, state);
    if (trial.ok) {
      // The full hull: the volume for the overlay and the facets the projections slice.
      const auto& object = *setup.scene.world().bodies[setup.object].model;
      const grasp::GraspContacts contacts = grasp::ObjectGraspFromContacts(
          trial.object_contacts, object, initial.X_WBody[setup.object]);
      grasp::WrenchSpaceOptions space_options;
      space_options.volume = true;
      const grasp::WrenchSpace space =
          grasp::BuildWrenchSpace(grasp::CalcGraspWrenches(contacts, kConeEdges), space_options);
      outcome.quality = grasp::CalcGraspQuality(space);
      std::vector<grasp::WrenchProjection> projections;
      for (const auto& name : job.projections)
        projections.push_back(grasp::ProjectWrenchSpace(
            space, name == "force" ? grasp::ForceSpaceSlice() : grasp::TorqueSpaceSlice()));
      scene::AddGraspDrawing(setup.scene, state, setup.object, *outcome.quality, projections,
                             &outcome.snapshot);
    } else {
      outcome.snapshot.text.push_back("grasp: " + trial.error);
    }
  }
  outcome.contacts = static_cast<int>(outcome.snapshot.cones.size());
  SetCamera(job, &outcome.snapshot);
  outcome.image = render_offscreen::RenderToImage(outcome.snapshot, job.width, job.height);
  return outcome;
}

}  // namespace graspsim::cli
