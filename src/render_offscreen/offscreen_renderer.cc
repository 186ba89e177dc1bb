#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include <Inventor/SbColor.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoOffscreenRenderer.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/nodes/SoSeparator.h>

#include "graspsim/common/error.h"
#include "graspsim/render_coin/coin_scene.h"
#include "graspsim/render_offscreen/offscreen_renderer.h"
#include "render_offscreen/internal_osmesa_context.h"

namespace graspsim::render_offscreen {
namespace {

constexpr int kMaxSide = 16384;
// Insets sit on a slightly lighter panel so they read as separate views on any background.
const scene::Colour kInsetBackground{0.12f, 0.12f, 0.16f, 1.0f};
constexpr std::uint8_t kInsetFrame = 160;

// Releases a ref()'d root however the render ends.
struct RootRef {
  SoSeparator* root;
  ~RootRef() { root->unref(); }
};

std::unique_ptr<SoOffscreenRenderer> MakeCoinRenderer(int width, int height) {
  auto renderer = std::make_unique<SoOffscreenRenderer>(
      SbViewportRegion(static_cast<short>(width), static_cast<short>(height)));
  renderer->setComponents(SoOffscreenRenderer::RGB);
  // Sorted, blended transparency: a translucent hand over the object, as in GraspIt!.
  renderer->getGLRenderAction()->setTransparencyType(SoGLRenderAction::SORTED_OBJECT_BLEND);
  return renderer;
}

// Renders `root` and copies Coin's bottom-up buffer into `image` (top-down) at `rect`.
void RenderInto(SoOffscreenRenderer& renderer, SoSeparator* root, const scene::Colour& background,
                const PixelRect& rect, Image* image) {
  RootRef release{root};
  renderer.setBackgroundColor(SbColor(background.r, background.g, background.b));
  if (!renderer.render(root)) {
    const std::string why = LastRenderDiagnostic();
    throw std::runtime_error("offscreen rendering of a " + std::to_string(rect.width) + "x" +
                             std::to_string(rect.height) + " image failed" +
                             (why.empty() ? std::string() : ": " + why));
  }
  const unsigned char* buffer = renderer.getBuffer();
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(rect.width);
  for (int row = 0; row < rect.height; ++row) {
    const unsigned char* source = buffer + row_bytes * (rect.height - 1 - row);
    std::uint8_t* target =
        image->rgb.data() + 3 * (static_cast<std::size_t>(rect.y + row) * image->width + rect.x);
    std::memcpy(target, source, row_bytes);
  }
}

void DrawFrame(const PixelRect& rect, Image* image) {
  auto set = [&](int x, int y) {
    std::uint8_t* p = image->rgb.data() + 3 * (static_cast<std::size_t>(y) * image->width + x);
    p[0] = p[1] = p[2] = kInsetFrame;
  };
  for (int x = rect.x; x < rect.x + rect.width; ++x) {
    set(x, rect.y);
    set(x, rect.y + rect.height - 1);
  }
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    set(rect.x, y);
    set(rect.x + rect.width - 1, y);
  }
}

}  // namespace

struct OffscreenRenderer::Impl {
  int width = 0, height = 0;
  std::unique_ptr<SoOffscreenRenderer> main;
  int inset_side = 0;
  std::unique_ptr<SoOffscreenRenderer> inset;
};

OffscreenRenderer::OffscreenRenderer(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) {
    throw InputError(InputLocation{"", 0, "image size"},
                     "width and height must be 1 to " + std::to_string(kMaxSide) + " pixels, not " +
                         std::to_string(width) + "x" + std::to_string(height));
  }
  EnsureOsmesaForCoin();
  impl_->width = width;
  impl_->height = height;
  impl_->main = MakeCoinRenderer(width, height);
}

OffscreenRenderer::~OffscreenRenderer() = default;

int OffscreenRenderer::width() const { return impl_->width; }
int OffscreenRenderer::height() const { return impl_->height; }

Image OffscreenRenderer::Render(const scene::SceneSnapshot& snapshot) {
  Image image = MakeImage(impl_->width, impl_->height);
  const float aspect = static_cast<float>(impl_->width) / static_cast<float>(impl_->height);
  RenderInto(*impl_->main, render_coin::BuildCoinScene(snapshot, aspect), snapshot.background,
             PixelRect{0, 0, impl_->width, impl_->height}, &image);

  const std::vector<PixelRect> insets =
      InsetViewports(impl_->width, impl_->height, static_cast<int>(snapshot.hulls.size()));
  for (std::size_t i = 0; i < insets.size(); ++i) {
    const PixelRect& rect = insets[i];
    if (!impl_->inset || impl_->inset_side != rect.width) {
      impl_->inset = MakeCoinRenderer(rect.width, rect.height);
      impl_->inset_side = rect.width;
    }
    RenderInto(*impl_->inset, render_coin::BuildHullScene(snapshot.hulls[i], 1.0f),
               kInsetBackground, rect, &image);
    DrawFrame(rect, &image);
  }
  return image;
}

Image RenderToImage(const scene::SceneSnapshot& snapshot, int width, int height) {
  OffscreenRenderer renderer(width, height);
  return renderer.Render(snapshot);
}

}  // namespace graspsim::render_offscreen
