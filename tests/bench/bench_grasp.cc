// The issue-4 workload: 200 approaches of the Barrett to the mug from uniformly random
// directions (fixed seed), the approach axis through the mug's centre of mass, the palm 250 mm
// back, the hand open; approach up to 250 mm, auto-grasp, contacts; then (second argument) no
// grading, the L1 quality by the support search (ε only), or by qhull with the volume, as
// `graspsim-cli batch` grades (with and without --no-volume).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "graspsim/grasp/object_grasp.h"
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

enum Grading { kNoQuality = 0, kSearch = 1, kQhullWithVolume = 2 };

/// Grades the mug (world body 0) from its contacts, in its own frame, with 8-edge cones.
motion::TrialQualityHook QualityHook(bool volume) {
  return [volume](const motion::Scene& scene, motion::GraspTrialResult* result) {
    grasp::GraspQualityOptions options;
    options.space.volume = volume;
    result->quality = grasp::EvaluateGrasp(
        grasp::ObjectGraspFromContacts(result->object_contacts, *scene.world().bodies[0].model,
                                       scene.initial_state().X_WBody[0]),
        options);
  };
}

void BM_RandomApproachGrasps(benchmark::State& state) {
  auto& w = TheWorkload();
  const int threads = static_cast<int>(state.range(0));
  const auto grading = static_cast<Grading>(state.range(1));
  motion::GraspTrialOptions options = w.options;
  if (grading != kNoQuality) options.evaluate_quality = QualityHook(grading == kQhullWithVolume);
  std::vector<motion::GraspTrialResult> results;
  for (auto _ : state) {
    results = motion::RunGraspBatch(w.scene, 0, 0, w.poses, options, threads);
    benchmark::DoNotOptimize(results.data());
  }
  std::vector<double> approach, grasp, total, queries, quality;
  int ok = 0, closures = 0;
  for (const auto& r : results) {
    if (r.quality) {
      quality.push_back(r.quality_ms);
      closures += r.quality->force_closure;
    }
    approach.push_back(r.approach_ms);
    grasp.push_back(r.autograsp_ms);
    total.push_back(r.total_ms);
    queries.push_back(r.distance_queries);
    ok += r.ok;
  }
  state.counters["median_approach_ms"] = Median(approach);
  state.counters["median_autograsp_ms"] = Median(grasp);
  state.counters["median_total_ms"] = Median(total);
  if (grading != kNoQuality) {
    double sum = 0;
    for (double ms : quality) sum += ms;
    state.counters["median_quality_ms"] = Median(quality);
    state.counters["mean_quality_ms"] = quality.empty() ? 0 : sum / quality.size();
    state.counters["force_closure"] = closures;
  }
  state.counters["median_queries"] = Median(queries);
  state.counters["grasps_with_contacts"] = ok;
  state.counters["grasps_per_second"] = benchmark::Counter(
      static_cast<double>(w.poses.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RandomApproachGrasps)
    ->ArgsProduct({{1, 2}, {kNoQuality, kSearch, kQhullWithVolume}})
    ->ArgNames({"threads", "grading"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
