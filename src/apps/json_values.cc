#include "json_values.h"

namespace graspsim::cli {

Json ToJson(const math::Vector3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json PoseJson(const math::Vector3& p_W, const math::Quaternion& R_W) {
  return {{"position", ToJson(p_W)},
          {"quaternion", Json::array({R_W.w(), R_W.x(), R_W.y(), R_W.z()})}};
}

Json PoseJson(const math::RigidTransform& X_WB) {
  return PoseJson(X_WB.translation(), math::CanonicalQuaternion(X_WB));
}

std::string DumpDocument(const Json& document) {
  return document.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace graspsim::cli
