#include "app/studio/timeline/TimeFormat.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace twh::studio {

std::string formatTime(double seconds) {
  const bool negative = seconds < 0.0;
  const auto millis = std::int64_t(std::llround(std::abs(seconds) * 1000.0));
  char text[40];
  std::snprintf(text, sizeof text, "%s%02lld:%02lld.%03lld", negative ? "-" : "",
                static_cast<long long>(millis / 60000), static_cast<long long>(millis / 1000 % 60),
                static_cast<long long>(millis % 1000));
  return text;
}

} // namespace twh::studio
