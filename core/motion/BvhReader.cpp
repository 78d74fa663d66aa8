#include "core/motion/BvhReader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <thread>

namespace twh {

namespace {

constexpr std::size_t kMaxJoints = 10000;
constexpr int kMaxDepth = 256;
constexpr std::size_t kMaxNameLength = 256;
constexpr std::uint64_t kMaxFileBytes = 16ull << 30;
// Below this many bytes of motion a second thread costs more than it saves.
constexpr std::size_t kBytesPerThread = 4u << 20;

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

/// Length of the valid UTF-8 sequence at s[i], or 0.
std::size_t utf8Length(std::string_view s, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 2) return 0;
  return n;
}

/// A token as shown in messages: at most 40 bytes, control bytes and invalid UTF-8 as '?'.
std::string quoted(std::string_view token) {
  if (token.empty()) return "the end of the file";
  std::string shown;
  std::size_t i = 0;
  for (; i < token.size() && shown.size() < 40;) {
    const std::size_t n = utf8Length(token, i);
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (n == 0 || (n == 1 && (c < 0x20 || c == 0x7f))) {
      shown += '?';
      ++i;
    } else {
      shown.append(token.substr(i, n));
      i += n;
    }
  }
  return "'" + shown + (i < token.size() ? "...'" : "'");
}

/// Clinger's fast path for plain decimals ("-12.345678"): with at most 15 digits and 22
/// decimals the mantissa and the power of ten are exact doubles, so one IEEE division is
/// correctly rounded and gives the same double as from_chars, at a fraction of the cost.
/// Returns nullptr for anything else (exponents, nan, more digits), which takes the slow path.
const char* parsePlainDecimal(const char* p, const char* end, double& value) {
  static constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = p < end && *p == '-';
  if (p < end && (*p == '-' || *p == '+')) ++p;
  std::uint64_t mantissa = 0;
  int digits = 0, decimals = 0;
  for (; p < end && unsigned(*p - '0') < 10; ++p, ++digits) mantissa = mantissa * 10 + unsigned(*p - '0');
  if (p < end && *p == '.')
    for (++p; p < end && unsigned(*p - '0') < 10; ++p, ++digits, ++decimals)
      mantissa = mantissa * 10 + unsigned(*p - '0');
  if (digits == 0 || digits > 15 || decimals > 22) return nullptr;
  if (p < end && (*p == 'e' || *p == 'E')) return nullptr;
  value = double(mantissa) / kPowersOfTen[decimals];
  if (negative) value = -value;
  return p;
}

/// Parses one number at p (an optional '+' allowed) that must end at white space or the
/// line's end; returns the end or nullptr.
const char* parseNumber(const char* p, const char* end, double& value) {
  const char* stop = parsePlainDecimal(p, end, value);
  if (!stop) {
    if (p < end && *p == '+') ++p;
    auto [ptr, ec] = std::from_chars(p, end, value);
    if (ec == std::errc::result_out_of_range) value = HUGE_VAL;  // refused as not finite
    else if (ec != std::errc()) return nullptr;
    stop = ptr;
  }
  if (stop < end && !isBlank(*stop) && *stop != '\n') return nullptr;
  return stop;
}

/// Token-level reader of the HIERARCHY section with line tracking.
class HierarchyParser {
public:
  HierarchyParser(std::string_view text, const std::string& fileName, bool requireMotion)
      : p_(text.data()), end_(text.data() + text.size()), file_(fileName), requireMotion_(requireMotion) {}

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
    while (p_ < end_ && isBlank(*p_)) ++p_;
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
    while (stop > start && isBlank(stop[-1])) --stop;
    return {start, std::size_t(stop - start)};
  }

  bool number(double& value, const char* what) {
    std::string_view t = token();
    if (!ok_) return false;
    const char* end = t.data() + t.size();
    const char* parsed = t.empty() ? nullptr : parseNumber(t.data(), end, value);
    if (parsed != end) return fail(std::string("expected a number for ") + what + ", found " + quoted(t)), false;
    if (!std::isfinite(value))
      return fail(std::string("expected a finite number for ") + what + ", found " + quoted(t)), false;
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
    while (!name.empty() && isBlank(name.back())) name.remove_suffix(1);
    return true;
  }

