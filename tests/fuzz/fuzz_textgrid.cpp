// libFuzzer harness for the Praat TextGrid reader: any bytes must give an import or an
// Error, never a crash, a hang or a huge allocation; an accepted grid must write back to a
// TextGrid that parses again. Run: scripts/fuzz SECONDS textgrid (docs/architecture.md, Tests).
#include "core/annotations/TextGridFormat.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto imported = twh::parseTextGrid(text, "fuzz.TextGrid");
  if (!imported) return 0;
  if (!twh::parseTextGrid(twh::annotationsToTextGrid(imported->document), "rewritten.TextGrid"))
    __builtin_trap();
  return 0;
}
