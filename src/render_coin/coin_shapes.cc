#include <algorithm>
#include <cmath>
#include <vector>

#include <Inventor/nodes/SoCone.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>
#include <Inventor/nodes/SoShapeHints.h>
#include <Inventor/nodes/SoTransform.h>
#include <Inventor/nodes/SoTranslation.h>

#include "render_coin/internal_coin_shapes.h"

namespace graspsim::render_coin {
namespace {

// SoCone and SoCylinder stand along their +y axis, centred on the origin.
constexpr float kUnitY[3] = {0.0f, 1.0f, 0.0f};

SoTransform* MakeYAxisTransform(const math::Vector3& origin_W, const math::Vector3& y_W) {
  auto* transform = new SoTransform;
  transform->translation.setValue(ToSb(origin_W));
  // SbRotation(from, to) handles the antiparallel case (any axis perpendicular to both).
  transform->rotation.setValue(SbRotation(SbVec3f(kUnitY), ToSb(y_W.normalized())));
  return transform;
}

// A child placed at height y along the parent's +y axis.
SoSeparator* AtHeight(float y, SoNode* child) {
  auto* separator = new SoSeparator;
  auto* translation = new SoTranslation;
  translation->translation.setValue(0.0f, y, 0.0f);
  separator->addChild(translation);
  separator->addChild(child);
  return separator;
}

}  // namespace

SoMaterial* MakeMaterial(const scene::Colour& colour) {
  auto* material = new SoMaterial;
  const SbColor diffuse(colour.r, colour.g, colour.b);
  material->diffuseColor.setValue(diffuse);
  material->ambientColor.setValue(diffuse * 0.2f);
  material->specularColor.setValue(0.2f, 0.2f, 0.2f);
  material->shininess.setValue(0.3f);
  material->transparency.setValue(std::clamp(1.0f - colour.opacity, 0.0f, 1.0f));
  return material;
}

SoSeparator* MakeMeshNode(const geometry::TriangleMesh& mesh, const math::RigidTransform& X_WB,
                          const scene::Colour& colour) {
  auto* separator = new SoSeparator;
  auto* transform = new SoTransform;
  transform->translation.setValue(ToSb(math::Vector3(X_WB.translation())));
  transform->rotation.setValue(ToSb(math::Quaternion(X_WB.rotation())));
  separator->addChild(transform);
  separator->addChild(MakeMaterial(colour));

  auto* hints = new SoShapeHints;
  hints->vertexOrdering = SoShapeHints::COUNTERCLOCKWISE;
  hints->shapeType = SoShapeHints::UNKNOWN_SHAPE_TYPE;
  // 30°: smooth over a tessellated curve, sharp at a box's edges.
  hints->creaseAngle = 0.52f;
  separator->addChild(hints);

  auto* coordinates = new SoCoordinate3;
  coordinates->point.setNum(static_cast<int>(mesh.vertices.size()));
  SbVec3f* points = coordinates->point.startEditing();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) points[i] = ToSb(mesh.vertices[i]);
  coordinates->point.finishEditing();
  separator->addChild(coordinates);

  auto* faces = new SoIndexedFaceSet;
  faces->coordIndex.setNum(static_cast<int>(4 * mesh.triangles.size()));
  int32_t* index = faces->coordIndex.startEditing();
  for (const auto& triangle : mesh.triangles) {
    *index++ = triangle[0];
    *index++ = triangle[1];
    *index++ = triangle[2];
    *index++ = SO_END_FACE_INDEX;
  }
  faces->coordIndex.finishEditing();
  separator->addChild(faces);
  return separator;
}

SoSeparator* MakeConeNode(const scene::ConeItem& cone) {
  auto* separator = new SoSeparator;
  // SoCone's apex is at +height/2 on its y axis: so its +y points from the base to the apex
  // (−axis), and its centre sits half a height from the apex along the axis.
  const math::Vector3 axis_W = cone.axis_W.normalized();
  separator->addChild(MakeYAxisTransform(cone.apex_W + 0.5 * cone.height * axis_W, -axis_W));
  separator->addChild(MakeMaterial(cone.colour));
  auto* shape = new SoCone;
  shape->height = static_cast<float>(cone.height);
  shape->bottomRadius = static_cast<float>(cone.height * std::tan(cone.half_angle));
  separator->addChild(shape);
  return separator;
}

SoSeparator* MakeArrowNode(const scene::ArrowItem& arrow) {
  auto* separator = new SoSeparator;
  separator->addChild(MakeYAxisTransform(arrow.tail_W, arrow.direction_W));
  separator->addChild(MakeMaterial(arrow.colour));

  const float length = static_cast<float>(arrow.length);
  const float radius = static_cast<float>(arrow.shaft_radius);
  // Heads in proportion to the shaft, but never more than a third of a short arrow.
  const float head_length = std::min(length / 3.0f, 8.0f * radius);
  const float head_radius = 2.5f * radius;
  // A torque's second head sits just behind the first, overlapping it a little (">>").
  const float second_head_offset = 0.6f * head_length;
  const float heads_length = arrow.torque ? head_length + second_head_offset : head_length;

  auto* shaft = new SoCylinder;
  shaft->radius = radius;
  shaft->height = std::max(length - heads_length, 0.0f);
  separator->addChild(AtHeight(0.5f * shaft->height.getValue(), shaft));

  std::vector<float> head_tips = {length};
  if (arrow.torque) head_tips.push_back(length - second_head_offset);
  for (float tip : head_tips) {
    auto* head = new SoCone;
    head->height = head_length;
    head->bottomRadius = head_radius;
    separator->addChild(AtHeight(tip - 0.5f * head_length, head));
  }
  return separator;
}

}  // namespace graspsim::render_coin
