#include "core/motion/BvhWriter.h"

#include "core/io/AtomicFile.h"

#include <algorithm>
#include <charconv>

namespace twh {

namespace {

void appendNumber(std::string& out, double value, int decimals) {
  char buffer[64];
  auto result = decimals < 0 ? std::to_chars(buffer, buffer + sizeof buffer, value)
                             : std::to_chars(buffer, buffer + sizeof buffer, value,
                                             std::chars_format::fixed, decimals);
  out.append(buffer, result.ptr);
}

void writeOffset(std::string& out, const glm::dvec3& offset, int decimals) {
  out += "OFFSET";
  for (int a = 0; a < 3; ++a) {
    out += ' ';
    appendNumber(out, offset[a], decimals);
  }
  out += '\n';
}

void writeJoint(std::string& out, const Skeleton& skeleton, int joint, int depth, int decimals) {
  const std::string indent(std::size_t(depth), '\t');
  out += indent + (skeleton.parents[std::size_t(joint)] < 0 ? "ROOT " : "JOINT ") +
         skeleton.names[std::size_t(joint)] + "\n";
  out += indent + "{\n" + indent + "\t";
  // Offsets keep full precision: they define the skeleton, not the animation.
  writeOffset(out, skeleton.offsets[std::size_t(joint)], decimals < 0 ? -1 : std::max(decimals, 6));
  const JointChannels& ch = skeleton.channels[std::size_t(joint)];
  if (ch.count > 0) {
    out += indent + "\tCHANNELS " + std::to_string(ch.count);
    for (std::uint8_t c = 0; c < ch.count; ++c) {
      out += ' ';
      out += channelName(ch.types[c]);
    }
    out += '\n';
  }
  for (int child : skeleton.children(joint))
    writeJoint(out, skeleton, child, depth + 1, decimals);
  for (const EndSite& site : skeleton.endSites) {
    if (site.parent != joint) continue;
    out += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\t";
    writeOffset(out, site.offset, decimals < 0 ? -1 : std::max(decimals, 6));
    out += indent + "\t}\n";
  }
  out += indent + "}\n";
}

template <class Sink> void emit(Sink&& sink, const Motion& motion, const BvhWriteOptions& options) {
  std::string text = "HIERARCHY\n";
  const Skeleton& skeleton = motion.skeleton;
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j)
    if (skeleton.parents[j] < 0) writeJoint(text, skeleton, int(j), 0, options.decimals);
  text += "MOTION\nFrames: " + std::to_string(motion.frameCount) + "\nFrame Time: ";
  appendNumber(text, motion.frameTime, options.decimals < 0 ? -1 : std::max(options.decimals, 7));
  text += '\n';
  sink(text);
  // Rows are written in blocks so a 260 MB take never exists twice in memory.
  constexpr std::size_t kRowsPerBlock = 256;
  const std::size_t channels = skeleton.channelCount;
  for (std::size_t f = 0; f < motion.frameCount; f += kRowsPerBlock) {
    text.clear();
    const std::size_t last = std::min(motion.frameCount, f + kRowsPerBlock);
    for (std::size_t row = f; row < last; ++row) {
      const double* values = motion.values.data() + row * channels;
      for (std::size_t c = 0; c < channels; ++c) {
        if (c) text += ' ';
        appendNumber(text, values[c], options.decimals);
      }
      text += '\n';
    }
    sink(text);
  }
}

} // namespace

void writeBvh(std::ostream& out, const Motion& motion, const BvhWriteOptions& options) {
  emit([&](const std::string& text) { out.write(text.data(), std::streamsize(text.size())); },
       motion, options);
}

Result<Done> writeBvhFile(const std::filesystem::path& path, const Motion& motion,
                          const BvhWriteOptions& options) {
  auto file = AtomicFile::create(path);
  if (!file) return file.error();
  emit([&](const std::string& text) { file->write(text); }, motion, options);
  return file->commit();
}

} // namespace twh
