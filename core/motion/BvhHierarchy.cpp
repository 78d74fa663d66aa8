#include "core/motion/BvhHierarchy.h"

#include "core/motion/BvhText.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace twh::bvh {

namespace {

constexpr std::size_t kMaxJoints = 10000;
constexpr int kMaxDepth = 256;
constexpr std::size_t kMaxNameLength = 256;

/// Token-level reader of the HIERARCHY section with line tracking.
class HierarchyParser {
public:
  HierarchyParser(std::string_view text, const std::string& fileName, bool requireMotion)
      : p_(text.data()), end_(text.data() + text.size()), file_(fileName),
        requireMotion_(requireMotion) {}

  Result<Skeleton> parse() {
    if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;
    std::string_view keyword = token();
    if (!ok_) return error_;
    if (!equalsIgnoringCase(keyword, "HIERARCHY"))
      return fail("expected HIERARCHY at the start of a BVH file, found " + quoted(keyword));
    for (;;) {
      const std::size_t line = line_;
      std::string_view t = token();
      if (!ok_) return error_;
      if (equalsIgnoringCase(t, "ROOT")) {
        if (!joint(-1, 0)) return error_;
      } else if (equalsIgnoringCase(t, "MOTION")) {
        break;
      } else if (t.empty()) {
        if (skeleton_.names.empty()) return fail("expected ROOT, found the end of the file");
        if (!requireMotion_) break;
        return fail("expected MOTION after the hierarchy, found the end of the file");
      } else if (t == "}") {
        return fail("unbalanced braces: '}' without a matching '{'");
      } else {
        line_ = line;
        return fail("expected ROOT or MOTION, found " + quoted(t));
      }
    }
    if (skeleton_.names.empty()) return fail("expected at least one ROOT joint before MOTION");
    if (auto problem = skeleton_.validate()) return fail(*problem);
    return std::move(skeleton_);
  }

  /// Position just after the MOTION keyword and its line number.
  const char* rest() const { return p_; }
  std::size_t line() const { return line_; }

private:
  Error fail(std::string message) {
    if (ok_) error_ = Error{file_, line_, std::move(message)};
    ok_ = false;
    return error_;
  }

  /// Skips white space, counting lines; refuses control bytes of binary files.
  void skipSpace() {
    while (p_ < end_) {
      const unsigned char c = static_cast<unsigned char>(*p_);
      if (c == '\n') {
        ++line_;
      } else if (!isBlank(char(c))) {
        if (c < 0x20 || c == 0x7f) {
          fail("unexpected byte 0x" + hex(c) + ": this is not a text BVH file");
          p_ = end_;
        }
        return;
      }
      ++p_;
    }
  }

  static std::string hex(unsigned char c) {
    const char* digits = "0123456789abcdef";
    return {digits[c >> 4], digits[c & 15]};
  }

  std::string_view token() {
    skipSpace();
    const char* start = p_;
    while (p_ < end_ && !isBlank(*p_) && *p_ != '\n') {
      const unsigned char c = static_cast<unsigned char>(*p_);
      if (c < 0x20 || c == 0x7f) {
        fail("unexpected byte 0x" + hex(c) + ": this is not a text BVH file");
        return {};
      }
      ++p_;
    }
    return {start, std::size_t(p_ - start)};
  }

  /// The rest of the current line, trimmed (joint names may hold spaces).
  std::string_view restOfLine() {
    while (p_ < end_ && isBlank(*p_))
      ++p_;
    const char* start = p_;
    while (p_ < end_ && *p_ != '\n') {
      const unsigned char c = static_cast<unsigned char>(*p_);
      if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
        fail("unexpected byte 0x" + hex(c) + ": this is not a text BVH file");
        return {};
      }
      ++p_;
    }
    const char* stop = p_;
    while (stop > start && isBlank(stop[-1]))
      --stop;
    return {start, std::size_t(stop - start)};
  }

  bool number(double& value, const char* what) {
    std::string_view t = token();
    if (!ok_) return false;
    const char* end = t.data() + t.size();
    const char* parsed = t.empty() ? nullptr : parseNumber(t.data(), end, value);
    if (parsed != end)
      return fail(std::string("expected a number for ") + what + ", found " + quoted(t)), false;
    if (!std::isfinite(value))
      return fail(std::string("expected a finite number for ") + what + ", found " + quoted(t)),
             false;
    return true;
  }

  bool offset(glm::dvec3& out) {
    for (int a = 0; a < 3; ++a)
      if (!number(out[a], "OFFSET")) return false;
    return true;
  }

  bool expectOpenBrace(bool braceOnNameLine) {
    if (braceOnNameLine) return true;
    std::string_view t = token();
    if (!ok_) return false;
    if (t != "{") return fail("expected '{', found " + quoted(t)), false;
    return true;
  }

  /// Strips a "{" written on the name's own line ("JOINT hips {").
  static bool stripBrace(std::string_view& name) {
    if (name.empty() || name.back() != '{') return false;
    name.remove_suffix(1);
    while (!name.empty() && isBlank(name.back()))
      name.remove_suffix(1);
    return true;
  }

