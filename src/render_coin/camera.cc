#include <algorithm>

#include <Inventor/SbBox.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/nodes/SoDirectionalLight.h>
#include <Inventor/nodes/SoRotation.h>
#include <Inventor/nodes/SoTransformSeparator.h>

#include "render_coin/internal_camera.h"
#include "render_coin/internal_coin_shapes.h"
#include "render_coin/internal_text_overlay.h"

namespace graspsim::render_coin {

SbViewportRegion RegionOfAspect(float viewport_aspect) {
  const float width = std::clamp(1000.0f * viewport_aspect, 1.0f, 30000.0f);
  return SbViewportRegion(static_cast<short>(width), 1000);
}

SoPerspectiveCamera* MakeCamera(const scene::CameraItem& item) {
  auto* camera = new SoPerspectiveCamera;
  camera->position.setValue(ToSb(item.p_W));
  camera->orientation.setValue(ToSb(item.R_WC));
  camera->focalDistance = static_cast<float>(item.focal_distance);
  camera->heightAngle = static_cast<float>(item.height_angle);
  return camera;
}

void FitClippingPlanes(SoCamera* camera, SoNode* content, float viewport_aspect) {
  SoGetBoundingBoxAction bounds(RegionOfAspect(viewport_aspect));
  bounds.apply(content);
  const SbBox3f box = bounds.getBoundingBox();
  if (box.isEmpty()) return;

  SbVec3f view_direction;
  camera->orientation.getValue().multVec(SbVec3f(0.0f, 0.0f, -1.0f), view_direction);
  const SbVec3f eye = camera->position.getValue();
  float nearest = 1e30f, farthest = -1e30f;
  const SbVec3f lo = box.getMin(), hi = box.getMax();
  for (int corner = 0; corner < 8; ++corner) {
    const SbVec3f p((corner & 1) ? hi[0] : lo[0], (corner & 2) ? hi[1] : lo[1],
                    (corner & 4) ? hi[2] : lo[2]);
    const float depth = (p - eye).dot(view_direction);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
  // A margin for the box's corners; near stays positive and within a depth buffer's resolution
  // of far even when the eye is inside the box.
  farthest = std::max(farthest * 1.05f, 1e-3f);
  nearest = std::max(nearest * 0.95f, farthest * 1e-4f);
  camera->nearDistance = nearest;
  camera->farDistance = farthest;
}

SoNode* MakeHeadlight(SoCamera* camera) {
  // A transform separator lets the light out (it lights what follows) but not its rotation.
  auto* headlight = new SoTransformSeparator;
  auto* rotation = new SoRotation;
  rotation->rotation.connectFrom(&camera->orientation);
  headlight->addChild(rotation);
  auto* light = new SoDirectionalLight;
  light->direction.setValue(0.0f, 0.0f, -1.0f);
  headlight->addChild(light);
  return headlight;
}

void AddView(SoSeparator* root, SoPerspectiveCamera* camera, SoSeparator* content,
             float viewport_aspect, const std::vector<std::string>& text,
             const scene::Colour& text_colour) {
  FitClippingPlanes(camera, content, viewport_aspect);
  root->addChild(camera);
  root->addChild(MakeHeadlight(camera));
  root->addChild(content);
  content->unref();
  if (!text.empty()) root->addChild(MakeTextOverlay(text, text_colour));
}

}  // namespace graspsim::render_coin
