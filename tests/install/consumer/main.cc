// Uses a little of every layer through the installed headers and libraries: if this builds,
// links and prints "ok", the package config found everything GraspSim's libraries need.
#include <cmath>
#include <iostream>

#include <graspsim/common/error.h>
#include <graspsim/io/graspit_files.h>
#include <graspsim/io/mesh_reader.h>
#include <graspsim/io_inventor/inventor_reader.h>
#include <graspsim/math/rigid_transform.h>
#include <graspsim/multibody/material.h>
#ifdef GRASPSIM_CONSUMER_RENDERS
#include <memory>

#include <graspsim/geometry/primitive_meshes.h>
#include <graspsim/render_offscreen/offscreen_renderer.h>
#endif

namespace {

// Whether a box rendered headless covers the image centre (true when the renderer is not built).
bool RendersHeadless() {
#ifdef GRASPSIM_CONSUMER_RENDERS
  graspsim::scene::SceneSnapshot snapshot;
  snapshot.meshes.push_back({"box",
                             graspsim::scene::MeshKind::kGraspable,
                             std::make_shared<const graspsim::geometry::TriangleMesh>(
                                 graspsim::geometry::MakeBoxMesh({0.1, 0.1, 0.1})),
                             graspsim::math::RigidTransform::Identity(),
                             {}});
  const auto image = graspsim::render_offscreen::RenderToImage(snapshot, 64, 48);
  return image.pixel(32, 24)[0] > 0;
#else
  return true;
#endif
}

}  // namespace

int main() {
  const graspsim::math::RigidTransform X_WB =
      graspsim::math::MakeTranslation(graspsim::math::Vector3(0.1, 0, 0));
  const auto materials = graspsim::multibody::MaterialTable::GraspItDefaults();
  const double mu =
      materials.static_friction(materials.FindOrThrow("rubber"), materials.FindOrThrow("wood"));

  graspsim::io::MeshReaderRegistry readers;
  graspsim::io_inventor::RegisterInventorReaders(readers);

  // Links the loaders (and with them the XML parser and assimp) without needing a file.
  bool threw_input_error = false;
  try {
    graspsim::io::LoadBodyFile("/nonexistent/graspsim-consumer/no_body.xml");
  } catch (const graspsim::InputError&) {
    threw_input_error = true;
  }

  const bool renders = RendersHeadless();
  const bool ok = std::abs(X_WB.translation().x() - 0.1) < 1e-15 && mu > 0 &&
                  readers.Find(".iv") != nullptr && threw_input_error && renders;
  std::cout << (ok ? "ok" : "FAILED") << ": rubber-wood static friction " << mu
            << ", inventor reader " << (readers.Find(".iv") ? "registered" : "missing")
            << ", missing body file " << (threw_input_error ? "rejected" : "not rejected")
            << ", headless render " << (renders ? "drew" : "did not draw") << "\n";
  return ok ? 0 : 1;
}