  bool channels(JointChannels& out) {
    double count = 0;
    std::string_view t = token();
    if (!ok_) return false;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), count);
    if (ec != std::errc() || ptr != t.data() + t.size() || count < 0 || count > 6 || count != std::floor(count))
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
        return fail("expected a channel name (Xposition ... Zrotation), found " + quoted(name)), false;
      for (std::uint8_t prev = 0; prev < c; ++prev)
        if (out.types[prev] == out.types[c])
          return fail("channel " + std::string(channelName(out.types[c])) + " is listed twice"), false;
    }
    channelTotal_ += out.count;
    return true;
  }

  bool endSite(std::int32_t parent) {
    const std::string_view keyword = token();
    if (!ok_) return false;
    if (!equalsIgnoringCase(keyword, "Site")) return fail("expected 'Site' after 'End', found " + quoted(keyword)), false;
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
    if (depth > kMaxDepth) return fail("the hierarchy is nested deeper than " + std::to_string(kMaxDepth) + " joints"), false;
    if (skeleton_.names.size() >= kMaxJoints)
      return fail("more than " + std::to_string(kMaxJoints) + " joints"), false;
    const std::size_t openLine = line_;
    std::string_view name = restOfLine();
    if (!ok_) return false;
    const bool braceOnNameLine = stripBrace(name);
    if (name.empty()) return fail("expected a joint name"), false;
    if (name.size() > kMaxNameLength) return fail("joint name longer than " + std::to_string(kMaxNameLength) + " characters"), false;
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
        if (hasChildren) return fail("CHANNELS of joint '" + skeleton_.names[index] + "' must come before its child joints"), false;
        if (skeleton_.channels[index].count > 0) return fail("joint '" + skeleton_.names[index] + "' has two CHANNELS lines"), false;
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
        return fail("unbalanced braces: joint '" + skeleton_.names[index] + "' is never closed with '}'" +
                    (t.empty() ? "" : " before MOTION")), false;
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

/// A stretch of MOTION rows handled by one thread.
struct Chunk {
  const char* begin = nullptr;
  const char* end = nullptr;
  std::size_t firstLine = 0;  ///< line number of the chunk's first line
  std::size_t lines = 0;      ///< newline count inside the chunk
  std::size_t rows = 0;       ///< lines holding anything but white space
  std::size_t firstRow = 0;
  std::optional<Error> error;
};

bool blankLine(const char* p, const char* end) {
  for (; p < end; ++p)
    if (!isBlank(*p)) return false;
  return true;
}

void countRows(Chunk& chunk) {
  const char* p = chunk.begin;
  while (p < chunk.end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', std::size_t(chunk.end - p)));
    const char* stop = nl ? nl : chunk.end;
    if (!blankLine(p, stop)) ++chunk.rows;
    if (!nl) break;
    ++chunk.lines;
    p = nl + 1;
  }
}

std::string_view tokenAt(const char* p, const char* end) {
  const char* stop = p;
  while (stop < end && !isBlank(*stop) && *stop != '\n') ++stop;
  return {p, std::size_t(stop - p)};
}

/// Parses the chunk's rows into their places in `values`; rows at or past `maxRows` are
/// left alone (they are reported as extra rows by the caller).
void parseRows(Chunk& chunk, const std::string& file, std::size_t channels, std::size_t maxRows, double* values) {
  const char* p = chunk.begin;
  std::size_t row = chunk.firstRow;
  std::size_t line = chunk.firstLine;
  while (p < chunk.end && row < maxRows) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', std::size_t(chunk.end - p)));
    const char* stop = nl ? nl : chunk.end;
    if (!blankLine(p, stop)) {
      double* out = values + row * channels;
      std::size_t count = 0;
      const char* q = p;
      for (;;) {
        while (q < stop && isBlank(*q)) ++q;
        if (q >= stop) break;
        double value;
        const char* next = parseNumber(q, stop, value);
        if (!next) {
          chunk.error = Error{file, line, "expected a number, found " + quoted(tokenAt(q, stop))};
          return;
        }
        if (!std::isfinite(value)) {
          chunk.error = Error{file, line, "expected a finite number, found " + quoted(tokenAt(q, stop))};
          return;
        }
        if (count < channels) out[count] = value;
        ++count;
        q = next;
      }
      if (count != channels) {
        chunk.error = Error{file, line, "expected " + std::to_string(channels) + " numbers, found " + std::to_string(count)};
        return;
      }
      ++row;
    }
    if (!nl) break;
    ++line;
    p = nl + 1;
  }
}

