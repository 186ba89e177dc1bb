#include "text_output.h"

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

#include "graspsim/io/graspit_units.h"
#include "text_units.h"

namespace graspsim::cli {
namespace {

std::string PoseText(const PoseReport& pose) { return Pose(pose.p_W, pose.R_W); }

std::string Range(double min_value, double max_value, bool prismatic) {
  return "[" + Value(min_value, prismatic) + ", " + Value(max_value, prismatic) + "]";
}

const char* DofTypeName(multibody::DofType type) {
  switch (type) {
    case multibody::DofType::kRigid:
      return "r (rigid)";
    case multibody::DofType::kBreakaway:
      return "b (breakaway)";
    case multibody::DofType::kCompliant:
      return "c (compliant)";
  }
  return "?";
}

const char* KindName(io::GraspItFileKind kind) {
  switch (kind) {
    case io::GraspItFileKind::kRobot:
      return "robot file";
    case io::GraspItFileKind::kBody:
      return "body file";
    case io::GraspItFileKind::kWorld:
      return "world file";
  }
  return "?";
}

void WriteRobot(const RobotReport& robot, int index, std::ostream& out) {
  out << "Robot " << index << ": " << robot.name;
  if (!robot.class_name.empty()) out << " (type " << robot.class_name << ")";
  if (robot.parent)
    out << ", mounted on chain " << robot.parent->chain << " of robot " << robot.parent->robot;
  out << "\n";

  out << "  " << Count(robot.dofs.size(), "DOF", "DOFs") << ":\n";
  for (const DofReport& dof : robot.dofs)
    out << "    dof " << dof.index << ": type " << DofTypeName(dof.type) << ", value "
        << Value(dof.value, dof.prismatic) << ", range "
        << Range(dof.min_value, dof.max_value, dof.prismatic) << "\n";

  out << "  " << Count(robot.chains.size(), "chain", "chains") << ":\n";
  for (std::size_t c = 0; c < robot.chains.size(); ++c) {
    const ChainReport& chain = robot.chains[c];
    out << "    chain " << c << ": " << Count(chain.joints.size(), "joint", "joints") << ", "
        << Count(chain.link_names.size(), "link", "links") << "\n";
    for (std::size_t j = 0; j < chain.joints.size(); ++j) {
      const JointReport& joint = chain.joints[j];
      const bool prismatic = joint.type == multibody::JointType::kPrismatic;
      out << "      joint " << j << ": " << (prismatic ? "prismatic" : "revolute") << ", value "
          << Value(joint.value, prismatic) << ", range "
          << Range(joint.min_value, joint.max_value, prismatic) << "\n";
    }
  }

  out << "  " << Count(robot.links.size(), "link", "links") << " (palm first):\n";
  for (const LinkReport& link : robot.links)
    out << "    " << link.name << ": " << link.material << ", " << Grams(link.mass) << ", "
        << Count(static_cast<std::size_t>(link.triangles), "triangle", "triangles") << "\n"
        << "      " << PoseText(link.pose) << ", centre of mass " << MillimetreVector(link.p_WBcm)
        << "\n";
}

void WriteBody(const BodyReport& body, int index, std::ostream& out) {
  out << "Body " << index << ": " << body.name << " ("
      << (body.role == multibody::BodyRole::kGraspable ? "graspable" : "obstacle") << ")\n"
      << "  material " << body.material << ", mass " << Grams(body.mass) << ", "
      << Count(static_cast<std::size_t>(body.triangles), "triangle", "triangles") << ", max radius "
      << Millimetres(body.max_radius) << "\n"
      << "  pose " << PoseText(body.pose) << "\n"
      << "  centre of mass " << MillimetreVector(body.p_WBcm) << "\n"
      << "  inertia about the centre of mass, body axes (kg m^2):";
  const math::Matrix3 inertia = WithoutRoundingNoise(body.I_Bcm_B);
  for (int row = 0; row < 3; ++row) {
    out << (row == 0 ? " [" : "; ");
    for (int col = 0; col < 3; ++col) out << (col == 0 ? "" : " ") << Number(inertia(row, col));
  }
  out << "]\n";
}

}  // namespace

void WriteText(const InfoReport& report, std::ostream& out) {
  out << report.file.string() << ": " << KindName(report.kind) << ", "
      << Count(report.robots.size(), "robot", "robots") << ", "
      << Count(report.bodies.size(), "body", "bodies") << "\n"
      << "Units: mm, degrees, grams; positions in the world frame at the file's DOF values"
      << " (--json gives SI units)\n";
  for (std::size_t r = 0; r < report.robots.size(); ++r)
    WriteRobot(report.robots[r], static_cast<int>(r), out);
  for (std::size_t b = 0; b < report.bodies.size(); ++b)
    WriteBody(report.bodies[b], static_cast<int>(b), out);
}

}  // namespace graspsim::cli
