#pragma once

#include "core/motion/Motion.h"

namespace twh {

/// Resamples a motion to another frame rate (the source rate is Motion::fps()). Output frame k is
/// at time k / targetFps, for every k whose time lies within the source's duration (so 90 -> 10 fps
/// keeps every 9th frame, and 10 -> 90 fills eight frames between each pair). Between two source
/// frames, each joint's rotation is slerped (shortest arc) and written back as Euler angles in the
/// joint's own channel order, unwrapped to stay continuous with the source; position channels are
/// interpolated linearly. Times that land on a source frame copy its values exactly, so resampling
/// to the same rate is the identity. targetFps must be > 0.
Motion resampleMotion(const Motion& motion, double targetFps);

/// The channel values at `seconds` into the motion, interpolated as resampleMotion does
/// (rotations slerped between the two nearest frames, positions linear; a time on a frame
/// copies it): for video export, which samples at its own frame times. Times before 0 or
/// past the last frame give the first or last frame. `out` must hold channelCount values;
/// a motion without frames leaves it untouched.
void sampleMotionAt(const Motion& motion, double seconds, std::span<double> out);

} // namespace twh
