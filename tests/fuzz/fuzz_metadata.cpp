// libFuzzer harness for the GENEA metadata.csv reader: any bytes must give finger flags or
// an Error, never a crash or a hang. Run: scripts/fuzz SECONDS metadata (docs/architecture.md,
// Tests).
#include "FuzzFile.h"
#include "core/takes/GeneaMetadata.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static twh::fuzz::MemoryFile file;
  twh::readGeneaMetadata(file.write(data, size));
  return 0;
}
