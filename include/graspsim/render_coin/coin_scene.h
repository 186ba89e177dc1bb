// A scene snapshot as a Coin (Open Inventor) scene graph: what the GUI's viewer shows and the
// offscreen renderer draws. Independent of how GL is provided (GLX window, OSMesa, EGL).
#pragma once

#include "graspsim/scene/scene_snapshot.h"

class SoSeparator;

namespace graspsim::render_coin {

/// The 3-D scene of `snapshot` (meshes, friction cones, arrows; hulls are not in it, see
/// BuildHullScene) under its camera, or a camera framing everything for a viewport of
/// `viewport_aspect` (width / height) when the snapshot has none, lit by a headlight, with the
/// text overlay drawn on top at the top left. The background colour is not a node: the viewer or
/// renderer clears to `snapshot.background`.
/// Returns a root with reference count 1: the caller unref()s it. Call after SoDB::init().
SoSeparator* BuildCoinScene(const scene::SceneSnapshot& snapshot, float viewport_aspect = 1.0f);

/// One wrench-space projection on its own (GraspIt!'s projection window): the hull, its x/y/z axes
/// through the origin with their labels, the title at the top left, a camera looking at it
/// obliquely and a headlight. Referenced once, as BuildCoinScene.
SoSeparator* BuildHullScene(const scene::HullItem& hull, float viewport_aspect = 1.0f);

}  // namespace graspsim::render_coin
