// What there is to draw, as plain data (architecture §3.6, MuJoCo's mjvScene): body meshes with
// their colours, friction cones at the contacts, the worst-case disturbance wrench, wrench-space
// projections and a text overlay. The core makes it from a world and its state; the Coin scene
// graph (render_coin), the offscreen renderer and the GUI only read it. No GL, no Coin here.
// Units: metres and radians, world frame, like the rest of the core.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graspsim/geometry/triangle_mesh.h"
#include "graspsim/math/rigid_transform.h"

namespace graspsim::scene {

/// Linear RGB in [0, 1]; opacity 1 is opaque (Coin's transparency is 1 − opacity).
struct Colour {
  float r = 0.8f, g = 0.8f, b = 0.8f;
  float opacity = 1.0f;
};

enum class MeshKind { kObstacle, kGraspable, kRobotPalm, kRobotLink, kMount };

/// One body: its mesh (metres, body frame B, shared with the model) where the state puts it.
struct MeshItem {
  std::string name;  ///< the collision body's name ("mug", "Barrett_chain0_link1", ...)
  MeshKind kind = MeshKind::kObstacle;
  std::shared_ptr<const geometry::TriangleMesh> mesh;
  math::RigidTransform X_WB = math::RigidTransform::Identity();
  Colour colour;
};

/// A contact's friction cone (reference §5.3): apex at the contact point, axis along the contact
/// normal out of the body it sits on, `height` tall, opening half-angle atan(µ).
struct ConeItem {
  math::Vector3 apex_W = math::Vector3::Zero();
  math::Vector3 axis_W = math::Vector3::UnitZ();  ///< unit, from the apex toward the base
  double height = 0.02;                           ///< m (GraspIt!'s 20 mm)
  double half_angle = 0;                          ///< rad
  Colour colour{1.0f, 0.0f, 0.0f, 1.0f};
};

/// An arrow from `tail_W` along `direction_W`. A torque arrow is drawn with a double head (the
/// right-hand rule about its axis), a force arrow with a single one.
struct ArrowItem {
  std::string name;
  math::Vector3 tail_W = math::Vector3::Zero();
  math::Vector3 direction_W = math::Vector3::UnitZ();  ///< unit
  double length = 0.05;                                ///< m
  double shaft_radius = 0.002;                         ///< m
  bool torque = false;
  Colour colour;
};

/// A 3-D projection of a wrench space, drawn in its own inset view (as GraspIt!'s projection
/// windows): coordinates in the wrench space's units, not in the world.
struct HullItem {
  std::string title;                ///< e.g. "force space (torques 0)"
  std::array<std::string, 3> axes;  ///< labels of x, y, z: "fx", "fy", "fz", "tx", ...
  std::vector<math::Vector3> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside
  Colour colour{0.55f, 0.55f, 0.85f, 1.0f};
};

/// A perspective camera (Inventor's): position, orientation (looks along its −z, up +y), the
/// distance to the point it looks at, vertical view angle.
struct CameraItem {
  math::Vector3 p_W = math::Vector3::Zero();
  math::Quaternion R_WC = math::Quaternion::Identity();
  double focal_distance = 1;                     ///< m
  double height_angle = 0.78539816339744830962;  ///< rad (Coin's default 45°)
};

struct SceneSnapshot {
  std::vector<MeshItem> meshes;
  std::vector<ConeItem> cones;
  std::vector<ArrowItem> arrows;
  std::vector<HullItem> hulls;
  std::vector<std::string> text;     ///< overlay lines, top left ("ε = 0.0912", "v = 0.0134")
  std::optional<CameraItem> camera;  ///< none: the renderer frames everything (view all)
  Colour background{0.0f, 0.0f, 0.0f, 1.0f};
};

}  // namespace graspsim::scene
