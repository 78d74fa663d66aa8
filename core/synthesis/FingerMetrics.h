#pragma once

#include "core/Error.h"
#include "core/motion/Motion.h"

namespace twh {

/// Mean joint-angle error in degrees between the fingers of two versions of one take: the
/// angle of the relative rotation between their local rotations, averaged over every frame
/// and the 32 finger joints. Refuses takes whose frame counts differ or whose skeletons lack
/// the finger joints.
Result<double> fingerAngleErrorDegrees(const Motion& synthesized, const Motion& captured);

} // namespace twh
