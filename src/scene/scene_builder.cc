#include "graspsim/scene/scene_builder.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include "graspsim/common/error.h"

namespace graspsim::scene {
namespace {

using collision::BodyRef;

MeshKind KindOf(const motion::Scene& scene, const BodyRef& ref) {
  switch (ref.kind) {
    case BodyRef::Kind::kWorldBody:
      return scene.world().bodies.at(ref.index).role == multibody::BodyRole::kGraspable
                 ? MeshKind::kGraspable
                 : MeshKind::kObstacle;
    case BodyRef::Kind::kRobotPalm:
      return MeshKind::kRobotPalm;
    case BodyRef::Kind::kRobotLink:
      return MeshKind::kRobotLink;
    case BodyRef::Kind::kMount:
      return MeshKind::kMount;
  }
  return MeshKind::kObstacle;
}

bool IsGraspable(const motion::Scene& scene, int body) {
  return KindOf(scene, scene.collision().ref(body)) == MeshKind::kGraspable;
}

// Each touching point is in the state twice (a contact and its mate); the cone belongs on the
// object being grasped, and otherwise on one fixed side so that it is drawn once.
bool ConeGoesOnOwner(const motion::Scene& scene, const collision::Contact& contact) {
  const bool owner_graspable = IsGraspable(scene, contact.body);
  const bool other_graspable = IsGraspable(scene, contact.other);
  if (owner_graspable != other_graspable) return owner_graspable;
  return contact.body < contact.other;
}

std::string FormatNumber(double value, int significant_digits) {
  std::ostringstream out;
  out << std::setprecision(significant_digits) << value;
  return out.str();
}

// "tx = 0, ty = 0, tz = 0", prefixed by the space's name when the fixed coordinates are all
// torques or all forces.
std::string SliceTitle(const grasp::WrenchSlice& slice, int significant_digits) {
  std::string fixed;
  bool forces_fixed = true, torques_fixed = true;
  for (int i = 0; i < 6; ++i) {
    if (!slice[i]) {
      (i < 3 ? forces_fixed : torques_fixed) = false;
      continue;
    }
    if (!fixed.empty()) fixed += ", ";
    fixed += std::string(WrenchAxisName(i)) + " = " + FormatNumber(*slice[i], significant_digits);
  }
  bool at_zero = true;
  for (const auto& value : slice) at_zero = at_zero && (!value || *value == 0);
  // The two presets get short titles: the inset they head is narrow.
  if (torques_fixed && !forces_fixed)
    return at_zero ? "force space (torques 0)" : "force space (" + fixed + ")";
  if (forces_fixed && !torques_fixed)
    return at_zero ? "torque space (forces 0)" : "torque space (" + fixed + ")";
  return "wrench slice (" + fixed + ")";
}

HullItem MakeHull(const grasp::WrenchProjection& projection, int significant_digits) {
  HullItem hull;
  hull.title = SliceTitle(projection.slice, significant_digits);
  if (projection.empty()) {
    hull.title += ": empty";
    if (!projection.problem.empty()) hull.title += " (" + projection.problem + ")";
  }
  for (int i = 0; i < 3; ++i) hull.axes[i] = std::string(WrenchAxisName(projection.free_axes[i]));
  hull.vertices.assign(projection.vertices.begin(), projection.vertices.end());
  // The faces are convex polygons, so a fan from the first vertex covers each exactly and keeps
  // its winding.
  for (const auto& face : projection.faces) {
    for (size_t k = 1; k + 1 < face.vertices.size(); ++k)
      hull.triangles.push_back({face.vertices[0], face.vertices[k], face.vertices[k + 1]});
  }
  return hull;
}

void AddWrenchArrow(const std::string& name, const math::Vector3& part_W, bool torque,
                    const math::Vector3& tail_W, double length_per_unit,
                    const GraspDrawingOptions& options, SceneSnapshot* snapshot) {
  const double norm = part_W.norm();
  if (norm == 0) return;
  ArrowItem arrow;
  arrow.name = name;
  arrow.tail_W = tail_W;
  arrow.direction_W = part_W / norm;
  arrow.length = norm * length_per_unit;
  arrow.shaft_radius = options.shaft_radius;
  arrow.torque = torque;
  arrow.colour = options.wrench_colour;
  snapshot->arrows.push_back(arrow);
}

}  // namespace

std::string_view WrenchAxisName(int i) {
  static constexpr std::string_view kNames[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  if (i < 0 || i >= 6)
    throw std::out_of_range("WrenchAxisName: no wrench coordinate " + std::to_string(i));
  return kNames[i];
}

Colour MaterialColour(std::string_view material) {
  if (material == "metal") return {0.62f, 0.64f, 0.68f, 1.0f};
  if (material == "plastic") return {0.85f, 0.55f, 0.15f, 1.0f};
  if (material == "wood") return {0.62f, 0.42f, 0.22f, 1.0f};
  if (material == "rubber") return {0.15f, 0.15f, 0.15f, 1.0f};
  if (material == "glass") return {0.70f, 0.85f, 0.95f, 1.0f};
  if (material == "stone") return {0.55f, 0.55f, 0.45f, 1.0f};
  if (material == "frictionless") return {0.90f, 0.90f, 1.00f, 1.0f};
  return {0.5f, 0.5f, 0.5f, 1.0f};
}

SceneSnapshot BuildSceneSnapshot(const motion::Scene& scene, const motion::SceneState& state,
                                 const SnapshotOptions& options) {
  SceneSnapshot snapshot;
  const auto& collision = scene.collision();
  for (int b = 0; b < collision.body_count(); ++b) {
    const auto& model = scene.body_model(b);
    MeshItem item;
    item.name = collision.name(b);
    item.kind = KindOf(scene, collision.ref(b));
    item.mesh = model.mesh;
    item.X_WB = state.X_WBody.at(b);
    item.colour = MaterialColour(model.material);
    if (item.kind == MeshKind::kGraspable) item.colour.opacity = options.graspable_opacity;
    snapshot.meshes.push_back(std::move(item));
  }

  if (options.friction_cones) {
    for (const auto& contact : state.contacts) {
      if (!ConeGoesOnOwner(scene, contact)) continue;
      ConeItem cone;
      cone.apex_W = contact.p_W;
      cone.axis_W = -contact.nhat_W;  // nhat points into the owner
      cone.height = options.cone_height;
      cone.half_angle = std::atan(contact.mu_static);
      cone.colour = options.cone_colour;
      snapshot.cones.push_back(cone);
    }
  }

  if (const auto& camera = scene.world().camera) {
    CameraItem item;
    item.p_W = camera->p_WCamera;
    item.R_WC = camera->R_WCamera;
    item.focal_distance = camera->focal_distance;
    snapshot.camera = item;
  }
  return snapshot;
}

void AddGraspDrawing(const motion::Scene& scene, const motion::SceneState& state, int object,
                     const grasp::GraspQuality& quality,
                     const std::vector<grasp::WrenchProjection>& projections,
                     SceneSnapshot* snapshot, const GraspDrawingOptions& options) {
  const int body = scene.world_body(object);
  if (body < 0) throw std::out_of_range("AddGraspDrawing: no world body " + std::to_string(object));
  const auto& model = scene.body_model(body);

  if (quality.force_closure) {
    double length_per_unit = options.arrow_length_per_unit;
    if (length_per_unit <= 0) {
      length_per_unit = model.mass_properties.max_radius;
      if (!(length_per_unit > 0))
        throw InputError("AddGraspDrawing: body '" + model.name +
                         "' has no positive max radius to scale the wrench arrows by");
    }
    const math::RigidTransform& X_WB = state.X_WBody.at(body);
    const math::Vector3 p_WBcm = X_WB * model.mass_properties.p_BBcm_B;
    const math::Matrix3 R_WB = X_WB.rotation();
    AddWrenchArrow("worst-case force", R_WB * quality.worst_wrench.head<3>(), false, p_WBcm,
                   length_per_unit, options, snapshot);
    AddWrenchArrow("worst-case torque", R_WB * quality.worst_wrench.tail<3>(), true, p_WBcm,
                   length_per_unit, options, snapshot);
    snapshot->text.push_back("ε = " + FormatNumber(quality.epsilon, options.significant_digits));
  } else {
    snapshot->text.push_back("not force closure");
  }
  if (quality.volume)
    snapshot->text.push_back("v = " + FormatNumber(*quality.volume, options.significant_digits));

  for (const auto& projection : projections)
    snapshot->hulls.push_back(MakeHull(projection, options.significant_digits));
}

std::vector<ArrowItem> MakeContactForceArrows(const std::vector<PointForce>& forces,
                                              double metres_per_newton, const Colour& colour) {
  if (!(metres_per_newton > 0))
    throw InputError("MakeContactForceArrows: metres_per_newton must be positive, got " +
                     std::to_string(metres_per_newton));
  std::vector<ArrowItem> arrows;
  for (size_t i = 0; i < forces.size(); ++i) {
    const double magnitude = forces[i].f_W.norm();
    if (magnitude == 0) continue;
    ArrowItem arrow;
    arrow.name = "contact force " + std::to_string(i);
    arrow.tail_W = forces[i].p_W;
    arrow.direction_W = forces[i].f_W / magnitude;
    arrow.length = magnitude * metres_per_newton;
    arrow.colour = colour;
    arrows.push_back(arrow);
  }
  return arrows;
}

}  // namespace graspsim::scene
