// libFuzzer harness for the audio reader (libsndfile behind readAudio): any bytes must give
// audio or an Error, never a crash, a hang or a huge allocation. The bytes are an in-memory
// file opened by path, as readAudio takes one. Run: scripts/fuzz SECONDS audio
// (docs/architecture.md, Tests).
#include "FuzzFile.h"
#include "core/audio/Audio.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static twh::fuzz::MemoryFile file;
  auto audio = twh::readAudio(file.write(data, size));
  if (audio) audio->slice(0.0, 0.5);
  return 0;
}
