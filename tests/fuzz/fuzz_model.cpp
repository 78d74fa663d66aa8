// libFuzzer harness for the model file reader (everything but binding the tensors to a
// libtorch network, which clang 14 cannot compile): any bytes must give the contents or an
// Error, never a crash, a hang or a huge allocation; accepted contents must encode to a file
// that decodes to the same contents. Run: scripts/fuzz SECONDS model (docs/architecture.md, Tests).
#include "core/models/ModelFileFormat.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace {

bool sameContents(const twh::ModelFileContents& a, const twh::ModelFileContents& b) {
  return a.spec.architecture == b.spec.architecture && a.spec.preset == b.spec.preset &&
         twh::sameSkeleton(a.skeleton, b.skeleton) && a.axes == b.axes &&
         a.inputs.mean == b.inputs.mean && a.inputs.std == b.inputs.std &&
         a.outputs.mean == b.outputs.mean && a.outputs.std == b.outputs.std &&
         a.trainingJson == b.trainingJson && a.tensors == b.tensors && a.data == b.data;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto contents =
      twh::decodeModelFile(std::string(reinterpret_cast<const char*>(data), size), "fuzz.twhm");
  if (!contents) return 0;
  const std::string written = twh::encodeModelFile(*contents);
  auto again = twh::decodeModelFile(written, "rewritten.twhm");
  if (!again || !sameContents(*contents, *again) || twh::encodeModelFile(*again) != written)
    __builtin_trap();
  return 0;
}