  bool channels(JointChannels& out) {
    double count = 0;
    std::string_view t = token();
    if (!ok_) return false;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), count);
    if (ec != std::errc() || ptr != t.data() + t.size() || count < 0 || count > 6 ||
        count != std::floor(count))
      return fail("expected a channel count from 0 to 6, found " + quoted(t)), false;
    out.count = std::uint8_t(count);
    out.first = channelTotal_;
    for (std::uint8_t c = 0; c < out.count; ++c) {
      std::string_view name = token();
      if (!ok_) return false;
      static constexpr ChannelType kTypes[] = {ChannelType::Xposition, ChannelType::Yposition,
                                               ChannelType::Zposition, ChannelType::Xrotation,
                                               ChannelType::Yrotation, ChannelType::Zrotation};
      bool found = false;
      for (ChannelType type : kTypes)
        if (equalsIgnoringCase(name, channelName(type))) {
          out.types[c] = type;
          found = true;
        }
      if (!found)
        return fail("expected a channel name (Xposition ... Zrotation), found " + quoted(name)),
               false;
      for (std::uint8_t prev = 0; prev < c; ++prev)
        if (out.types[prev] == out.types[c])
          return fail("channel " + std::string(channelName(out.types[c])) + " is listed twice"),
                 false;
    }
    channelTotal_ += out.count;
    return true;
  }

  bool endSite(std::int32_t parent) {
    const std::string_view keyword = token();
    if (!ok_) return false;
    if (!equalsIgnoringCase(keyword, "Site"))
      return fail("expected 'Site' after 'End', found " + quoted(keyword)), false;
    if (!expectOpenBrace(false)) return false;
    EndSite site;
    site.parent = parent;
    for (;;) {
      std::string_view t = token();
      if (!ok_) return false;
      if (equalsIgnoringCase(t, "OFFSET")) {
        if (!offset(site.offset)) return false;
      } else if (t == "}") {
        skeleton_.endSites.push_back(site);
        return true;
      } else {
        return fail("expected OFFSET or '}' in an End Site, found " + quoted(t)), false;
      }
    }
  }

  bool joint(std::int32_t parent, int depth) {
    if (depth > kMaxDepth)
      return fail("the hierarchy is nested deeper than " + std::to_string(kMaxDepth) + " joints"),
             false;
    if (skeleton_.names.size() >= kMaxJoints)
      return fail("more than " + std::to_string(kMaxJoints) + " joints"), false;
    const std::size_t openLine = line_;
    std::string_view name = restOfLine();
    if (!ok_) return false;
    const bool braceOnNameLine = stripBrace(name);
    if (name.empty()) return fail("expected a joint name"), false;
    if (name.size() > kMaxNameLength)
      return fail("joint name longer than " + std::to_string(kMaxNameLength) + " characters"),
             false;
    const std::size_t index = skeleton_.names.size();
    skeleton_.names.emplace_back(name);
    skeleton_.parents.push_back(parent);
    skeleton_.offsets.emplace_back(0.0);
    skeleton_.channels.push_back(JointChannels{channelTotal_, 0, {}});
    if (!expectOpenBrace(braceOnNameLine)) return false;
    bool hasChildren = false;
    for (;;) {
      std::string_view t = token();
      if (!ok_) return false;
      if (equalsIgnoringCase(t, "OFFSET")) {
        if (!offset(skeleton_.offsets[index])) return false;
      } else if (equalsIgnoringCase(t, "CHANNELS")) {
        if (hasChildren)
          return fail("CHANNELS of joint '" + skeleton_.names[index] +
                      "' must come before its child joints"),
                 false;
        if (skeleton_.channels[index].count > 0)
          return fail("joint '" + skeleton_.names[index] + "' has two CHANNELS lines"), false;
        JointChannels channels{};
        if (!this->channels(channels)) return false;
        skeleton_.channels[index] = channels;
      } else if (equalsIgnoringCase(t, "JOINT")) {
        hasChildren = true;
        if (!joint(std::int32_t(index), depth + 1)) return false;
      } else if (equalsIgnoringCase(t, "End")) {
        hasChildren = true;
        if (!endSite(std::int32_t(index))) return false;
      } else if (t == "}") {
        return true;
      } else if (t.empty() || equalsIgnoringCase(t, "MOTION")) {
        line_ = openLine;
        return fail("unbalanced braces: joint '" + skeleton_.names[index] +
                    "' is never closed with '}'" + (t.empty() ? "" : " before MOTION")),
               false;
      } else {
        return fail("expected OFFSET, CHANNELS, JOINT, End Site or '}', found " + quoted(t)), false;
      }
    }
  }

  const char* p_;
  const char* end_;
  const std::string& file_;
  const bool requireMotion_;
  std::size_t line_ = 1;
  std::uint32_t channelTotal_ = 0;
  Skeleton skeleton_;
  bool ok_ = true;
  Error error_;
};

} // namespace

Result<ParsedHierarchy> parseHierarchy(std::string_view text, const std::string& fileName,
                                       bool requireMotion) {
  HierarchyParser parser(text, fileName, requireMotion);
  auto skeleton = parser.parse();
  if (!skeleton) return skeleton.error();
  return ParsedHierarchy{std::move(skeleton.value()), parser.rest(), parser.line()};
}

} // namespace twh::bvh
