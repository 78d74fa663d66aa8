#pragma once

#include <string>

namespace twh::studio {

/// "mm:ss.mmm" (minutes keep counting past 59: "75:02.500"), rounded to the millisecond;
/// negative times get a leading '-'.
std::string formatTime(double seconds);

} // namespace twh::studio
