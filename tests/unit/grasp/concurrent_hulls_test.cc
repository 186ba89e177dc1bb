// qhull_r keeps its state in each qhull object, so wrench spaces built on several threads at
// once must come out exactly as when built one after another.
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "graspsim/grasp/grasp_quality.h"
#include "random_grasps.h"

namespace graspsim::grasp {
namespace {

TEST(ConcurrentHulls, ThreadsGetTheSameHullsAsOneThread) {
  std::mt19937 random(99);
  std::vector<GraspContacts> grasps;
  for (int i = 0; i < 16; ++i) grasps.push_back(testing::RandomSphereGrasp(random, 6, 0.6));
  GraspQualityOptions options;
  options.space.volume = true;
  std::vector<GraspQuality> expected;
  for (const auto& grasp : grasps) expected.push_back(EvaluateGrasp(grasp, options));

  constexpr int kThreads = 4;
  std::vector<std::vector<GraspQuality>> per_thread(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int repeat = 0; repeat < 3; ++repeat)
        for (const auto& grasp : grasps) per_thread[t].push_back(EvaluateGrasp(grasp, options));
    });
  for (auto& thread : threads) thread.join();

  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(per_thread[t].size(), 3 * grasps.size());
    for (std::size_t i = 0; i < per_thread[t].size(); ++i) {
      const GraspQuality& want = expected[i % grasps.size()];
      const GraspQuality& got = per_thread[t][i];
      EXPECT_EQ(got.force_closure, want.force_closure);
      EXPECT_EQ(got.epsilon, want.epsilon);
      EXPECT_EQ(got.facets, want.facets);
      EXPECT_EQ(*got.volume, *want.volume);
      EXPECT_EQ(got.worst_wrench, want.worst_wrench);
    }
  }
}

}  // namespace
}  // namespace graspsim::grasp
