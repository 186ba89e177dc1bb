// Coin's offscreen rendering on OSMesa contexts instead of its GLX path, which segfaults without
// a display (stack-notes §4b).
#pragma once

#include <string>

namespace graspsim::render_offscreen {

/// Once per process, before the first SoOffscreenRenderer::render: SoDB::init, Coin's offscreen
/// context hook, a filter for Coin's harmless "glxglue_isdirect" warning. Then checks that GL
/// calls reach OSMesa (the glXGetProcAddress shim and libOSMesa come first in the symbol lookup)
/// and throws std::runtime_error saying how to link if not, since otherwise meshes vanish
/// silently. Later calls only repeat the verdict.
void EnsureOsmesaForCoin();

/// Why the last context creation or Coin call failed, for error messages; empty when unknown.
std::string LastRenderDiagnostic();

}  // namespace graspsim::render_offscreen
