#include "grasp_setup.h"

#include <cmath>
#include <memory>
#include <utility>

#include "graspsim/common/error.h"
#include "graspsim/io/graspit_files.h"
#include "graspsim/io/graspit_units.h"
#include "input_files.h"
#include "text_units.h"

namespace graspsim::cli {
namespace {

std::string NameList(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

std::vector<std::string> RobotNames(const multibody::WorldModel& world, bool hands_only) {
  std::vector<std::string> names;
  for (const auto& robot : world.robots)
    if (!hands_only || robot.model->is_hand()) names.push_back(robot.model->name);
  return names;
}

int ChooseHand(const multibody::WorldModel& world, const GraspWorldOptions& options) {
  const int count = static_cast<int>(world.robots.size());
  if (options.hand_name.empty()) {
    for (int r = 0; r < count; ++r)
      if (world.robots[r].model->is_hand()) return r;
    throw InputError(
        InputLocation{options.file, 0, ""},
        "the world has no hand to grasp with (robots: " + NameList(RobotNames(world, false)) + ")");
  }
  for (int r = 0; r < count; ++r) {
    const auto& model = *world.robots[r].model;
    if (model.name != options.hand_name) continue;
    if (model.is_hand()) return r;
    throw InputError(InputLocation{options.file, 0, "--hand"},
                     "robot \"" + model.name + "\" is of type " + model.class_name +
                         ", which cannot grasp (hands: " + NameList(RobotNames(world, true)) + ")");
  }
  throw InputError(InputLocation{options.file, 0, "--hand"},
                   "no robot named \"" + options.hand_name +
                       "\" (hands: " + NameList(RobotNames(world, true)) + ")");
}

int ChooseObject(const multibody::WorldModel& world, const std::string& file) {
  std::vector<std::string> bodies;
  for (size_t b = 0; b < world.bodies.size(); ++b) {
    if (world.bodies[b].role == multibody::BodyRole::kGraspable) return static_cast<int>(b);
    bodies.push_back(world.bodies[b].model->name + " (obstacle)");
  }
  throw InputError(InputLocation{file, 0, ""},
                   "the world has no graspable body (bodies: " + NameList(bodies) + ")");
}

/// Checks a material option against the world's table, so the message names the option.
void CheckMaterial(const multibody::MaterialTable& materials, const std::string& name,
                   const char* option) {
  try {
    materials.FindOrThrow(name);
  } catch (const InputError& error) {
    throw InputError(InputLocation{"", 0, option}, error.problem());
  }
}

/// Models are shared and immutable: the hand gets a copy with the new materials.
void SetHandMaterials(multibody::WorldRobot* robot, const std::string& palm_material,
                      const std::string& link_material) {
  if (palm_material.empty() && link_material.empty()) return;
  auto model = std::make_shared<multibody::RobotModel>(*robot->model);
  if (!palm_material.empty()) model->palm.material = palm_material;
  if (!link_material.empty())
    for (auto& chain : model->chains)
      for (auto& link : chain.links) link.body.material = link_material;
  robot->model = std::move(model);
}

}  // namespace

double ApproachDistanceMetres(double mm, const char* option) {
  if (!(std::isfinite(mm) && mm >= 0))
    throw InputError(
        InputLocation{"", 0, option},
        "the approach distance must be a finite number of millimetres >= 0, not " + Number(mm));
  return io::MillimetresToMetres(mm);
}

void CheckContactThreshold(double mm, const char* option) {
  if (!(std::isfinite(mm) && mm > 0))
    throw InputError(
        InputLocation{"", 0, option},
        "the contact threshold must be a finite number of millimetres > 0, not " + Number(mm));
}

GraspSetup LoadGraspSetup(const GraspWorldOptions& options) {
  CheckInputFile(options.file, "a world file");
  io::LoadOptions load_options;
  load_options.models_root = options.models_root;
  multibody::World world = io::LoadFileAsWorld(options.file, load_options);
  const int hand = ChooseHand(world.model, options);
  const int object = ChooseObject(world.model, options.file);
  if (options.contact_threshold_mm)
    world.model.contact_threshold = io::MillimetresToMetres(*options.contact_threshold_mm);
  if (!options.palm_material.empty())
    CheckMaterial(world.model.materials, options.palm_material, options.palm_material_option);
  if (!options.link_material.empty())
    CheckMaterial(world.model.materials, options.link_material, options.link_material_option);
  SetHandMaterials(&world.model.robots[hand], options.palm_material, options.link_material);
  return GraspSetup{motion::Scene(std::move(world)), hand, object};
}

GraspWorldOptions HandMaterialWorldOptions(const std::string& file, const std::string& models_root,
                                           const std::string& hand, const std::string& material) {
  GraspWorldOptions options;
  options.file = file;
  options.models_root = models_root;
  options.hand_name = hand;
  options.palm_material = material;
  options.link_material = material;
  options.palm_material_option = options.link_material_option = "--material";
  return options;
}

motion::HandPose WorldHandPose(const GraspSetup& setup) {
  const auto& initial = setup.scene.initial_state();
  motion::HandPose pose;
  pose.X_WPalm = initial.X_WRobot[setup.hand];
  pose.dofs = initial.robots[setup.hand].dof_values;
  return pose;
}

}  // namespace graspsim::cli
