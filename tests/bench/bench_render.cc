// Offscreen frames of the default world (docs/performance.md: under 100 ms at 800×600 on the
// 2-core reference machine, after the first frame has made the context and compiled shaders).
// GRASPSIM_BENCH_RENDER_PNG=<path> (and ..._ANALYSIS_PNG) keep the last frame to look at.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "graspsim/geometry/primitive_meshes.h"
#include "graspsim/io/graspit_files.h"
#include "graspsim/io_inventor/inventor_reader.h"
#include "graspsim/motion/scene.h"
#include "graspsim/render_offscreen/offscreen_renderer.h"
#include "graspsim/render_offscreen/png_file.h"

namespace {

using namespace graspsim;

scene::MeshKind KindOf(collision::BodyRef::Kind kind) {
  switch (kind) {
    case collision::BodyRef::Kind::kRobotPalm:
      return scene::MeshKind::kRobotPalm;
    case collision::BodyRef::Kind::kRobotLink:
      return scene::MeshKind::kRobotLink;
    case collision::BodyRef::Kind::kMount:
      return scene::MeshKind::kMount;
    case collision::BodyRef::Kind::kWorldBody:
      break;
  }
  return scene::MeshKind::kGraspable;
}

// Every collision body where the initial state puts it, the world's camera, a text overlay: what
// the scene layer will make, built by hand so this benchmark needs only the core.
scene::SceneSnapshot BarrettMugSnapshot() {
  io_inventor::RegisterInventorReaders(io::MeshReaderRegistry::Global());
  const motion::Scene world(
      io::LoadWorldFile(std::filesystem::path(GRASPSIM_SOURCE_DIR) / "worlds/barrett_mug.xml"));
  const motion::SceneState state = motion::MakeSceneState(world, world.initial_state());
  scene::SceneSnapshot snapshot;
  for (int b = 0; b < world.collision().body_count(); ++b) {
    scene::MeshItem item;
    item.name = world.collision().name(b);
    item.kind = KindOf(world.collision().ref(b).kind);
    item.mesh = world.body_model(b).mesh;
    item.X_WB = state.X_WBody[b];
    item.colour = item.kind == scene::MeshKind::kGraspable ? scene::Colour{0.9f, 0.55f, 0.2f, 1}
                                                           : scene::Colour{0.7f, 0.7f, 0.75f, 1};
    snapshot.meshes.push_back(std::move(item));
  }
  if (const auto& camera = world.world().camera) {
    snapshot.camera = scene::CameraItem{camera->p_WCamera, camera->R_WCamera,
                                        camera->focal_distance, 0.78539816339744830962};
  }
  snapshot.text = {"barrett_mug.xml", "bodies: " + std::to_string(snapshot.meshes.size())};
  snapshot.background = {0.15f, 0.15f, 0.2f, 1};
  return snapshot;
}

int TriangleCount(const scene::SceneSnapshot& snapshot) {
  int count = 0;
  for (const auto& item : snapshot.meshes) count += static_cast<int>(item.mesh->triangles.size());
  return count;
}

void KeepFrame(const render_offscreen::Image& image) {
  if (const char* path = std::getenv("GRASPSIM_BENCH_RENDER_PNG")) {
    render_offscreen::WritePng(image, path);
  }
}

// Snapshot → Coin graph → pixels in memory, the renderer (and its context) kept between frames.
void BM_RenderBarrettMug(benchmark::State& state) {
  const scene::SceneSnapshot snapshot = BarrettMugSnapshot();
  render_offscreen::OffscreenRenderer renderer(800, 600);
  render_offscreen::Image image = renderer.Render(snapshot);  // first frame: context, JIT
  for (auto _ : state) {
    image = renderer.Render(snapshot);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["triangles"] = TriangleCount(snapshot);
  KeepFrame(image);
}
BENCHMARK(BM_RenderBarrettMug)->Unit(benchmark::kMillisecond);

// The same with what a grasp analysis adds: friction cones, a force and a torque arrow, and two
// hull insets (each a second, 200-pixel render).
void BM_RenderBarrettMugWithAnalysis(benchmark::State& state) {
  scene::SceneSnapshot snapshot = BarrettMugSnapshot();
  for (int i = 0; i < 6; ++i) {
    scene::ConeItem cone;
    cone.apex_W = math::Vector3(0.02 * i - 0.05, 0.0, 0.05);
    cone.half_angle = 0.45;
    snapshot.cones.push_back(cone);
  }
  scene::ArrowItem force, torque;
  force.colour = torque.colour = scene::Colour{0.6f, 0.1f, 0.8f, 1};
  torque.torque = true;
  torque.direction_W = math::Vector3::UnitX();
  snapshot.arrows = {force, torque};
  scene::HullItem hull;
  hull.axes = {"fx", "fy", "fz"};
  const geometry::TriangleMesh sphere = geometry::MakeSphereMesh(1.0, 16, 8);
  hull.vertices = sphere.vertices;
  hull.triangles = sphere.triangles;
  hull.title = "forces";
  snapshot.hulls.push_back(hull);
  hull.title = "torques";
  hull.axes = {"tx", "ty", "tz"};
  snapshot.hulls.push_back(hull);
  render_offscreen::OffscreenRenderer renderer(800, 600);
  render_offscreen::Image image = renderer.Render(snapshot);
  for (auto _ : state) {
    image = renderer.Render(snapshot);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  if (const char* path = std::getenv("GRASPSIM_BENCH_RENDER_ANALYSIS_PNG")) {
    render_offscreen::WritePng(image, path);
  }
}
BENCHMARK(BM_RenderBarrettMugWithAnalysis)->Unit(benchmark::kMillisecond);

// A one-off picture: a new renderer, context and all, every frame.
void BM_RenderToImageBarrettMug(benchmark::State& state) {
  const scene::SceneSnapshot snapshot = BarrettMugSnapshot();
  benchmark::DoNotOptimize(render_offscreen::RenderToImage(snapshot, 800, 600).rgb.data());
  for (auto _ : state) {
    benchmark::DoNotOptimize(render_offscreen::RenderToImage(snapshot, 800, 600).rgb.data());
  }
}
BENCHMARK(BM_RenderToImageBarrettMug)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
