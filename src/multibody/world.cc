#include "graspsim/multibody/world.h"

#include <string>

#include "graspsim/common/error.h"

namespace graspsim::multibody {

const RobotConnection* WorldModel::FindParentConnection(int robot) const {
  for (const auto& connection : connections)
    if (connection.child_robot == robot) return &connection;
  return nullptr;
}

void ValidateWorld(const World& world) {
  const WorldModel& model = world.model;
  const WorldState& state = world.state;
  if (state.X_WBody.size() != model.bodies.size())
    throw InputError("world state has " + std::to_string(state.X_WBody.size()) +
                     " body poses for " + std::to_string(model.bodies.size()) + " bodies");
  if (state.X_WRobot.size() != model.robots.size() || state.robots.size() != model.robots.size())
    throw InputError("world state does not match its " + std::to_string(model.robots.size()) +
                     " robots");
  for (size_t r = 0; r < model.robots.size(); ++r)
    ValidateState(*model.robots[r].model, state.robots[r]);
  const int robot_count = static_cast<int>(model.robots.size());
  std::vector<int> parent(robot_count, -1);
  for (const auto& c : model.connections) {
    if (c.parent_robot < 0 || c.parent_robot >= robot_count || c.child_robot < 0 ||
        c.child_robot >= robot_count || c.parent_robot == c.child_robot)
      throw InputError("connection of robot " + std::to_string(c.child_robot) + " to robot " +
                       std::to_string(c.parent_robot) + ": no such robot pair (world has " +
                       std::to_string(robot_count) + " robots)");
    const auto& parent_model = *model.robots[c.parent_robot].model;
    if (c.parent_chain < 0 || c.parent_chain >= static_cast<int>(parent_model.chains.size()) ||
        parent_model.chains[c.parent_chain].links.empty())
      throw InputError("connection to robot " + std::to_string(c.parent_robot) + ": no chain " +
                       std::to_string(c.parent_chain) + " with links (robot has " +
                       std::to_string(parent_model.chains.size()) + " chains)");
    if (parent[c.child_robot] != -1)
      throw InputError("robot " + std::to_string(c.child_robot) + " is connected twice");
    parent[c.child_robot] = c.parent_robot;
  }
  for (int r = 0; r < robot_count; ++r) {
    int steps = 0;
    for (int p = parent[r]; p != -1; p = parent[p])
      if (++steps > robot_count)
        throw InputError("robot connections form a cycle through robot " + std::to_string(r));
  }
}

void StorePalmPoses(const WorldPoses& poses, WorldState* state) {
  for (size_t r = 0; r < poses.robots.size(); ++r) state->X_WRobot[r] = poses.robots[r].X_WPalm;
}

WorldPoses CalcWorldPoses(const WorldModel& model, const WorldState& state) {
  ValidateWorld(World{model, state});
  WorldPoses poses;
  poses.X_WBody = state.X_WBody;
  const size_t robot_count = model.robots.size();
  poses.robots.resize(robot_count);
  poses.X_WMount.assign(model.connections.size(), math::RigidTransform::Identity());
  // Parents before children: repeat until every robot is placed (trees are shallow).
  std::vector<bool> placed(robot_count, false);
  for (size_t pass = 0, done = 0; done < robot_count && pass <= robot_count; ++pass) {
    for (size_t r = 0; r < robot_count; ++r) {
      if (placed[r]) continue;
      const RobotModel& robot = *model.robots[r].model;
      const RobotConnection* connection = model.FindParentConnection(static_cast<int>(r));
      if (!connection) {
        CalcRobotPoses(robot, state.robots[r], state.X_WRobot[r], &poses.robots[r]);
      } else {
        if (!placed[connection->parent_robot]) continue;
        const auto& parent = *model.robots[connection->parent_robot].model;
        const math::RigidTransform X_WChild =
            CalcChainEndPose(parent, poses.robots[connection->parent_robot],
                             connection->parent_chain) *
            connection->X_EndChild;
        CalcRobotPoses(robot, state.robots[r], X_WChild, &poses.robots[r]);
        poses.X_WMount[connection - model.connections.data()] = X_WChild;
      }
      placed[r] = true;
      ++done;
    }
  }
  return poses;
}

}  // namespace graspsim::multibody
