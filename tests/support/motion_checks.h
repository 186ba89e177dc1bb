// What every motion test expects of a state a motion left behind.
#pragma once

#include <gtest/gtest.h>

#include "graspsim/motion/scene.h"

namespace graspsim::testing {

/// Nothing interpenetrates, every contact is a touch within the threshold, and every DOF of every
/// robot is within its range.
inline void ExpectLegalState(const motion::Scene& scene, const motion::SceneState& state) {
  EXPECT_TRUE(motion::FindCollisions(scene, state).empty());
  for (const auto& contact : state.contacts) {
    EXPECT_GT(contact.distance, 0);
    EXPECT_LE(contact.distance, scene.contact_threshold());
  }
  for (size_t r = 0; r < scene.world().robots.size(); ++r) {
    const auto& model = *scene.world().robots[r].model;
    for (size_t i = 0; i < model.dofs.size(); ++i) {
      EXPECT_GE(state.world.robots[r].dof_values[i], model.dofs[i].min_value - 1e-12);
      EXPECT_LE(state.world.robots[r].dof_values[i], model.dofs[i].max_value + 1e-12);
    }
  }
}

}  // namespace graspsim::testing
