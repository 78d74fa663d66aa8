#include "core/motion/BvhMotion.h"

#include "core/motion/BvhText.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <thread>

namespace twh::bvh {

namespace {

// Below this many bytes of motion a second thread costs more than it saves.
constexpr std::size_t kBytesPerThread = 4u << 20;

/// A stretch of MOTION rows handled by one thread.
struct Chunk {
  const char* begin = nullptr;
  const char* end = nullptr;
  std::size_t firstLine = 0; ///< line number of the chunk's first line
  std::size_t lines = 0;     ///< newline count inside the chunk
  std::size_t rows = 0;      ///< lines holding anything but white space
  std::size_t firstRow = 0;
  std::optional<Error> error;
};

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

/// Parses the chunk's rows into their places in `values`; rows at or past `maxRows` are
/// left alone (they are reported as extra rows by the caller).
void parseRows(Chunk& chunk, const std::string& file, std::size_t channels, std::size_t maxRows,
               double* values) {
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
        while (q < stop && isBlank(*q))
          ++q;
        if (q >= stop) break;
        double value;
        const char* next = parseNumber(q, stop, value);
        if (!next) {
          chunk.error = Error{file, line, "expected a number, found " + quoted(tokenAt(q, stop))};
          return;
        }
        if (!std::isfinite(value)) {
          chunk.error =
              Error{file, line, "expected a finite number, found " + quoted(tokenAt(q, stop))};
          return;
        }
        if (count < channels) out[count] = value;
        ++count;
        q = next;
      }
      if (count != channels) {
        chunk.error = Error{file, line,
                            "expected " + std::to_string(channels) + " numbers, found " +
                                std::to_string(count)};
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
  const char* data = nullptr; ///< start of the first row
  std::size_t dataLine = 0;
  std::size_t framesLine = 0;
};

std::optional<std::string_view> headerValue(std::string_view line,
                                            std::initializer_list<std::string_view> words) {
  std::size_t i = 0;
  for (std::string_view word : words) {
    while (i < line.size() && isBlank(line[i]))
      ++i;
    if (line.size() - i < word.size() || !equalsIgnoringCase(line.substr(i, word.size()), word))
      return std::nullopt;
    i += word.size();
  }
  while (i < line.size() && isBlank(line[i]))
    ++i;
  if (i >= line.size() || line[i] != ':') return std::nullopt;
  ++i;
  while (i < line.size() && isBlank(line[i]))
    ++i;
  std::size_t stop = line.size();
  while (stop > i && isBlank(line[stop - 1]))
    --stop;
  return line.substr(i, stop - i);
}

Result<MotionHeader> motionHeader(const char* p, const char* end, std::size_t line,
                                  const std::string& file) {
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
  if (!nextLine(text))
    return Error{file, line, "expected 'Frames: N' after MOTION, found the end of the file"};
  auto frames = headerValue(text, {"Frames"});
  if (!frames) return Error{file, line, "expected 'Frames: N', found " + quoted(text)};
  auto [ptr, ec] = std::from_chars(frames->data(), frames->data() + frames->size(), header.frames);
  if (ec != std::errc() || ptr != frames->data() + frames->size())
    return Error{file, line,
                 "expected a whole number of frames after 'Frames:', found " + quoted(*frames)};
  if (header.frames == 0) return Error{file, line, "Frames: 0, a motion needs at least one frame"};
  header.framesLine = line;
  ++line;
  if (!nextLine(text))
    return Error{file, line, "expected 'Frame Time: T' after Frames:, found the end of the file"};
  auto time = headerValue(text, {"Frame", "Time"});
  if (!time) return Error{file, line, "expected 'Frame Time: T', found " + quoted(text)};
  const char* timeEnd = time->data() + time->size();
  if (time->empty() || parseNumber(time->data(), timeEnd, header.frameTime) != timeEnd)
    return Error{file, line,
                 "expected a number of seconds after 'Frame Time:', found " + quoted(*time)};
  if (!std::isfinite(header.frameTime) || header.frameTime <= 0.0)
    return Error{file, line, "expected a positive Frame Time, found " + quoted(*time)};
  ++line;
  header.data = p;
  header.dataLine = line;
  return header;
}

} // namespace

Result<BvhFile> parseMotion(Skeleton skeleton, const char* p, const char* end, std::size_t line,
                            const std::string& fileName, const BvhReadOptions& options) {
  auto header = motionHeader(p, end, line, fileName);
  if (!header) return header.error();
  const std::size_t channels = skeleton.channelCount;
  if (channels == 0)
    return Error{fileName, header->framesLine,
                 "the hierarchy declares no channels, so there is no motion to read"};

  // Every value takes at least two bytes ("0 "), so the rest of the file bounds the frame
  // count: an absurd claim is refused before anything is allocated.
  const std::size_t bytes = std::size_t(end - header->data);
  const std::uint64_t room = bytes / (2 * channels) + 1;
  if (header->frames > room)
    return Error{fileName, header->framesLine,
                 "Frames: claims " + std::to_string(header->frames) +
                     " frames, but the rest of the file (" + std::to_string(bytes) +
                     " bytes) can hold at most " + std::to_string(room)};

  unsigned threads =
      options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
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
    for (std::size_t c = 1; c < chunks.size(); ++c)
      pool.emplace_back([&, c] { work(chunks[c]); });
    work(chunks[0]);
    for (auto& thread : pool)
      thread.join();
  };
  forEachChunk(countRows);
  std::size_t rows = 0;
  line = header->dataLine;
  for (Chunk& chunk : chunks) {
    chunk.firstRow = rows;
    chunk.firstLine = line;
    rows += chunk.rows;
    line += chunk.lines;
  }
  const std::size_t frames = std::min<std::size_t>(rows, header->frames);

  BvhFile result;
  Motion& motion = result.motion;
  motion.skeleton = std::move(skeleton);
  motion.frameTime = header->frameTime;
  motion.frameCount = frames;
  motion.values.resize(frames * channels);
  forEachChunk(
      [&](Chunk& chunk) { parseRows(chunk, fileName, channels, frames, motion.values.data()); });
  for (Chunk& chunk : chunks)
    if (chunk.error) return *chunk.error;
  if (rows < header->frames)
    return Error{fileName, line,
                 "Frames: (line " + std::to_string(header->framesLine) + ") declares " +
                     std::to_string(header->frames) + " frames, but the file ends after " +
                     std::to_string(rows) + " (truncated?)"};
  if (rows > header->frames)
    result.warnings.push_back(fileName + ": " + std::to_string(rows - header->frames) +
                              " row(s) after the " + std::to_string(header->frames) +
                              " frames that Frames: declares were ignored");
  return result;
}

} // namespace twh::bvh
