// Cameras and the light that follows them.
#pragma once

#include <Inventor/SbViewportRegion.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include "graspsim/scene/scene_snapshot.h"

namespace graspsim::render_coin {

/// A viewport of the given width / height: view-all and bounding boxes only use its shape.
SbViewportRegion RegionOfAspect(float viewport_aspect);

/// The snapshot's camera as Inventor's (it shares the convention: looks along −z, up +y).
SoPerspectiveCamera* MakeCamera(const scene::CameraItem& item);

/// Sets near and far to enclose `content`'s bounding box as `camera` sees it: the offscreen
/// renderer has no viewer to adjust them each frame, and Coin's defaults (1 m, 10 m) would clip a
/// hand seen from 0.5 m.
void FitClippingPlanes(SoCamera* camera, SoNode* content, float viewport_aspect);

/// A directional light along the camera's view direction, its rotation connected to the camera's
/// orientation so it stays a headlight when a viewer moves the camera. Add after the camera.
SoNode* MakeHeadlight(SoCamera* camera);

}  // namespace graspsim::render_coin
