// How the text outputs write numbers for people: 6 significant digits, GraspIt!'s units (mm,
// degrees, grams), the unit always written out. --json has full precision in SI units.
#pragma once

#include <cmath>
#include <string>

#include "graspsim/math/rigid_transform.h"

namespace graspsim::cli {

/// Six significant digits; -0 is shown as 0, which only confuses a reader.
std::string Number(double x);

/// Components below 1e-9 of the largest are the rounding of transform arithmetic (1e-16 off an
/// axis, 1e-22 kg·m² products of inertia on a symmetric body): shown as 0.
template <typename Matrix>
Matrix WithoutRoundingNoise(Matrix m) {
  const double scale = m.cwiseAbs().maxCoeff();
  for (int i = 0; i < m.size(); ++i)
    if (std::abs(m(i)) < 1e-9 * scale) m(i) = 0;
  return m;
}

std::string Millimetres(double metres);
std::string Degrees(double radians);
std::string Grams(double kilograms);
/// "(x, y, z) mm" from metres.
std::string MillimetreVector(const math::Vector3& p);
/// "(x, y, z)" of a dimensionless vector (a unit normal, an axis).
std::string PlainVector(const math::Vector3& v);
/// "at (x, y, z) mm, rotated A deg about (ax, ay, az)" (or ", not rotated").
std::string Pose(const math::Vector3& p_W, const math::Quaternion& R_W);
/// A DOF or joint value with its unit: degrees for revolute, mm for prismatic.
std::string Value(double value, bool prismatic);
/// "N thing" or "N things".
std::string Count(std::size_t n, const char* singular, const char* plural);

}  // namespace graspsim::cli
