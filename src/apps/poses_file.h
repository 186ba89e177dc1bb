// POSES.json, the input of `batch`: hand base poses in the world frame, each with optional DOF
// values (docs/cli.md).
#pragma once

#include <filesystem>
#include <vector>

#include "graspsim/motion/grasp_trial.h"

namespace graspsim::cli {

/// Reads {"poses": [{"position": [x, y, z], "quaternion": [w, x, y, z], "dofs": [...]}]} (m, rad
/// or m): quaternions are normalised, DOFs checked against `hand` (count and range). Throws
/// InputError naming the file and the element ("poses[2].quaternion") for anything else: a
/// missing file, text that is not JSON (with nlohmann's byte position), a missing or malformed
/// member, a zero quaternion, an unknown member of a pose.
std::vector<motion::HandPose> ReadPosesFile(const std::filesystem::path& file,
                                            const multibody::RobotModel& hand);

}  // namespace graspsim::cli
