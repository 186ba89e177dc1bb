#include <algorithm>

#include "graspsim/render_offscreen/offscreen_renderer.h"

namespace graspsim::render_offscreen {

std::vector<PixelRect> InsetViewports(int width, int height, int count) {
  std::vector<PixelRect> insets;
  if (count <= 0 || width <= 0 || height <= 0) return insets;
  const int margin = std::max(4, std::min(width, height) / 60);
  const int side = std::min(width / 4, (height - margin * (count + 1)) / count);
  // Below this an inset shows nothing legible; leave the main view alone instead.
  constexpr int kSmallestInset = 24;
  if (side < kSmallestInset) return insets;
  for (int i = 0; i < count; ++i) {
    insets.push_back(PixelRect{width - margin - side, margin + i * (side + margin), side, side});
  }
  return insets;
}

}  // namespace graspsim::render_offscreen
