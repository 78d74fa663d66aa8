// libFuzzer harness for the ELAN EAF reader: any bytes must give an import or an Error,
// never a crash, a hang or a huge allocation. Run: scripts/fuzz SECONDS eaf (docs/architecture.md,
// Tests).
#include "core/annotations/EafFormat.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto imported = twh::parseEaf(text, "fuzz.eaf");
  if (imported) twh::annotationsToEaf(imported->document, {});
  return 0;
}
