// The issue-4 workload: 200 approaches of the Barrett to the mug from uniformly random
// directions (fixed seed), the approach axis through the mug's centre of mass, the palm 250 mm
// back, the hand open; approach up to 250 mm, auto-grasp, contacts.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "graspsim/io/graspit_files.h"
#include "graspsim/motion/grasp_trial.h"

namespace {

using namespace graspsim;

struct Workload {
  motion::Scene scene{
      io::LoadWorldFile(std::filesystem::path(GRASPSIM_SOURCE_DIR) / "worlds/barrett_mug.xml")};
  std::vector<motion::HandPose> poses;
  motion::GraspTrialOptions options;

  Workload() {
    options.approach_distance = 0.25;
    const auto& world = scene.world();
    const auto& hand = *world.robots[0].model;
    const math::Vector3 p_WCom =
        scene.initial_state().X_WBody[0] * world.bodies[0].model->mass_properties.p_BBcm_B;
    std::mt19937_64 random(20041201);
    std::normal_distribution<double> gauss;
    for (int i = 0; i < 200; ++i) {
      math::Quaternion q(gauss(random), gauss(random), gauss(random), gauss(random));
      q.normalize();  // a normalised Gaussian 4-vector is a uniform rotation
      motion::HandPose pose;
      pose.X_WPalm.linear() = q.toRotationMatrix();
      const math::Vector3 d_W = pose.X_WPalm.linear() * hand.approach.direction_Palm;
      pose.X_WPalm.translation() =
          p_WCom - 0.25 * d_W - pose.X_WPalm.linear() * hand.approach.p_PalmRef_Palm;
      poses.push_back(pose);
    }
  }
};

Workload& TheWorkload() {
  static Workload workload;
  return workload;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

void BM_RandomApproachGrasps(benchmark::State& state) {
  auto& w = TheWorkload();
  const int threads = static_cast<int>(state.range(0));
  std::vector<motion::GraspTrialResult> results;
  for (auto _ : state) {
    results = motion::RunGraspBatch(w.scene, 0, 0, w.poses, w.options, threads);
    benchmark::DoNotOptimize(results.data());
  }
  std::vector<double> approach, grasp, total, queries;
  int ok = 0;
  for (const auto& r : results) {
    approach.push_back(r.approach_ms);
    grasp.push_back(r.autograsp_ms);
    total.push_back(r.total_ms);
    queries.push_back(r.distance_queries);
    ok += r.ok;
  }
  state.counters["median_approach_ms"] = Median(approach);
  state.counters["median_autograsp_ms"] = Median(grasp);
  state.counters["median_total_ms"] = Median(total);
  state.counters["median_queries"] = Median(queries);
  state.counters["grasps_with_contacts"] = ok;
  state.counters["grasps_per_second"] = benchmark::Counter(
      static_cast<double>(w.poses.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RandomApproachGrasps)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
