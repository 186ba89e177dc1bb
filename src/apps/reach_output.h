// What `reach` prints: a summary in GraspIt!'s units, or JSON in SI units (docs/cli.md).
#pragma once

#include <string>

#include "graspsim/motion/reachability.h"
#include "json_values.h"

namespace graspsim::cli {

struct ReachRun {
  std::string file;
  const motion::Scene& scene;
  int robot = 0;
  math::RigidTransform X_WBase;
  const motion::ReachResult& result;
};

std::string ReachText(const ReachRun& run);
Json ReachJson(const ReachRun& run);

}  // namespace graspsim::cli
