// Grasp quality cost: ε alone (the support search) and ε + volume (qhull) of the L1 space for
// 4–16 contacts × 8 cone edges (seeded random force-closure grasps of a sphere), beside a plain
// qhull call with GraspIt!'s options on the same points, and the search in the L∞ space, which
// qhull cannot reach past a few contacts. See docs/performance.md, "Grasp quality".
#include <random>
#include <sstream>
#include <vector>

#include <benchmark/benchmark.h>
#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullFacet.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullHyperplane.h>

#include "graspsim/grasp/grasp_quality.h"
#include "random_grasps.h"

namespace {

using namespace graspsim;

constexpr int kConeEdges = 8;

/// A force-closure grasp of `contacts` random contacts (µ = 0.5), the same for every run.
grasp::GraspContacts ForceClosureGrasp(int contacts) {
  std::mt19937 random(1000 + contacts);
  while (true) {
    auto candidate = testing::RandomSphereGrasp(random, contacts, 0.5);
    if (grasp::EvaluateGrasp(candidate).force_closure) return candidate;
  }
}

void Quality(benchmark::State& state, bool volume,
             grasp::WrenchSpaceNorm norm = grasp::WrenchSpaceNorm::kL1) {
  const auto grasp = ForceClosureGrasp(static_cast<int>(state.range(0)));
  grasp::GraspQualityOptions options;
  options.cone_edges = kConeEdges;
  options.space.volume = volume;
  options.space.norm = norm;
  grasp::GraspQuality quality;
  for (auto _ : state) {
    quality = grasp::EvaluateGrasp(grasp, options);
    benchmark::DoNotOptimize(quality.epsilon);
  }
  // The search: the facets and vertices of its final inner polytope; qhull: of the hull.
  state.counters["facets"] = quality.facets;
  state.counters["points"] = quality.points;
  if (quality.method != (volume ? "qhull" : "search")) state.SkipWithError(quality.method.c_str());
}

void BM_Epsilon(benchmark::State& state) { Quality(state, false); }
void BM_EpsilonAndVolume(benchmark::State& state) { Quality(state, true); }
void BM_EpsilonLinf(benchmark::State& state) {
  Quality(state, false, grasp::WrenchSpaceNorm::kLinf);
}

/// qhull alone on the same wrenches, as GraspIt! ran it ("Pp n Qx C-0.0001"), ε from the facets.
void BM_PlainQhullGraspItOptions(benchmark::State& state) {
  const auto grasp = ForceClosureGrasp(static_cast<int>(state.range(0)));
  std::vector<double> coordinates;
  for (const auto& contact : grasp::CalcGraspWrenches(grasp, kConeEdges))
    for (const auto& w : contact) coordinates.insert(coordinates.end(), w.data(), w.data() + 6);
  const int points = static_cast<int>(coordinates.size() / 6);
  for (auto _ : state) {
    orgQhull::Qhull qhull;
    std::ostringstream sink;
    qhull.setOutputStream(&sink);
    qhull.setErrorStream(&sink);
    qhull.runQhull("", 6, points, coordinates.data(), "Pp n Qx C-0.0001");
    double epsilon = 1e300;
    for (const auto& facet : qhull.facetList())
      epsilon = std::min(epsilon, -facet.hyperplane().offset());
    benchmark::DoNotOptimize(epsilon);
  }
}

BENCHMARK(BM_Epsilon)->Arg(4)->Arg(8)->Arg(12)->Arg(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EpsilonAndVolume)->Arg(4)->Arg(8)->Arg(12)->Arg(16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EpsilonLinf)->Arg(4)->Arg(8)->Arg(12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlainQhullGraspItOptions)
    ->Arg(4)
    ->Arg(8)
    ->Arg(12)
    ->Arg(16)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
