#include <algorithm>

#include <Inventor/SbViewportRegion.h>

#include "graspsim/render_coin/coin_scene.h"
#include "render_coin/internal_camera.h"
#include "render_coin/internal_coin_shapes.h"
#include "render_coin/internal_text_overlay.h"

namespace graspsim::render_coin {

SoSeparator* BuildCoinScene(const scene::SceneSnapshot& snapshot, float viewport_aspect) {
  auto* root = new SoSeparator;
  root->ref();

  auto* content = new SoSeparator;
  content->ref();  // kept alive while the camera is fitted, before it joins the root
  for (const scene::MeshItem& item : snapshot.meshes) {
    if (item.mesh && !item.mesh->empty()) {
      content->addChild(MakeMeshNode(*item.mesh, item.X_WB, item.colour));
    }
  }
  // Items without a direction have no orientation to draw (and would put NaNs in the graph).
  for (const scene::ConeItem& cone : snapshot.cones) {
    if (cone.height > 0 && cone.axis_W.norm() > 1e-12) content->addChild(MakeConeNode(cone));
  }
  for (const scene::ArrowItem& arrow : snapshot.arrows) {
    if (arrow.length > 0 && arrow.direction_W.norm() > 1e-12) {
      content->addChild(MakeArrowNode(arrow));
    }
  }

  SoPerspectiveCamera* camera =
      snapshot.camera ? MakeCamera(*snapshot.camera) : new SoPerspectiveCamera;
  if (!snapshot.camera) {
    // Frames everything from Inventor's default view direction (down −z).
    camera->viewAll(content, RegionOfAspect(viewport_aspect));
  }
  AddView(root, camera, content, viewport_aspect, snapshot.text,
          ContrastingColour(snapshot.background));
  return root;
}

}  // namespace graspsim::render_coin
