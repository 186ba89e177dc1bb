// An 8-bit RGB image in memory, as the offscreen renderer makes it and PNG files hold it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace graspsim::render_offscreen {

struct Image {
  int width = 0;
  int height = 0;
  /// Rows top to bottom, pixels left to right, 3 bytes (R, G, B) each: width·height·3 bytes.
  std::vector<std::uint8_t> rgb;

  /// Pixel (x, y) with y = 0 the top row. Precondition: inside the image.
  std::array<std::uint8_t, 3> pixel(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// A width × height image of one colour.
Image MakeImage(int width, int height, std::array<std::uint8_t, 3> fill = {0, 0, 0});

}  // namespace graspsim::render_offscreen