/// Reads "Frames: N" / "Frame Time: T" lines (keywords in any case, blank lines between).
struct MotionHeader {
  std::uint64_t frames = 0;
  double frameTime = 0;
  const char* data = nullptr;  ///< start of the first row
  std::size_t dataLine = 0;
  std::size_t framesLine = 0;
};

std::optional<std::string_view> headerValue(std::string_view line, std::initializer_list<std::string_view> words) {
  std::size_t i = 0;
  for (std::string_view word : words) {
    while (i < line.size() && isBlank(line[i])) ++i;
    if (line.size() - i < word.size() || !equalsIgnoringCase(line.substr(i, word.size()), word)) return std::nullopt;
    i += word.size();
  }
  while (i < line.size() && isBlank(line[i])) ++i;
  if (i >= line.size() || line[i] != ':') return std::nullopt;
  ++i;
  while (i < line.size() && isBlank(line[i])) ++i;
  std::size_t stop = line.size();
  while (stop > i && isBlank(line[stop - 1])) --stop;
  return line.substr(i, stop - i);
}

Result<MotionHeader> motionHeader(const char* p, const char* end, std::size_t line, const std::string& file) {
  MotionHeader header;
  auto nextLine = [&](std::string_view& out) {
    for (;;) {
      if (p >= end) return false;
      const char* nl = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
      const char* stop = nl ? nl : end;
      out = {p, std::size_t(stop - p)};
      p = nl ? nl + 1 : end;
      const bool blank = blankLine(out.data(), stop);
      if (!blank) return true;
      ++line;
    }
  };
  // The MOTION keyword's own line may carry nothing else.
  std::string_view rest;
  {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
    rest = {p, std::size_t((nl ? nl : end) - p)};
    if (!blankLine(rest.data(), rest.data() + rest.size()))
      return Error{file, line, "expected a line break after MOTION, found " + quoted(rest)};
    p = nl ? nl + 1 : end;
    ++line;
  }
  std::string_view text;
  if (!nextLine(text)) return Error{file, line, "expected 'Frames: N' after MOTION, found the end of the file"};
  auto frames = headerValue(text, {"Frames"});
  if (!frames) return Error{file, line, "expected 'Frames: N', found " + quoted(text)};
  auto [ptr, ec] = std::from_chars(frames->data(), frames->data() + frames->size(), header.frames);
  if (ec != std::errc() || ptr != frames->data() + frames->size())
    return Error{file, line, "expected a whole number of frames after 'Frames:', found " + quoted(*frames)};
  if (header.frames == 0) return Error{file, line, "Frames: 0, a motion needs at least one frame"};
  header.framesLine = line;
  ++line;
  if (!nextLine(text)) return Error{file, line, "expected 'Frame Time: T' after Frames:, found the end of the file"};
  auto time = headerValue(text, {"Frame", "Time"});
  if (!time) return Error{file, line, "expected 'Frame Time: T', found " + quoted(text)};
  const char* timeEnd = time->data() + time->size();
  if (time->empty() || parseNumber(time->data(), timeEnd, header.frameTime) != timeEnd)
    return Error{file, line, "expected a number of seconds after 'Frame Time:', found " + quoted(*time)};
  if (!std::isfinite(header.frameTime) || header.frameTime <= 0.0)
    return Error{file, line, "expected a positive Frame Time, found " + quoted(*time)};
  ++line;
  header.data = p;
  header.dataLine = line;
  return header;
}

} // namespace

Result<Skeleton> parseBvhHierarchy(std::string_view text, const std::string& fileName) {
  HierarchyParser parser(text, fileName, false);
  return parser.parse();
}

