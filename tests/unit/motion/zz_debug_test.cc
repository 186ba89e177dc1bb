#include <gtest/gtest.h>
#include "graspsim/io/graspit_files.h"
#include "graspsim/motion/motion.h"
#include "test_samples.h"
namespace graspsim::motion {
TEST(ZDebug, Trace) {
  Scene scene(io::LoadWorldFile(graspsim::testing::SourceDir() / "worlds/barrett_mug.xml"));
  auto state = MakeSceneState(scene, scene.initial_state());
  auto a = ApproachToContact(scene, &state, 0, 0.25);
  fprintf(stderr, "approach q=%d steps=%d\n", a.distance_queries, a.steps);
  auto g = AutoGrasp(scene, &state, 0);
  fprintf(stderr, "grasp q=%d steps=%d\n", g.distance_queries, g.steps);
}
}
