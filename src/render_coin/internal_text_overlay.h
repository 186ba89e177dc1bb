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

/// UTF-8 text as the Latin-1 bytes Coin's default font draws: Latin-1 characters kept, ε spelled
/// "epsilon", µ kept, any other character (or a malformed byte) '?'.
std::string ToLatin1(const std::string& utf8);

/// A colour readable on `background`: white on dark, black on light.
scene::Colour ContrastingColour(const scene::Colour& background);

}  // namespace graspsim::render_coin
