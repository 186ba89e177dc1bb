#include <cmath>
#include <map>
#include <system_error>

#include "graspsim/io/graspit_units.h"
#include "io/internal_graspit_text.h"
#include "io/internal_loader.h"

namespace graspsim::io {
namespace internal {

namespace fs = std::filesystem;
using multibody::World;

namespace {

std::string Str(size_t i) { return std::to_string(i); }

int ReadIndex(const XmlFile& file, const pugi::xml_node& parent, const char* tag) {
  const auto node = RequireChild(file, parent, tag);
  const auto value = ParseInteger(TrimmedText(node));
  if (!value || *value < 0) file.Fail(node, "expected a non-negative integer index");
  return static_cast<int>(*value);
}

math::RigidTransform ReadOptionalTransform(const XmlFile& file, const pugi::xml_node& parent) {
  const auto transform = FindChild(parent, "transform");
  return transform ? ReadTransformElement(file, transform) : math::RigidTransform::Identity();
}

class WorldReader {
 public:
  WorldReader(const XmlFile& file, const fs::path& path, const LoadContext& context)
      : file_(file),
        path_(path),
        context_(context),
        roots_(ModelsRootCandidates(path, context.options)) {}

  World Read() {
    const pugi::xml_node root = file_.root();
    if (std::string(root.name()) != "world")
      file_.Fail(root, "not a world file: the root element must be <world>");
    for (const auto& child : root.children()) {
      if (child.type() != pugi::node_element) continue;
      const std::string tag = child.name();
      if (tag == "obstacle")
        ReadBody(child, multibody::BodyRole::kObstacle);
      else if (tag == "graspableBody")
        ReadBody(child, multibody::BodyRole::kGraspable);
      else if (tag == "robot")
        ReadRobot(child);
      else if (tag == "connection")
        ReadConnection(child);
      else if (tag == "camera")
        ReadCamera(child);
      else
        file_.Fail(child,
                   "unknown world element (expected obstacle, graspableBody, robot, "
                   "connection or camera)");
    }
    PlaceMountedRobots();
    return std::move(world_);
  }

 private:
  fs::path Resolve(const pugi::xml_node& node) const {
    return ResolveInModelsRoots(roots_, TrimmedText(node), file_.Where(node));
  }

  void ReadBody(const pugi::xml_node& element, multibody::BodyRole role) {
    multibody::WorldBody body;
    body.role = role;
    if (const auto filename = FindChild(element, "filename")) {
      body.filename = TrimmedText(filename);
      const fs::path resolved = Resolve(filename);
      try {
        body.model = std::make_shared<const multibody::BodyModel>(
            LoadNamedBody(resolved, ModelNameFromPath(resolved), context_));
      } catch (const InputError& e) {
        file_.Fail(filename, e.what());
      }
    } else if (const auto inline_body = FindChild(element, "body")) {
      if (roots_.empty()) file_.Fail(inline_body, "an inline body needs a models root");
      // Inline bodies name their geometry relative to the models root (reference §3).
      body.model = std::make_shared<const multibody::BodyModel>(ReadBodyElement(
          file_, inline_body, roots_.front(), "body" + Str(world_.model.bodies.size()), context_));
    } else {
      file_.Fail(element, "needs a <filename> or an inline <body>");
    }
    world_.model.bodies.push_back(std::move(body));
    world_.state.X_WBody.push_back(ReadOptionalTransform(file_, element));
  }

  void ReadRobot(const pugi::xml_node& element) {
    const auto filename = RequireChild(file_, element, "filename");
    const fs::path resolved = Resolve(filename);
    auto& model = robot_cache_[resolved.string()];
    if (!model) {
      try {
        model = std::make_shared<const multibody::RobotModel>(
            LoadRobotFile(resolved, context_.options));
      } catch (const InputError& e) {
        file_.Fail(filename, e.what());
      }
    }
    multibody::RobotState state = multibody::MakeDefaultState(*model);
    if (const auto values = FindChild(element, "dofValues")) ReadDofValues(values, *model, &state);
    world_.model.robots.push_back({model, TrimmedText(filename)});
    world_.state.robots.push_back(std::move(state));
    world_.state.X_WRobot.push_back(ReadOptionalTransform(file_, element));
  }

