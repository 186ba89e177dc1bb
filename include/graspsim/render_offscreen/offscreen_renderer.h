// Scene snapshots rendered to images without a display (Coin through OSMesa, Mesa's llvmpipe).
// For headless binaries only: linking this puts a glXGetProcAddress interposer into the process
// that hands out OSMesa's GL functions, which would break GLX windows (SoQt) in the same process.
// Coin is not thread-safe: render from one thread.
#pragma once

#include <memory>
#include <vector>

#include "graspsim/render_offscreen/image.h"
#include "graspsim/scene/scene_snapshot.h"

namespace graspsim::render_offscreen {

/// Keeps its GL context and Coin renderers between frames, so only the first frame pays for the
/// context and the shader compilation.
class OffscreenRenderer {
 public:
  /// Throws InputError unless 1 ≤ width, height ≤ 16384.
  OffscreenRenderer(int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int width() const;
  int height() const;

  /// The snapshot's 3-D scene over its background with its text overlay at the top left, and each
  /// hull in an inset view stacked down the right side (InsetViewports). Throws std::runtime_error
  /// if no GL context can be made or Coin fails to render.
  Image Render(const scene::SceneSnapshot& snapshot);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One frame with a renderer of its own (for one-off pictures; reuse an OffscreenRenderer for
/// many).
Image RenderToImage(const scene::SceneSnapshot& snapshot, int width, int height);

/// A rectangle of an image in pixels, y = 0 the top row.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

/// Where the hull insets of a width × height image go: `count` squares stacked from the top of
/// the right edge with a margin, as large as fits in a quarter of the width. Empty when none fits.
std::vector<PixelRect> InsetViewports(int width, int height, int count);

}  // namespace graspsim::render_offscreen
