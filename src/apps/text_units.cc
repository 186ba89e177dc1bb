#include "text_units.h"

#include <sstream>

#include "graspsim/io/graspit_units.h"

namespace graspsim::cli {

std::string Number(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x + 0.0;  // adding 0.0 turns -0 into 0
  return out.str();
}

std::string Millimetres(double metres) { return Number(io::MetresToMillimetres(metres)) + " mm"; }
std::string Degrees(double radians) { return Number(io::RadiansToDegrees(radians)) + " deg"; }
std::string Grams(double kilograms) { return Number(io::KilogramsToGrams(kilograms)) + " g"; }

std::string PlainVector(const math::Vector3& v) {
  const math::Vector3 clean = WithoutRoundingNoise(v);
  return "(" + Number(clean.x()) + ", " + Number(clean.y()) + ", " + Number(clean.z()) + ")";
}

std::string MillimetreVector(const math::Vector3& p) {
  return PlainVector(p * io::MetresToMillimetres(1)) + " mm";
}

std::string Pose(const math::Vector3& p_W, const math::Quaternion& R_W) {
  std::string text = "at " + MillimetreVector(p_W);
  const Eigen::AngleAxisd rotation(R_W);
  if (std::abs(rotation.angle()) < 1e-12) return text + ", not rotated";
  return text + ", rotated " + Degrees(rotation.angle()) + " about " +
         PlainVector(math::Vector3(rotation.axis()));
}

std::string Value(double value, bool prismatic) {
  return prismatic ? Millimetres(value) : Degrees(value);
}

std::string Count(std::size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace graspsim::cli
