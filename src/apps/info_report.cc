#include "info_report.h"

#include <cstddef>
#include <system_error>

#include "graspsim/common/error.h"
#include "input_files.h"

namespace graspsim::cli {
namespace {

using math::RigidTransform;

PoseReport MakePose(const RigidTransform& X_WB) {
  PoseReport pose;
  pose.p_W = X_WB.translation();
  pose.R_W = math::CanonicalQuaternion(X_WB);
  return pose;
}

int CountTriangles(const multibody::BodyModel& body) {
  // Loaders promise a mesh, but a report must not crash on a model built some other way.
  return body.mesh ? static_cast<int>(body.mesh->triangles.size()) : 0;
}

LinkReport MakeLink(const multibody::BodyModel& body, const RigidTransform& X_WB) {
  LinkReport link;
  link.name = body.name;
  link.material = body.material;
  link.mass = body.mass_properties.mass;
  link.p_WBcm = X_WB * body.mass_properties.p_BBcm_B;
  link.pose = MakePose(X_WB);
  link.triangles = CountTriangles(body);
  return link;
}

BodyReport MakeBody(const multibody::BodyModel& model, multibody::BodyRole role,
                    const RigidTransform& X_WB) {
  BodyReport body;
  body.name = model.name;
  body.role = role;
  body.material = model.material;
  body.mass = model.mass_properties.mass;
  body.p_WBcm = X_WB * model.mass_properties.p_BBcm_B;
  body.I_Bcm_B = model.mass_properties.I_Bcm_B;
  body.max_radius = model.mass_properties.max_radius;
  body.triangles = CountTriangles(model);
  body.pose = MakePose(X_WB);
  return body;
}

RobotReport MakeRobot(const multibody::RobotModel& model, const multibody::RobotState& state,
                      const multibody::RobotPoses& poses) {
  RobotReport robot;
  robot.name = model.name;
  robot.class_name = model.class_name;

  for (std::size_t i = 0; i < model.dofs.size(); ++i) {
    const multibody::DofModel& dof = model.dofs[i];
    DofReport report;
    report.index = static_cast<int>(i);
    report.type = dof.type;
    report.prismatic = dof.prismatic;
    report.value = state.dof_values.at(i);
    report.min_value = dof.min_value;
    report.max_value = dof.max_value;
    robot.dofs.push_back(report);
  }

  const auto q = multibody::CalcJointValues(model, state);
  robot.links.push_back(MakeLink(model.palm, poses.X_WPalm));
  for (std::size_t c = 0; c < model.chains.size(); ++c) {
    const multibody::ChainModel& chain = model.chains[c];
    ChainReport report;
    for (std::size_t j = 0; j < chain.joints.size(); ++j) {
      const multibody::JointModel& joint = chain.joints[j];
      report.joints.push_back({joint.type, q.at(c).at(j), joint.min_value, joint.max_value});
    }
    for (std::size_t l = 0; l < chain.links.size(); ++l) {
      report.link_names.push_back(chain.links[l].body.name);
      robot.links.push_back(MakeLink(chain.links[l].body, poses.X_WLink.at(c).at(l)));
    }
    robot.chains.push_back(std::move(report));
  }
  return robot;
}

}  // namespace

InfoReport MakeWorldReport(const multibody::World& world) {
  const multibody::WorldModel& model = world.model;
  // CalcWorldPoses validates the state against the model first, so indexing below is safe.
  const multibody::WorldPoses poses = multibody::CalcWorldPoses(model, world.state);

  InfoReport report;
  report.kind = io::GraspItFileKind::kWorld;
  for (std::size_t r = 0; r < model.robots.size(); ++r) {
    RobotReport robot = MakeRobot(*model.robots[r].model, world.state.robots[r], poses.robots[r]);
    if (const auto* connection = model.FindParentConnection(static_cast<int>(r)))
      robot.parent = ParentReport{connection->parent_robot, connection->parent_chain};
    report.robots.push_back(std::move(robot));
  }
  // Mount pieces belong to the child robot (GraspIt! loads them as its links, named
  // <robot>_mount), so they are listed after that robot's chain links.
  for (std::size_t i = 0; i < model.connections.size(); ++i) {
    const multibody::RobotConnection& connection = model.connections[i];
    if (connection.mount)
      report.robots.at(connection.child_robot)
          .links.push_back(MakeLink(*connection.mount, poses.X_WMount.at(i)));
  }
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const multibody::WorldBody& body = model.bodies[b];
    report.bodies.push_back(MakeBody(*body.model, body.role, poses.X_WBody.at(b)));
  }
  return report;
}

InfoReport MakeRobotReport(const multibody::RobotModel& robot) {
  const multibody::RobotState state = multibody::MakeDefaultState(robot);
  multibody::ValidateState(robot, state);
  multibody::RobotPoses poses;
  multibody::CalcRobotPoses(robot, state, RigidTransform::Identity(), &poses);

  InfoReport report;
  report.kind = io::GraspItFileKind::kRobot;
  report.robots.push_back(MakeRobot(robot, state, poses));
  return report;
}

InfoReport MakeBodyReport(const multibody::BodyModel& body) {
  InfoReport report;
  report.kind = io::GraspItFileKind::kBody;
  // A body file alone is something to grasp: GraspIt!'s "import object" loads it graspable.
  report.bodies.push_back(
      MakeBody(body, multibody::BodyRole::kGraspable, RigidTransform::Identity()));
  return report;
}

InfoReport MakeInfoReport(const std::filesystem::path& file, const io::LoadOptions& options) {
  CheckInputFile(file, "a GraspIt! file");

  InfoReport report;
  switch (io::DetectFileKind(file)) {
    case io::GraspItFileKind::kRobot:
      report = MakeRobotReport(io::LoadRobotFile(file, options));
      break;
    case io::GraspItFileKind::kBody:
      report = MakeBodyReport(io::LoadBodyFile(file, options));
      break;
    case io::GraspItFileKind::kWorld:
      report = MakeWorldReport(io::LoadWorldFile(file, options));
      break;
  }
  report.file = file;
  return report;
}

}  // namespace graspsim::cli
