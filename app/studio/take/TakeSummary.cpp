#include "app/studio/take/TakeSummary.h"

#include "core/motion/Motion.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace twh::studio {

namespace {

constexpr std::size_t kMaxHeaderBytes = 4u << 20;

// The number after `key` (searched from `from` in lower-case text), or empty.
std::optional<double> numberAfter(const std::string& text, const std::string& key,
                                  std::size_t from) {
  const std::size_t at = text.find(key, from);
  if (at == std::string::npos) return std::nullopt;
  const char* begin = text.c_str() + at + key.size();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin) return std::nullopt;
  return value;
}

} // namespace

std::optional<double> bvhHeaderDuration(const std::filesystem::path& bvh) {
  std::ifstream file(bvh, std::ios::binary);
  if (!file) return std::nullopt;
  std::string text;
  std::string chunk(64 * 1024, '\0');
  while (text.size() < kMaxHeaderBytes && file) {
    file.read(chunk.data(), std::streamsize(chunk.size()));
    text.append(chunk.data(), std::size_t(file.gcount()));
    std::string lower = text;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    const std::size_t motion = lower.find("motion");
    if (motion == std::string::npos) continue;
    const std::size_t timeAt = lower.find("frame time:", motion);
    if (timeAt == std::string::npos || lower.find('\n', timeAt) == std::string::npos) continue;
    const auto frames = numberAfter(lower, "frames:", motion);
    const auto frameTime = numberAfter(lower, "frame time:", motion);
    if (!frames || !frameTime || *frameTime <= 0.0 || *frames < 0.0) return std::nullopt;
    Motion motionInfo;
    motionInfo.frameTime = *frameTime;
    motionInfo.frameCount = std::size_t(*frames);
    return motionInfo.durationSeconds();
  }
  return std::nullopt;
}

FingerVerdict fingerVerdict(FingerCapture named, const std::optional<FingerStatus>& motion) {
  if (!motion) {
    switch (named) {
    case FingerCapture::Included:
      return {"yes", "finger capture, as the file name or metadata.csv says"};
    case FingerCapture::Excluded:
      return {"no", "no finger capture, as the file name or metadata.csv says"};
    case FingerCapture::Unknown:
      break;
    }
    return {"?", "neither the file name nor metadata.csv says; open the take to see its motion"};
  }
  const std::string joints = std::to_string(motion->jointCount) + " finger joints";
  if (!motion->present()) return {"none", "no finger joints"};
  if (motion->hasFingers()) {
    char range[32];
    std::snprintf(range, sizeof range, "%.1f", motion->rangeDegrees);
    const std::string moving = joints + ", range " + range + "\u00b0";
    switch (named) {
    case FingerCapture::Included:
      return {"yes", "captured (" + moving + ")"};
    case FingerCapture::Excluded:
      return {"moving", "moving (" + moving +
                            "), though the file name or metadata.csv says no finger capture: "
                            "synthesized or edited?"};
    case FingerCapture::Unknown:
      break;
    }
    return {"moving", "moving (" + moving +
                          "); neither the file name nor metadata.csv says whether they were "
                          "captured"};
  }
  if (named == FingerCapture::Included)
    return {"fixed", "fixed pose (" + joints +
                         "), though the file name or metadata.csv says finger capture"};
  return {named == FingerCapture::Excluded ? "no" : "fixed", "fixed pose (" + joints + ")"};
}

} // namespace twh::studio