Result<BvhFile> parseBvh(std::string_view text, const std::string& fileName, const BvhReadOptions& options) {
  if (text.empty()) return Error{fileName, 0, "the file is empty"};
  HierarchyParser parser(text, fileName, true);
  auto skeleton = parser.parse();
  if (!skeleton) return skeleton.error();
  const char* end = text.data() + text.size();
  auto header = motionHeader(parser.rest(), end, parser.line(), fileName);
  if (!header) return header.error();
  const std::size_t channels = skeleton->channelCount;
  if (channels == 0) return Error{fileName, header->framesLine, "the hierarchy declares no channels, so there is no motion to read"};

  // Every value takes at least two bytes ("0 "), so the rest of the file bounds the frame
  // count: an absurd claim is refused before anything is allocated.
  const std::size_t bytes = std::size_t(end - header->data);
  const std::uint64_t room = bytes / (2 * channels) + 1;
  if (header->frames > room)
    return Error{fileName, header->framesLine,
                 "Frames: claims " + std::to_string(header->frames) + " frames, but the rest of the file (" +
                     std::to_string(bytes) + " bytes) can hold at most " + std::to_string(room)};

  unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = unsigned(std::clamp<std::size_t>(bytes / kBytesPerThread, 1, threads));
  std::vector<Chunk> chunks;
  const char* start = header->data;
  for (unsigned t = 0; t < threads; ++t) {
    const char* stop = t + 1 == threads ? end : header->data + bytes * (t + 1) / threads;
    if (stop < start) stop = start;
    if (stop < end) {
      const char* nl = static_cast<const char*>(std::memchr(stop, '\n', std::size_t(end - stop)));
      stop = nl ? nl + 1 : end;
    }
    Chunk chunk;
    chunk.begin = start;
    chunk.end = stop;
    chunks.push_back(std::move(chunk));
    start = stop;
  }
  auto forEachChunk = [&](auto&& work) {
    std::vector<std::thread> pool;
    for (std::size_t c = 1; c < chunks.size(); ++c) pool.emplace_back([&, c] { work(chunks[c]); });
    work(chunks[0]);
    for (auto& thread : pool) thread.join();
  };
  forEachChunk(countRows);
  std::size_t rows = 0, line = header->dataLine;
  for (Chunk& chunk : chunks) {
    chunk.firstRow = rows;
    chunk.firstLine = line;
    rows += chunk.rows;
    line += chunk.lines;
  }
  const std::size_t frames = std::min<std::size_t>(rows, header->frames);

  BvhFile result;
  Motion& motion = result.motion;
  motion.skeleton = std::move(skeleton.value());
  motion.frameTime = header->frameTime;
  motion.frameCount = frames;
  motion.values.resize(frames * channels);
  forEachChunk([&](Chunk& chunk) { parseRows(chunk, fileName, channels, frames, motion.values.data()); });
  for (Chunk& chunk : chunks)
    if (chunk.error) return *chunk.error;
  if (rows < header->frames)
    return Error{fileName, line, "Frames: (line " + std::to_string(header->framesLine) + ") declares " +
                                     std::to_string(header->frames) + " frames, but the file ends after " +
                                     std::to_string(rows) + " (truncated?)"};
  if (rows > header->frames)
    result.warnings.push_back(fileName + ": " + std::to_string(rows - header->frames) +
                              " row(s) after the " + std::to_string(header->frames) +
                              " frames that Frames: declares were ignored");
  return result;
}

Result<BvhFile> readBvh(const std::filesystem::path& path, const BvhReadOptions& options) {
  const std::string name = path.string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{name, 0, std::string("cannot open: ") + std::strerror(errno)};
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    return Error{name, 0, "not a regular file"};
  }
  const std::uint64_t size = std::uint64_t(info.st_size);
  if (size == 0) {
    ::close(fd);
    return Error{name, 0, "the file is empty"};
  }
  if (size > kMaxFileBytes) {
    ::close(fd);
    return Error{name, 0, "the file is " + std::to_string(size >> 20) + " MB; at most 16 GB are read"};
  }
  // MAP_POPULATE maps the whole file at once instead of one page fault per 4 KB.
  void* mapped = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (mapped == MAP_FAILED) return Error{name, 0, std::string("cannot map the file: ") + std::strerror(errno)};
  auto result = parseBvh({static_cast<const char*>(mapped), std::size_t(size)}, name, options);
  ::munmap(mapped, size);
  return result;
}

} // namespace twh
