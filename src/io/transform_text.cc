#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "graspsim/common/error.h"
#include "graspsim/io/graspit_units.h"
#include "graspsim/io/pose_text.h"
#include "io/internal_graspit_text.h"

namespace graspsim::io::internal {
namespace {

// Reads `count` numbers between `open` and `close` starting at text[*pos].
void ReadGroup(std::string_view text, size_t* pos, char open, char close, int count, double* out) {
  auto skip_blanks = [&] {
    while (*pos < text.size() && std::isspace(static_cast<unsigned char>(text[*pos]))) ++*pos;
  };
  skip_blanks();
  if (*pos >= text.size() || text[*pos] != open)
    throw std::invalid_argument(std::string("expected '") + open + "'");
  ++*pos;
  for (int k = 0; k < count; ++k) {
    skip_blanks();
    size_t end = *pos;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end])) &&
           text[end] != close)
      ++end;
    const auto value = ParseDouble(text.substr(*pos, end - *pos));
    if (!value)
      throw std::invalid_argument("\"" + std::string(text.substr(*pos, end - *pos)) +
                                  "\" is not a number");
    out[k] = *value;
    *pos = end;
  }
  skip_blanks();
  if (*pos >= text.size() || text[*pos] != close)
    throw std::invalid_argument(std::string("expected '") + close + "' after " +
                                std::to_string(count) + " numbers");
  ++*pos;
}

}  // namespace

math::RigidTransform ParseFullTransform(std::string_view text) {
  size_t pos = 0;
  double q[4], p[3];
  ReadGroup(text, &pos, '(', ')', 4, q);
  ReadGroup(text, &pos, '[', ']', 3, p);
  while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
  if (pos != text.size()) throw std::invalid_argument("unexpected text after ']'");
  const math::Quaternion rotation(q[0], q[1], q[2], q[3]);
  if (!(rotation.norm() > 1e-12)) throw std::invalid_argument("quaternion is zero");
  return math::MakeRigidTransform(
      rotation, math::Vector3(MillimetresToMetres(p[0]), MillimetresToMetres(p[1]),
                              MillimetresToMetres(p[2])));
}

std::string FormatSigned(double value) {
  if (value == 0) return "+0";  // GraspIt! writes zeros this way; also folds -0.
  // The shortest form that reads back to the same double: "+0.9", not "+0.90000000000000002".
  char buffer[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%+.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string FormatFullTransform(const math::RigidTransform& X) {
  const math::Quaternion q = math::CanonicalQuaternion(X);
  const math::Vector3 p = X.translation();
  return "(" + FormatSigned(q.w()) + " " + FormatSigned(q.x()) + " " + FormatSigned(q.y()) + " " +
         FormatSigned(q.z()) + ")[" + FormatSigned(MetresToMillimetres(p.x())) + " " +
         FormatSigned(MetresToMillimetres(p.y())) + " " + FormatSigned(MetresToMillimetres(p.z())) +
         "]";
}

math::Quaternion QuaternionFromColumns(const double (&m)[9]) {
  math::Matrix3 R;
  R << m[0], m[3], m[6],  //
      m[1], m[4], m[7],   //
      m[2], m[5], m[8];
  math::Quaternion q(R);
  return q.normalized();
}

math::RigidTransform ReadTransformElement(const XmlFile& file, const pugi::xml_node& transform) {
  math::RigidTransform total = math::RigidTransform::Identity();
  for (const pugi::xml_node& child : transform.children()) {
    if (child.type() != pugi::node_element) continue;
    const std::string tag = child.name();
    if (tag == "translation") {
      const auto p = ReadNumbers(file, child, 3);
      total = total *
              math::MakeTranslation(math::Vector3(
                  MillimetresToMetres(p[0]), MillimetresToMetres(p[1]), MillimetresToMetres(p[2])));
    } else if (tag == "rotation") {
      const auto tokens = SplitBlanks(child.child_value());
      if (tokens.size() != 2) file.Fail(child, "expected \"angle axis\", e.g. \"90 z\"");
      const auto angle = ParseDouble(tokens[0]);
      if (!angle) file.Fail(child, "\"" + std::string(tokens[0]) + "\" is not an angle in degrees");
      const std::string_view axis = tokens[1];
      if (axis != "x" && axis != "y" && axis != "z")
        file.Fail(child, "axis must be x, y or z (lower case), not \"" + std::string(axis) + "\"");
      total = total * math::MakeAxisRotation(axis[0] - 'x', DegreesToRadians(*angle));
    } else if (tag == "rotationMatrix") {
      const auto values = ReadNumbers(file, child, 9);
      double m[9];
      std::copy(values.begin(), values.end(), m);
      const math::Quaternion q = QuaternionFromColumns(m);
      if (!q.coeffs().allFinite()) file.Fail(child, "not a rotation matrix");
      total = total * math::MakeRigidTransform(q, math::Vector3::Zero());
    } else if (tag == "fullTransform") {
      try {
        total = total * ParseFullTransform(child.child_value());
      } catch (const std::invalid_argument& e) {
        file.Fail(child, std::string("expected \"(qw qx qy qz)[x y z]\": ") + e.what());
      }
    }
    // GraspIt! treats any other child as the identity.
  }
  return total;
}

}  // namespace graspsim::io::internal

namespace graspsim::io {

math::RigidTransform ParsePoseText(std::string_view text, const std::string& what) {
  try {
    const math::RigidTransform X = internal::ParseFullTransform(text);
    if (!X.matrix().allFinite()) throw std::invalid_argument("a number is not finite");
    return X;
  } catch (const std::invalid_argument& error) {
    throw InputError(InputLocation{"", 0, what}, "\"" + std::string(text) +
                                                     "\" is not a pose \"(qw qx qy qz)[x y z]\" "
                                                     "(mm): " +
                                                     error.what());
  }
}

std::string FormatPoseText(const math::RigidTransform& X) {
  return internal::FormatFullTransform(X);
}

}  // namespace graspsim::io
