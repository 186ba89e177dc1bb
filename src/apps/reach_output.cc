#include "reach_output.h"

#include <cmath>

#include <Eigen/Geometry>

#include "text_units.h"

namespace graspsim::cli {
namespace {

const std::string& RobotName(const ReachRun& run, int robot) {
  return run.scene.world().robots[robot].model->name;
}

std::string DofText(const ReachRun& run, const multibody::CarrierDofs& carrier) {
  const auto& model = *run.scene.world().robots[carrier.robot].model;
  std::string text = "  " + model.name + " DOFs: ";
  // A value below 1e-9 (rad or m) is the rounding of the solve (a wrist left at 4e-10 rad).
  for (size_t d = 0; d < carrier.dof_values.size(); ++d) {
    const double value = std::abs(carrier.dof_values[d]) < 1e-9 ? 0 : carrier.dof_values[d];
    text += (d ? ", " : "") + Value(value, model.dofs[d].prismatic);
  }
  return text + "\n";
}

std::string CarrierNames(const ReachRun& run, const std::vector<multibody::CarrierDofs>& carriers) {
  std::string names;
  for (size_t i = 0; i < carriers.size(); ++i)
    names += (i == 0                     ? ""
              : i + 1 == carriers.size() ? " and "
                                         : ", ") +
             RobotName(run, carriers[i].robot);
  return names;
}

}  // namespace

std::string ReachText(const ReachRun& run) {
  const auto& result = run.result;
  const auto carriers = multibody::CalcCarriers(run.scene.world(), run.robot);
  std::string text = run.file + ": can " + RobotName(run, run.robot) + " be placed at the pose";
  if (!carriers.empty()) {
    text += " by ";
    for (size_t i = 0; i < carriers.size(); ++i)
      text += (i ? " on " : "") + RobotName(run, carriers[i].robot);
  }
  text += "?\nUnits: mm, degrees; world frame (--json gives SI units)\n";
  text +=
      "  pose: " + Pose(run.X_WBase.translation(), math::Quaternion(run.X_WBase.linear())) + "\n";
  if (result.reachable) {
    text += "  reachable: yes";
    text += result.carriers.empty() ? ", nothing carrying it needs to move\n"
                                    : ", moving " + CarrierNames(run, result.carriers) + "\n";
  } else {
    text += "  reachable: no: " + result.reason + "\n";
    if (!result.carriers.empty()) text += "  closest configuration found:\n";
  }
  for (const auto& carrier : result.carriers) text += DofText(run, carrier);
  if (!result.carriers.empty())
    text += "  base pose error: " + Millimetres(result.position_error) + ", " +
            Degrees(result.orientation_error) + "\n";
  text += "  configurations tried: " + std::to_string(result.configurations_tried) +
          ", reaching the pose: " + std::to_string(result.configurations_reaching) + "\n";
  if (!result.collisions.empty()) {
    text += "  collisions:";
    for (size_t i = 0; i < result.collisions.size(); ++i)
      text += std::string(i ? ";" : "") + " " + result.collisions[i].first + " with " +
              result.collisions[i].second;
    text += "\n";
  }
  return text;
}

Json ReachJson(const ReachRun& run) {
  const auto& result = run.result;
  Json carried_by = Json::array();
  for (const auto& carrier : multibody::CalcCarriers(run.scene.world(), run.robot))
    carried_by.push_back({{"robot", RobotName(run, carrier.robot)},
                          {"index", carrier.robot},
                          {"chain", carrier.chain}});
  Json moves = Json::array();
  for (const auto& carrier : result.carriers)
    moves.push_back({{"robot", RobotName(run, carrier.robot)},
                     {"index", carrier.robot},
                     {"dofs", carrier.dof_values}});
  Json collisions = Json::array();
  for (const auto& [a, b] : result.collisions) collisions.push_back(Json::array({a, b}));
  return {{"file", run.file},
          {"robot", RobotName(run, run.robot)},
          {"pose", PoseJson(run.X_WBase)},
          {"carried_by", carried_by},
          {"reachable", result.reachable},
          {"reason", result.reason},
          {"carriers", moves},
          {"levels_used", result.levels_used},
          {"position_error", result.position_error},
          {"orientation_error", result.orientation_error},
          {"configurations_tried", result.configurations_tried},
          {"configurations_reaching", result.configurations_reaching},
          {"collisions", collisions}};
}

}  // namespace graspsim::cli
