// libFuzzer harness for the annotation sidecar reader: any bytes must give a document or an
// Error, never a crash, a hang or a huge allocation; an accepted document must write back
// to JSON that parses to the same document. Run: scripts/fuzz SECONDS json (docs/architecture.md,
// Tests).
#include "core/annotations/AnnotationJson.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto document = twh::parseAnnotationsJson(text, "fuzz.annotations.json");
  if (!document) return 0;
  const std::string written = twh::annotationsToJson(*document);
  auto again = twh::parseAnnotationsJson(written, "rewritten.json");
  if (!again || twh::annotationsToJson(*again) != written) __builtin_trap();
  return 0;
}
