// Coin nodes for the snapshot's items, each a self-contained SoSeparator (reference count 0, so
// adding it to a group takes ownership).
#pragma once

#include <Inventor/SbLinear.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoSeparator.h>

#include "graspsim/geometry/triangle_mesh.h"
#include "graspsim/math/rigid_transform.h"
#include "graspsim/scene/scene_snapshot.h"

namespace graspsim::render_coin {

inline SbVec3f ToSb(const math::Vector3& v) {
  return SbVec3f(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}
inline SbRotation ToSb(const math::Quaternion& q) {
  const math::Quaternion n = q.normalized();
  return SbRotation(static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()),
                    static_cast<float>(n.w()));
}

/// Diffuse colour with a little ambient and specular; transparency = 1 − opacity.
SoMaterial* MakeMaterial(const scene::Colour& colour);

/// The mesh (vertices in frame B) placed at X_WB. Normals come from Coin with a crease angle, and
/// lighting is two-sided because not every model mesh is closed and consistently oriented.
SoSeparator* MakeMeshNode(const geometry::TriangleMesh& mesh, const math::RigidTransform& X_WB,
                          const scene::Colour& colour);

/// A friction cone: apex at cone.apex_W, opening along cone.axis_W.
SoSeparator* MakeConeNode(const scene::ConeItem& cone);

/// A shaft and one head (force) or two stacked heads (torque), tip at tail + length·direction.
SoSeparator* MakeArrowNode(const scene::ArrowItem& arrow);

}  // namespace graspsim::render_coin
