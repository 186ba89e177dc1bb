// GraspIt!'s one-line spelling of a pose, "(qw qx qy qz)[x y z]" with the translation in mm (its
// <fullTransform>), for command lines and protocols that take a pose as text.
#pragma once

#include <string>
#include <string_view>

#include "graspsim/math/rigid_transform.h"

namespace graspsim::io {

/// Reads "(w x y z)[x y z]" (mm; blanks between groups tolerated; the quaternion is normalised).
/// Throws InputError naming `what` (e.g. "--pose") and the reason for anything else.
math::RigidTransform ParsePoseText(std::string_view text, const std::string& what);

/// The same spelling with full precision, metres converted back to mm.
std::string FormatPoseText(const math::RigidTransform& X);

}  // namespace graspsim::io
