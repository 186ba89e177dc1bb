// Screen-fixed text, drawn after and over the 3-D scene.
#pragma once

#include <string>
#include <vector>

#include <Inventor/nodes/SoSeparator.h>

#include "graspsim/scene/scene_snapshot.h"

namespace graspsim::render_coin {

/// `lines` top to bottom from the top-left corner, in `colour`, on an orthographic camera of its
/// own so the 3-D camera does not move it.
SoSeparator* MakeTextOverlay(const std::vector<std::string>& lines, const scene::Colour& colour);

/// A colour readable on `background`: white on dark, black on light.
scene::Colour ContrastingColour(const scene::Colour& background);

}  // namespace graspsim::render_coin
