// How `quality`, `grasp` and `batch` print a grasp quality (docs/cli.md).
#pragma once

#include <string>

#include "graspsim/grasp/grasp_quality.h"
#include "json_values.h"

namespace graspsim::cli {

/// `head` followed by {"force_closure", "epsilon", "volume", "worst_wrench": [6], "facets",
/// "points"}; volume null when it was not computed.
Json QualityJson(const grasp::GraspQuality& quality, Json head = Json::object());

/// "force closure, epsilon 0.123, volume 0.0456" or "not force closure (why), volume 0".
std::string QualityText(const grasp::GraspQuality& quality);

}  // namespace graspsim::cli
