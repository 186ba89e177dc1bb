// Cameras and the light that follows them.
#pragma once

#include <Inventor/SbViewportRegion.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <string>
#include <vector>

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

/// Adds to `root` what every view holds, in drawing order: `camera` (its clipping planes fitted
/// to `content`), its headlight, `content` (whose reference passes to root), and `text` as an
/// overlay in `text_colour` when there is any.
void AddView(SoSeparator* root, SoPerspectiveCamera* camera, SoSeparator* content,
             float viewport_aspect, const std::vector<std::string>& text,
             const scene::Colour& text_colour);

}  // namespace graspsim::render_coin
