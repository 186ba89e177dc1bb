// JSON forms shared by every --json output: vectors and poses in SI units (docs/cli.md).
#pragma once

#include <nlohmann/json.hpp>

#include "graspsim/math/rigid_transform.h"

namespace graspsim::cli {

// Keys in the order docs/cli.md lists them, which reads better than alphabetical.
using Json = nlohmann::ordered_json;

/// [x, y, z]
Json ToJson(const math::Vector3& v);
/// {"position": [x, y, z], "quaternion": [w, x, y, z]} with w >= 0.
Json PoseJson(const math::Vector3& p_W, const math::Quaternion& R_W);
Json PoseJson(const math::RigidTransform& X_WB);

/// The whole document, indented by 2, ending with a newline. Invalid UTF-8 (a file name, say) is
/// replaced rather than thrown on: the report is still useful.
std::string DumpDocument(const Json& document);

}  // namespace graspsim::cli
