#include <Inventor/actions/SoAction.h>
#include <Inventor/elements/SoModelMatrixElement.h>
#include <Inventor/elements/SoViewportRegionElement.h>
#include <Inventor/misc/SoState.h>
#include <Inventor/nodes/SoAnnotation.h>
#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoFont.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoText2.h>

#include "render_coin/internal_text_overlay.h"

namespace graspsim::render_coin {
namespace {

constexpr float kFontPixels = 16.0f;
constexpr float kMarginPixels = 5.0f;

// Moves the text origin to the first baseline, a margin and a font height below the top-left
// corner, in pixels of whatever viewport is being drawn (it is known only during traversal).
void MoveToTopLeft(void* node, SoAction* action) {
  SoState* state = action->getState();
  if (!state->isElementEnabled(SoViewportRegionElement::getClassStackIndex()) ||
      !state->isElementEnabled(SoModelMatrixElement::getClassStackIndex())) {
    return;
  }
  const SbVec2s size = SoViewportRegionElement::get(state).getViewportSizePixels();
  if (size[0] <= 0 || size[1] <= 0) return;
  const SbVec3f baseline(-1.0f + 2.0f * kMarginPixels / size[0],
                         1.0f - 2.0f * (kMarginPixels + kFontPixels) / size[1], 0.0f);
  SoModelMatrixElement::translateBy(state, static_cast<SoNode*>(node), baseline);
}

}  // namespace

std::string ToLatin1(const std::string& utf8) {
  // Coin's default bitmap font draws Latin-1 bytes, so UTF-8 is decoded: Latin-1 code points
  // pass, the Greek letters the overlays use are spelled out, anything else becomes '?'.
  std::string out;
  for (size_t i = 0; i < utf8.size();) {
    const unsigned char lead = static_cast<unsigned char>(utf8[i]);
    const int length = lead < 0x80           ? 1
                       : (lead >> 5) == 0x6  ? 2
                       : (lead >> 4) == 0xE  ? 3
                       : (lead >> 3) == 0x1E ? 4
                                             : 1;
    unsigned code = length == 1 ? lead : lead & (0x7F >> length);
    bool valid = length == 1 ? lead < 0x80 : i + length <= utf8.size();
    for (int k = 1; valid && k < length; ++k) {
      const unsigned char next = static_cast<unsigned char>(utf8[i + k]);
      valid = (next >> 6) == 0x2;
      code = (code << 6) | (next & 0x3F);
    }
    i += valid ? length : 1;
    if (!valid) {
      out += '?';
    } else if (code < 0x100) {
      out += static_cast<char>(code);
    } else if (code == 0x3B5) {
      out += "epsilon";
    } else if (code == 0x3BC) {
      out += static_cast<char>(0xB5);  // µ
    } else {
      out += '?';
    }
  }
  return out;
}

SoSeparator* MakeTextOverlay(const std::vector<std::string>& lines, const scene::Colour& colour) {
  auto* overlay = new SoSeparator;
  // An annotation draws after the scene with no depth test, so 3-D geometry never hides it.
  auto* annotation = new SoAnnotation;
  overlay->addChild(annotation);

  // LEAVE_ALONE maps the camera's [-1, 1]² square onto the whole viewport whatever its aspect:
  // SoText2 is a bitmap, so the stretch only moves where a line starts, never its shape.
  auto* camera = new SoOrthographicCamera;
  camera->viewportMapping = SoCamera::LEAVE_ALONE;
  camera->position.setValue(0.0f, 0.0f, 1.0f);
  camera->height = 2.0f;
  camera->nearDistance = 0.5f;
  camera->farDistance = 1.5f;
  annotation->addChild(camera);

  auto* light_model = new SoLightModel;
  light_model->model = SoLightModel::BASE_COLOR;
  annotation->addChild(light_model);
  auto* base_colour = new SoBaseColor;
  base_colour->rgb.setValue(colour.r, colour.g, colour.b);
  annotation->addChild(base_colour);
  auto* font = new SoFont;
  font->size = kFontPixels;
  annotation->addChild(font);

  auto* corner = new SoCallback;
  corner->setCallback(MoveToTopLeft, corner);
  annotation->addChild(corner);
  auto* text = new SoText2;
  text->string.setNum(static_cast<int>(lines.size()));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    text->string.set1Value(static_cast<int>(i), SbString(ToLatin1(lines[i]).c_str()));
  }
  annotation->addChild(text);
  return overlay;
}

scene::Colour ContrastingColour(const scene::Colour& background) {
  const float luminance = 0.2126f * background.r + 0.7152f * background.g + 0.0722f * background.b;
  return luminance < 0.5f ? scene::Colour{1.0f, 1.0f, 1.0f, 1.0f}
                          : scene::Colour{0.0f, 0.0f, 0.0f, 1.0f};
}

}  // namespace graspsim::render_coin
