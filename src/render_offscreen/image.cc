#include "graspsim/render_offscreen/image.h"

namespace graspsim::render_offscreen {

Image MakeImage(int width, int height, std::array<std::uint8_t, 3> fill) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    image.rgb[i] = fill[0];
    image.rgb[i + 1] = fill[1];
    image.rgb[i + 2] = fill[2];
  }
  return image;
}

}  // namespace graspsim::render_offscreen
