#include <algorithm>
#include <cmath>

#include <Inventor/SbViewportRegion.h>
#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoFont.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoText2.h>
#include <Inventor/nodes/SoTranslation.h>

#include "graspsim/geometry/triangle_mesh.h"
#include "graspsim/render_coin/coin_scene.h"
#include "render_coin/internal_camera.h"
#include "render_coin/internal_coin_shapes.h"
#include "render_coin/internal_text_overlay.h"

namespace graspsim::render_coin {
namespace {

// One axis: a line from the origin to `end` in `colour`, labelled just past its end.
SoSeparator* MakeAxis(const SbVec3f& end, const SbColor& colour, const std::string& label) {
  auto* axis = new SoSeparator;
  auto* base_colour = new SoBaseColor;
  base_colour->rgb.setValue(colour);
  axis->addChild(base_colour);
  auto* coordinates = new SoCoordinate3;
  coordinates->point.set1Value(0, SbVec3f(0.0f, 0.0f, 0.0f));
  coordinates->point.set1Value(1, end);
  axis->addChild(coordinates);
  axis->addChild(new SoLineSet);
  auto* at_end = new SoTranslation;
  at_end->translation.setValue(end * 1.08f);
  axis->addChild(at_end);
  auto* text = new SoText2;
  text->string.setValue(label.c_str());
  axis->addChild(text);
  return axis;
}

SoSeparator* MakeAxes(const scene::HullItem& hull, float length) {
  auto* axes = new SoSeparator;
  auto* light_model = new SoLightModel;
  light_model->model = SoLightModel::BASE_COLOR;
  axes->addChild(light_model);
  auto* style = new SoDrawStyle;
  style->lineWidth = 2.0f;
  axes->addChild(style);
  auto* font = new SoFont;
  font->size = 14.0f;
  axes->addChild(font);
  axes->addChild(MakeAxis(SbVec3f(length, 0, 0), SbColor(1.0f, 0.3f, 0.3f), hull.axes[0]));
  axes->addChild(MakeAxis(SbVec3f(0, length, 0), SbColor(0.3f, 1.0f, 0.3f), hull.axes[1]));
  axes->addChild(MakeAxis(SbVec3f(0, 0, length), SbColor(0.4f, 0.6f, 1.0f), hull.axes[2]));
  return axes;
}

}  // namespace

SoSeparator* BuildHullScene(const scene::HullItem& hull, float viewport_aspect) {
  auto* root = new SoSeparator;
  root->ref();

  // The axes reach past the hull on every side, so they stay visible and show its scale.
  float extent = 0.0f;
  for (const math::Vector3& v : hull.vertices) {
    extent = std::max(extent, static_cast<float>(v.cwiseAbs().maxCoeff()));
  }
  if (!(extent > 0.0f)) extent = 1.0f;

  auto* content = new SoSeparator;
  content->ref();
  if (!hull.triangles.empty()) {
    geometry::TriangleMesh mesh;
    mesh.vertices = hull.vertices;
    mesh.triangles = hull.triangles;
    content->addChild(MakeMeshNode(mesh, math::RigidTransform::Identity(), hull.colour));
  }
  content->addChild(MakeAxes(hull, 1.25f * extent));

  // Oblique, z up, as GraspIt!'s projection windows start.
  auto* camera = new SoPerspectiveCamera;
  camera->position.setValue(SbVec3f(1.0f, 0.8f, 0.7f) * (4.0f * extent));
  camera->pointAt(SbVec3f(0.0f, 0.0f, 0.0f), SbVec3f(0.0f, 0.0f, 1.0f));
  camera->viewAll(content, RegionOfAspect(viewport_aspect));
  std::vector<std::string> title;
  if (!hull.title.empty()) title.push_back(hull.title);
  AddView(root, camera, content, viewport_aspect, title, scene::Colour{1.0f, 1.0f, 1.0f, 1.0f});
  return root;
}

}  // namespace graspsim::render_coin
