// Shared by the render tests: a camera whose projection the tests compute themselves, and
// tolerant pixel colour checks (llvmpipe's shading differs by a few levels between versions).
#pragma once

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "graspsim/geometry/primitive_meshes.h"
#include "graspsim/render_offscreen/image.h"
#include "graspsim/render_offscreen/png_file.h"
#include "graspsim/scene/scene_snapshot.h"

namespace graspsim::render_test {

using render_offscreen::Image;

constexpr int kWidth = 320;
constexpr int kHeight = 240;

/// 1 m above the origin looking straight down −z, y up on screen, 45° vertical view.
inline scene::CameraItem TopCamera() {
  scene::CameraItem camera;
  camera.p_W = math::Vector3(0, 0, 1);
  camera.focal_distance = 1;
  return camera;
}

struct Pixel {
  int x, y;
};

/// Where a world point lands in a width × height image under `camera` (y = 0 the top row), as
/// Inventor's perspective camera maps it when width ≥ height (the height angle is vertical).
inline Pixel Project(const scene::CameraItem& camera, const math::Vector3& p_W, int width = kWidth,
                     int height = kHeight) {
  const math::Vector3 p_C = camera.R_WC.conjugate() * (p_W - camera.p_W);
  const double t = std::tan(0.5 * camera.height_angle);
  const double aspect = static_cast<double>(width) / height;
  const double x_ndc = (p_C.x() / -p_C.z()) / (t * aspect);
  const double y_ndc = (p_C.y() / -p_C.z()) / t;
  return Pixel{static_cast<int>(std::floor(0.5 * (x_ndc + 1) * width)),
               static_cast<int>(std::floor(0.5 * (1 - y_ndc) * height))};
}

inline std::array<std::uint8_t, 3> At(const Image& image, Pixel p) { return image.pixel(p.x, p.y); }

inline bool IsColour(const std::array<std::uint8_t, 3>& c, std::uint8_t r, std::uint8_t g,
                     std::uint8_t b, int tolerance = 2) {
  return std::abs(c[0] - r) <= tolerance && std::abs(c[1] - g) <= tolerance &&
         std::abs(c[2] - b) <= tolerance;
}

inline std::shared_ptr<const geometry::TriangleMesh> Shared(geometry::TriangleMesh mesh) {
  return std::make_shared<const geometry::TriangleMesh>(std::move(mesh));
}

/// Pixels of `image` inside [x0, x1) × [y0, y1) that are not exactly `background`.
inline int CountNot(const Image& image, std::array<std::uint8_t, 3> background, int x0, int y0,
                    int x1, int y1) {
  int count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) count += image.pixel(x, y) != background;
  }
  return count;
}

/// With GRASPSIM_RENDER_TEST_OUTPUT set to a folder, keeps the image there as `name`.png to look
/// at; otherwise does nothing.
inline void KeepForInspection(const Image& image, const std::string& name) {
  if (const char* folder = std::getenv("GRASPSIM_RENDER_TEST_OUTPUT")) {
    render_offscreen::WritePng(image, std::filesystem::path(folder) / ("render_" + name + ".png"));
  }
}

}  // namespace graspsim::render_test
