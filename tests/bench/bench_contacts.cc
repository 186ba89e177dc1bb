// Contact regions (collision/contacts.h): a Barrett finger link laid 0.05 mm from the mug, as in
// every auto-grasp step, and a box face-on on a box.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "graspsim/collision/contacts.h"
#include "graspsim/geometry/primitive_meshes.h"
#include "graspsim/io/graspit_files.h"

namespace {

using namespace graspsim;

struct MugScene {
  multibody::World world =
      io::LoadWorldFile(std::filesystem::path(GRASPSIM_SOURCE_DIR) / "worlds/barrett_mug.xml");
  collision::CollisionModel model{world.model};
  std::vector<math::RigidTransform> X =
      model.CalcBodyPoses(multibody::CalcWorldPoses(world.model, world.state));
  int mug = model.FindBody({collision::BodyRef::Kind::kWorldBody, 0, -1, -1});
  int finger = model.FindBody({collision::BodyRef::Kind::kRobotLink, 0, 2, 0});
  MugScene() {  // the finger moved along the line of nearest points to 0.05 mm from the mug
    const auto d =
        collision::CalcDistance(model.geometry(finger), X[finger], model.geometry(mug), X[mug]);
    X[finger].translation() += (d.p_WB - d.p_WA).normalized() * (d.distance - 5e-5);
  }
};

MugScene& Scene() {
  static MugScene scene;
  return scene;
}

void BM_ContactRegionFingerOnMug(benchmark::State& state) {
  auto& s = Scene();
  size_t contacts = 0;
  for (auto _ : state) {
    contacts = collision::CalcContactRegion(s.model.geometry(s.finger), s.X[s.finger],
                                            s.model.geometry(s.mug), s.X[s.mug], 1e-4)
                   .size();
    benchmark::DoNotOptimize(contacts);
  }
  state.counters["contacts"] = static_cast<double>(contacts);
  state.counters["pairs"] =
      static_cast<double>(collision::CalcProximityPairs(s.model.geometry(s.finger), s.X[s.finger],
                                                        s.model.geometry(s.mug), s.X[s.mug], 1e-4)
                              .size());
}
BENCHMARK(BM_ContactRegionFingerOnMug)->Unit(benchmark::kMicrosecond);

void BM_FindContactsFingerOnMug(benchmark::State& state) {
  auto& s = Scene();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        collision::FindContacts(s.model, s.finger, s.mug, s.X, s.world.model.materials).size());
}
BENCHMARK(BM_FindContactsFingerOnMug)->Unit(benchmark::kMicrosecond);

// A 40 × 40 × 20 mm box 0.05 mm over a 60 × 50 × 20 mm one, overlapping a corner of it.
void BM_ContactRegionBoxOnBox(benchmark::State& state) {
  multibody::WorldModel world;
  for (const math::Vector3& size :
       {math::Vector3(0.06, 0.05, 0.02), math::Vector3(0.04, 0.04, 0.02)}) {
    auto body = std::make_shared<multibody::BodyModel>();
    body->name = "box";
    body->mesh = std::make_shared<const geometry::TriangleMesh>(geometry::MakeBoxMesh(size));
    world.bodies.push_back({body, multibody::BodyRole::kGraspable, ""});
  }
  const collision::CollisionModel model(world);
  const auto X_WBox = math::MakeTranslation(math::Vector3(0.02, 0.015, 0.02005));
  const auto X_WFloor = math::RigidTransform::Identity();
  size_t contacts = 0;
  for (auto _ : state) {
    contacts =
        collision::CalcContactRegion(model.geometry(1), X_WBox, model.geometry(0), X_WFloor, 1e-4)
            .size();
    benchmark::DoNotOptimize(contacts);
  }
  state.counters["contacts"] = static_cast<double>(contacts);
}
BENCHMARK(BM_ContactRegionBoxOnBox)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
