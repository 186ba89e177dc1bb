// How `quality` reads a 3-D projection request (--projection, --fix) and prints the projected
// wrench space and the task wrench scale (docs/cli.md).
#pragma once

#include <string>

#include "graspsim/grasp/task_wrench_space.h"
#include "graspsim/grasp/wrench_projection.h"
#include "json_values.h"

namespace graspsim::cli {

/// "force" or "torque" (the presets), or a --fix list "tx=0,ty=0,tz=0.1" naming three of
/// fx fy fz tx ty tz. Throws InputError for anything else.
grasp::WrenchSlice ParseWrenchSlice(const std::string& projection, const std::string& fix);

/// {"free": [names], "fixed": {name: value}, "vertices": [[x, y, z]], "faces": [{"vertices":
/// [indices], "normal": [x, y, z]}], "problem": text or null}.
Json ProjectionJson(const grasp::WrenchProjection& projection);

/// "projection onto fx fy fz at tx=0 ty=0 tz=0: 14 vertices, 24 faces" or "...: empty (why)".
std::string ProjectionText(const grasp::WrenchProjection& projection);

/// The scale as a JSON number, "inf" for an unlimited one.
Json TaskScaleJson(const grasp::TaskWrenchQuality& quality);
std::string TaskScaleText(const grasp::TaskWrenchQuality& quality);

}  // namespace graspsim::cli