  // Per DOF: its value; a breakaway DOF then has, per coupled joint, 0 or "1 break-value".
  void ReadDofValues(const pugi::xml_node& node, const multibody::RobotModel& model,
                     multibody::RobotState* state) {
    const auto numbers = ParseNumbers(file_, node);
    size_t next = 0;
    auto take = [&](const std::string& what) {
      if (next >= numbers.size())
        file_.Fail(node, "too few values: " + what + " is missing (robot " + model.name + " has " +
                             Str(model.dofs.size()) + " DOFs)");
      return numbers[next++];
    };
    for (size_t d = 0; d < model.dofs.size(); ++d) {
      const auto& dof = model.dofs[d];
      // Radians for revolute DOFs; millimetres for prismatic ones (GraspIt!'s runtime units).
      const double to_si = dof.prismatic ? 1e-3 : 1.0;
      double value = take("DOF " + Str(d)) * to_si;
      if (value < dof.min_value - 1e-9 || value > dof.max_value + 1e-9) {
        context_.Warn(file_.Where(node), "DOF " + Str(d) + " value " + std::to_string(value) +
                                             " is outside its range; clamped");
        value = std::clamp(value, dof.min_value, dof.max_value);
      }
      state->dof_values[d] = value;
      if (dof.type != multibody::DofType::kBreakaway) continue;
      for (size_t k = 0; k < dof.joints.size(); ++k) {
        const double flag = take("breakaway flag of DOF " + Str(d) + " joint " + Str(k));
        if (flag == 1)
          state->breakaway[d][k] = take("break value of DOF " + Str(d)) * to_si;
        else if (flag != 0)
          file_.Fail(node, "breakaway flag of DOF " + Str(d) + " must be 0 or 1, not " +
                               std::to_string(flag));
      }
    }
    if (next != numbers.size())
      file_.Fail(node, Str(numbers.size() - next) + " value(s) more than robot " + model.name +
                           " has DOFs for");
  }

  void ReadConnection(const pugi::xml_node& element) {
    multibody::RobotConnection connection;
    connection.parent_robot = ReadIndex(file_, element, "parentRobot");
    connection.parent_chain = ReadIndex(file_, element, "parentChain");
    connection.child_robot = ReadIndex(file_, element, "childRobot");
    const size_t robot_count = world_.model.robots.size();
    if (static_cast<size_t>(connection.parent_robot) >= robot_count ||
        static_cast<size_t>(connection.child_robot) >= robot_count ||
        connection.parent_robot == connection.child_robot)
      file_.Fail(element, "robots " + Str(connection.parent_robot) + " and " +
                              Str(connection.child_robot) + " cannot be connected (" +
                              Str(robot_count) + " robots loaded so far)");
    const auto& parent = *world_.model.robots[connection.parent_robot].model;
    if (static_cast<size_t>(connection.parent_chain) >= parent.chains.size())
      file_.Fail(element, "robot " + Str(connection.parent_robot) + " (" + parent.name +
                              ") has no chain " + Str(connection.parent_chain));
    if (world_.model.FindParentConnection(connection.child_robot))
      file_.Fail(element, "robot " + Str(connection.child_robot) + " is already connected");
    for (int p = connection.parent_robot; p >= 0;) {
      if (p == connection.child_robot) file_.Fail(element, "this connection makes a cycle");
      const auto* up = world_.model.FindParentConnection(p);
      p = up ? up->parent_robot : -1;
    }
    connection.X_EndChild = ReadOptionalTransform(file_, element);
    if (const auto mount = FindChild(element, "mountFilename")) {
      connection.mount_filename = TrimmedText(mount);
      const fs::path resolved = Resolve(mount);
      const auto& child = *world_.model.robots[connection.child_robot].model;
      try {
        connection.mount = std::make_shared<const multibody::BodyModel>(
            LoadNamedBody(resolved, child.name + "_mount", context_));
      } catch (const InputError& e) {
        file_.Fail(mount, e.what());
      }
    }
    world_.model.connections.push_back(std::move(connection));
  }

  void ReadCamera(const pugi::xml_node& element) {
    multibody::Camera camera;
    const auto p = ReadNumbers(file_, RequireChild(file_, element, "position"), 3);
    const auto orientation = RequireChild(file_, element, "orientation");
    const auto q = ReadNumbers(file_, orientation, 4);  // x y z w (Coin's SbRotation order)
    camera.p_WCamera = math::Vector3(p[0], p[1], p[2]) * 1e-3;
    camera.R_WCamera = math::Quaternion(q[3], q[0], q[1], q[2]);
    if (!(camera.R_WCamera.norm() > 1e-12)) file_.Fail(orientation, "quaternion is zero");
    camera.R_WCamera.normalize();
    camera.focal_distance = MillimetresToMetres(ReadChildNumber(file_, element, "focalDistance"));
    world_.model.camera = camera;
  }

  void PlaceMountedRobots() {
    multibody::StorePalmPoses(multibody::CalcWorldPoses(world_.model, world_.state), &world_.state);
  }

  const XmlFile& file_;
  const fs::path path_;
  const LoadContext& context_;
  const std::vector<fs::path> roots_;
  std::map<std::string, std::shared_ptr<const multibody::RobotModel>> robot_cache_;
  World world_;
};

}  // namespace

World ReadWorldXml(const XmlFile& file, const fs::path& path, const LoadContext& context) {
  return WorldReader(file, path, context).Read();
}

}  // namespace internal

multibody::World LoadWorldFile(const std::filesystem::path& path, const LoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(InputLocation{path.string(), 0, ""}, "file not found");
  const internal::LoadContext context(options);
  const std::string extension = internal::LowerExtension(path);
  if (extension == ".wld") return internal::LoadLegacyWorldFile(path, context);
  const internal::XmlFile file(path);
  return internal::WorldReader(file, path, context).Read();
}

}  // namespace graspsim::io
