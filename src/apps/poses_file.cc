#include "poses_file.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "graspsim/common/error.h"
#include "input_files.h"
#include "json_input.h"
#include "text_units.h"

namespace graspsim::cli {
namespace {

using nlohmann::json;

// The tolerance RunGraspTrial allows on DOF ranges, so a value written at a limit (144° in
// radians, rounded) is not rejected here.
constexpr double kDofRangeTolerance = 1e-9;

class PoseReader {
 public:
  PoseReader(const std::filesystem::path& file, const multibody::RobotModel& hand)
      : file_(file.string()), hand_(hand) {}

  motion::HandPose Read(const json& entry, size_t index) const {
    const std::string element = "poses[" + std::to_string(index) + "]";
    if (!entry.is_object())
      Fail(element, "must be an object with \"position\" and \"quaternion\", not " +
                        std::string(entry.type_name()));
    for (const auto& [key, value] : entry.items())
      if (key != "position" && key != "quaternion" && key != "dofs")
        Fail(element, "unknown member \"" + key + "\" (a pose has position, quaternion, dofs)");
    const auto p = Numbers(entry, "position", 3, element);
    const auto q = Numbers(entry, "quaternion", 4, element);
    const math::Quaternion quaternion(q[0], q[1], q[2], q[3]);
    if (!(quaternion.norm() > 0))
      Fail(element + ".quaternion", "is zero, which is no rotation; the identity is [1, 0, 0, 0]");
    motion::HandPose pose;
    pose.X_WPalm = math::RigidTransform::Identity();
    pose.X_WPalm.linear() = quaternion.normalized().toRotationMatrix();
    pose.X_WPalm.translation() = math::Vector3(p[0], p[1], p[2]);
    if (entry.contains("dofs")) pose.dofs = Dofs(entry, element);
    return pose;
  }

  [[noreturn]] void Fail(const std::string& element, const std::string& problem) const {
    throw InputError(InputLocation{file_, 0, element}, problem);
  }

 private:
  /// entry[key] as `count` numbers (or, with count 0, any number of them).
  std::vector<double> Numbers(const json& entry, const char* key, size_t count,
                              const std::string& pose_element) const {
    const std::string element = pose_element + "." + key;
    if (!entry.contains(key)) Fail(pose_element, std::string("has no \"") + key + "\"");
    const json& value = entry.at(key);
    if (!value.is_array())
      Fail(element, "must be an array of numbers, not " + std::string(value.type_name()));
    if (count != 0 && value.size() != count)
      Fail(element, "has " + std::to_string(value.size()) + " elements, expected " +
                        std::to_string(count) + " numbers");
    std::vector<double> numbers;
    for (size_t i = 0; i < value.size(); ++i) {
      if (!value[i].is_number())
        Fail(element, "element " + std::to_string(i) + " is " + std::string(value[i].type_name()) +
                          ", not a number");
      numbers.push_back(value[i].get<double>());
      if (!std::isfinite(numbers.back()))
        Fail(element, "element " + std::to_string(i) + " is not finite");
    }
    return numbers;
  }

  std::vector<double> Dofs(const json& entry, const std::string& pose_element) const {
    const std::string element = pose_element + ".dofs";
    const auto values = Numbers(entry, "dofs", 0, pose_element);
    if (values.size() != hand_.dofs.size())
      Fail(element, "has " + std::to_string(values.size()) + " values, but " + hand_.name +
                        " has " + std::to_string(hand_.dofs.size()) + " DOFs");
    for (size_t i = 0; i < values.size(); ++i) {
      const auto& dof = hand_.dofs[i];
      if (values[i] >= dof.min_value - kDofRangeTolerance &&
          values[i] <= dof.max_value + kDofRangeTolerance)
        continue;
      const char* unit = dof.prismatic ? " m" : " rad";
      Fail(element, "DOF " + std::to_string(i) + " = " + Number(values[i]) + unit +
                        " is outside its range [" + Number(dof.min_value) + ", " +
                        Number(dof.max_value) + "]" + unit);
    }
    return values;
  }

  std::string file_;
  const multibody::RobotModel& hand_;
};

}  // namespace

std::vector<motion::HandPose> ReadPosesFile(const std::filesystem::path& file,
                                            const multibody::RobotModel& hand) {
  const json document = ParseJsonFile(file, "a poses file");
  const PoseReader reader(file, hand);
  if (!document.is_object())
    reader.Fail(
        "", "must hold a JSON object {\"poses\": [...]}, not " + std::string(document.type_name()));
  if (!document.contains("poses")) reader.Fail("", "has no \"poses\" array");
  const json& poses = document.at("poses");
  if (!poses.is_array())
    reader.Fail("poses", "must be an array of poses, not " + std::string(poses.type_name()));
  std::vector<motion::HandPose> result;
  for (size_t i = 0; i < poses.size(); ++i) result.push_back(reader.Read(poses[i], i));
  return result;
}

}  // namespace graspsim::cli
