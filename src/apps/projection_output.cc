#include "projection_output.h"

#include <cmath>
#include <sstream>

#include "graspsim/common/error.h"
#include "text_units.h"

namespace graspsim::cli {
namespace {

const char* const kAxisNames[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};

int AxisOf(const std::string& name) {
  for (int axis = 0; axis < 6; ++axis)
    if (name == kAxisNames[axis]) return axis;
  throw InputError("--fix: unknown wrench coordinate \"" + name +
                   "\" (use fx, fy, fz, tx, ty, tz)");
}

}  // namespace

grasp::WrenchSlice ParseWrenchSlice(const std::string& projection, const std::string& fix) {
  if (!projection.empty() && !fix.empty())
    throw InputError("--projection and --fix both choose the slice: give one of them");
  if (projection == "force") return grasp::ForceSpaceSlice();
  if (projection == "torque") return grasp::TorqueSpaceSlice();
  if (!projection.empty())
    throw InputError("--projection must be force or torque, not \"" + projection + "\"");
  grasp::WrenchSlice slice;
  std::stringstream items(fix);
  std::string item;
  while (std::getline(items, item, ',')) {
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos)
      throw InputError("--fix: \"" + item + "\" is not coordinate=value (e.g. tz=0)");
    const int axis = AxisOf(item.substr(0, equals));
    if (slice[axis]) throw InputError("--fix: " + item.substr(0, equals) + " is fixed twice");
    const std::string text = item.substr(equals + 1);
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value))
      throw InputError("--fix: \"" + text + "\" is not a finite number");
    slice[axis] = value;
  }
  int fixed = 0;
  for (const auto& value : slice) fixed += value ? 1 : 0;
  if (fixed != 3)
    throw InputError("--fix must fix exactly 3 of fx fy fz tx ty tz, not " + std::to_string(fixed));
  return slice;
}

Json ProjectionJson(const grasp::WrenchProjection& projection) {
  Json free = Json::array(), fixed = Json::object(), vertices = Json::array(),
       faces = Json::array();
  for (int axis : projection.free_axes) free.push_back(kAxisNames[axis]);
  for (int axis = 0; axis < 6; ++axis)
    if (projection.slice[axis]) fixed[kAxisNames[axis]] = *projection.slice[axis];
  for (const Eigen::Vector3d& v : projection.vertices) vertices.push_back({v.x(), v.y(), v.z()});
  for (const grasp::ProjectionFace& face : projection.faces)
    faces.push_back({{"vertices", face.vertices},
                     {"normal", {face.normal.x(), face.normal.y(), face.normal.z()}}});
  return {{"free", free},
          {"fixed", fixed},
          {"vertices", vertices},
          {"faces", faces},
          {"problem", projection.problem.empty() ? Json(nullptr) : Json(projection.problem)}};
}

std::string ProjectionText(const grasp::WrenchProjection& projection) {
  std::string text = "projection onto";
  for (int axis : projection.free_axes) text += std::string(" ") + kAxisNames[axis];
  text += " at";
  for (int axis = 0; axis < 6; ++axis)
    if (projection.slice[axis])
      text += std::string(" ") + kAxisNames[axis] + "=" + Number(*projection.slice[axis]);
  if (projection.empty()) return text + ": empty (" + projection.problem + ")";
  return text + ": " + Count(projection.vertices.size(), "vertex", "vertices") + ", " +
         Count(projection.faces.size(), "face", "faces");
}

Json TaskScaleJson(const grasp::TaskWrenchQuality& quality) {
  if (std::isinf(quality.scale)) return "inf";
  return quality.scale;
}

std::string TaskScaleText(const grasp::TaskWrenchQuality& quality) {
  if (std::isinf(quality.scale)) return "task wrench scale unlimited";
  if (quality.scale < 0) return "task wrench space does not fit (" + quality.problem + ")";
  return "task wrench scale " + Number(quality.scale);
}

}  // namespace graspsim::cli
