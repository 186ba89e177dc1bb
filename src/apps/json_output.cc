#include "json_output.h"

#include <string>

#include "json_values.h"

namespace graspsim::cli {
namespace {

using json = Json;
using cli::ToJson;  // the vector form, beside the overloads below

json ToJson(const PoseReport& pose) { return PoseJson(pose.p_W, pose.R_W); }

const char* DofTypeCode(multibody::DofType type) {
  // The letters of GraspIt!'s <dof type="...">.
  switch (type) {
    case multibody::DofType::kRigid:
      return "r";
    case multibody::DofType::kBreakaway:
      return "b";
    case multibody::DofType::kCompliant:
      return "c";
  }
  return "?";
}

const char* JointTypeName(multibody::JointType type) {
  return type == multibody::JointType::kPrismatic ? "prismatic" : "revolute";
}

const char* RoleName(multibody::BodyRole role) {
  return role == multibody::BodyRole::kGraspable ? "graspable" : "obstacle";
}

const char* KindName(io::GraspItFileKind kind) {
  switch (kind) {
    case io::GraspItFileKind::kRobot:
      return "robot";
    case io::GraspItFileKind::kBody:
      return "body";
    case io::GraspItFileKind::kWorld:
      return "world";
  }
  return "?";
}

json ToJson(const LinkReport& link) {
  json object;
  object["name"] = link.name;
  object["material"] = link.material;
  object["mass"] = link.mass;
  object["center_of_mass"] = ToJson(link.p_WBcm);
  object["triangles"] = link.triangles;
  object["pose"] = ToJson(link.pose);
  return object;
}

json ToJson(const RobotReport& robot) {
  json dofs = json::array();
  for (const DofReport& dof : robot.dofs)
    dofs.push_back({{"index", dof.index},
                    {"type", DofTypeCode(dof.type)},
                    {"prismatic", dof.prismatic},
                    {"value", dof.value},
                    {"min", dof.min_value},
                    {"max", dof.max_value}});

  json chains = json::array();
  for (const ChainReport& chain : robot.chains) {
    json joints = json::array();
    for (const JointReport& joint : chain.joints)
      joints.push_back({{"type", JointTypeName(joint.type)},
                        {"value", joint.value},
                        {"min", joint.min_value},
                        {"max", joint.max_value}});
    chains.push_back({{"joints", std::move(joints)}, {"links", chain.link_names}});
  }

  json links = json::array();
  for (const LinkReport& link : robot.links) links.push_back(ToJson(link));

  json parent = nullptr;
  if (robot.parent) parent = {{"robot", robot.parent->robot}, {"chain", robot.parent->chain}};

  json object;
  object["name"] = robot.name;
  object["type"] = robot.class_name;
  object["parent"] = std::move(parent);
  object["dofs"] = std::move(dofs);
  object["chains"] = std::move(chains);
  object["links"] = std::move(links);
  return object;
}

json ToJson(const BodyReport& body) {
  json inertia = json::array();
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) inertia.push_back(body.I_Bcm_B(row, col));
  return {
      {"name", body.name},
      {"role", RoleName(body.role)},
      {"material", body.material},
      {"mass", body.mass},
      {"center_of_mass", ToJson(body.p_WBcm)},
      {"inertia", std::move(inertia)},
      {"max_radius", body.max_radius},
      {"triangles", body.triangles},
      {"pose", ToJson(body.pose)},
  };
}

}  // namespace

nlohmann::ordered_json ToJson(const InfoReport& report) {
  json robots = json::array();
  for (const RobotReport& robot : report.robots) robots.push_back(ToJson(robot));
  json bodies = json::array();
  for (const BodyReport& body : report.bodies) bodies.push_back(ToJson(body));
  return {
      {"file", report.file.string()},
      {"kind", KindName(report.kind)},
      {"robots", std::move(robots)},
      {"bodies", std::move(bodies)},
  };
}

}  // namespace graspsim::cli
